/* Colour look-up table (§4.6.2-4.6.3): RGB quantised to `bits` bits per
 * channel -> colour class (XB_CLASS_*, or XBV_LUT_NONE).  Index =
 * (r >> (8-bits)) << 2*bits | (g >> (8-bits)) << bits | (b >> (8-bits)).
 * File: 16-byte header "XBLUT\0\0\0", uint32 version (1), uint32 bits
 * (little endian), then 2^(3*bits) class bytes.  Plain C11, no LCM. */
#ifndef XBV_LUT_H
#define XBV_LUT_H
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define XBV_LUT_VERSION 1
#define XBV_LUT_NONE 255
#define XBV_LUT_MIN_BITS 4
#define XBV_LUT_MAX_BITS 7

typedef struct {
    int bits;
    size_t size;       /* 2^(3*bits) */
    uint8_t *table;
    /* A box of colours every cell of which is NONE (xbv_lut_set_none_box):
     * the classifier gives NONE to a block of pixels inside it without
     * looking them up.  Whoever changes the table afterwards must set the
     * box again or clear box_valid. */
    int box_valid;
    uint8_t box_lo[3], box_hi[3]; /* R, G, B grey levels, inclusive */
} xbv_lut_t;

/* 0, or -1 on bad bits / no memory.  Every entry starts as NONE. */
int xbv_lut_init(xbv_lut_t *lut, int bits);
void xbv_lut_free(xbv_lut_t *lut);

static inline size_t xbv_lut_index(const xbv_lut_t *lut, unsigned r, unsigned g, unsigned b)
{
    int s = 8 - lut->bits;
    return ((size_t)(r >> s) << (2 * lut->bits)) | ((size_t)(g >> s) << lut->bits) | (b >> s);
}
/* Grows the largest NONE box it can (greedily, a cell slab at a time on
 * each side) around the cell of colour seed (R, G, B), typically the
 * carpet's: 1 if there is one, 0 if the seed's cell is not NONE (no box). */
int xbv_lut_set_none_box(xbv_lut_t *lut, const double seed[3]);
/* The same for the colours the camera shows: n NONE pixels (R, G, B) of a
 * frame; the box starts at their median and grows, a slab at a time, to the
 * side that takes in the most of them, while any side still takes some.
 * 1 if there is a box. */
int xbv_lut_fit_none_box(xbv_lut_t *lut, const uint8_t (*px)[3], size_t n);

/* Centre of a LUT cell in RGB (the colour the cell is classified as). */
void xbv_lut_cell_rgb(const xbv_lut_t *lut, size_t index, double rgb[3]);

/* 0, or -1 with a one-line reason naming the file (missing, wrong magic,
 * version, bits, or size) in err. */
int xbv_lut_load(xbv_lut_t *lut, const char *path, char *err, size_t errlen);
int xbv_lut_save(const xbv_lut_t *lut, const char *path, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
