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

#ifdef __cplusplus
}
#endif
#endif
