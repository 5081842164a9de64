/* One row of RGB8/BGR8 pixels -> class bytes through the LUT (§4.6.3).
 * For the default 5-bit LUT on x86-64 with AVX2, eight pixels at once: the
 * LUT indices by byte shuffle, shift and multiply-add, the classes by one
 * 32-bit gather; otherwise a plain loop.  Both give identical classes. */
#ifndef XBV_CLASSIFY_H
#define XBV_CLASSIFY_H
#include <stdint.h>

#include "xbv_lut.h"
#include "xbv_segment.h"

#ifdef __cplusplus
extern "C" {
#endif

void xbv_classify_row(const xbv_lut_t *lut, const uint8_t *px, int w, xbv_order_t order, uint8_t *out);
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
