/* One row of RGB8/BGR8 pixels -> class bytes through the LUT (§4.6.3).
 * For the default 5-bit LUT on x86-64 with AVX2: blocks of 32 pixels that
 * lie in the LUT's NONE box (the carpet, xbv_lut_set_none_box) become NONE
 * after one range test, other pixels eight at once: the LUT indices by byte
 * shuffle, shift and multiply-add, the classes by one 32-bit gather; the
 * frame is prefetched a few KiB ahead at every step.  Otherwise a plain
 * loop.  Both give identical classes. */
#ifndef XBV_CLASSIFY_H
#define XBV_CLASSIFY_H
#include <stdint.h>

#include "xbv_lut.h"
#include "xbv_segment.h"

#ifdef __cplusplus
extern "C" {
#endif

void xbv_classify_row(const xbv_lut_t *lut, const uint8_t *px, int w, xbv_order_t order, uint8_t *out);

/* The same for many rows without the per-call set-up: prepare once per
 * image (the LUT and its box must not change while it is used). */
typedef struct {
    const xbv_lut_t *lut;
    xbv_order_t order;
    int box;                        /* the LUT's NONE box is used */
    uint8_t box_lo[96], box_hi[96]; /* its limits in the memory order of the channels, 32 pixels */
} xbv_classifier_t;
void xbv_classifier_prepare(xbv_classifier_t *c, const xbv_lut_t *lut, xbv_order_t order);
/* pure, if not NULL (XBV_PURE_WORDS(w) words): bit b set when pixels
 * [32b, 32b+32) are all NONE because they lie in the LUT's box, so a run
 * scanner can step over them; a clear bit says nothing. */
void xbv_classify_row_prepared(const xbv_classifier_t *c, const uint8_t *px, int w, uint8_t *out, uint64_t *pure);
#define XBV_PURE_WORDS(w) (((size_t)(w) + 2047) / 2048)
/* 1 if the vector path is used on this machine. */
int xbv_classify_vectorised(void);

/* A whole RGB8/BGR8 image (h rows of stride >= 3*w bytes) -> class image
 * (h rows of out_stride >= w bytes): per pixel the class byte of the LUT
 * (0..6 = XB_CLASS_*, XBV_LUT_NONE = none), the classes the segmentation
 * sees with this LUT.  For viewers and pictures of where a class fails.
 * 0, or -1 on bad arguments. */
int xbv_classify_image(const xbv_lut_t *lut, const uint8_t *img, int w, int h, size_t stride, xbv_order_t order,
                       uint8_t *out, size_t out_stride);

/* Display colours (R, G, B) of the classes 0..6, index 7 for none. */
extern const uint8_t xbv_class_palette[8][3];
/* Class image -> colour image in xbv_class_palette (h rows of out_stride
 * >= 3*w bytes; channel order BGR if bgr, else RGB).  0, or -1 on bad arguments. */
int xbv_class_colours(const uint8_t *cls, int w, int h, size_t cls_stride, uint8_t *out, size_t out_stride, int bgr);

#ifdef __cplusplus
}
#endif
#endif
