/* Colour classification and line-coincidence segmentation (§4.6.3).
 * Pass 1 walks each row once, classifies through the LUT and cuts the row
 * into runs of equal class; each run is joined (union-find) with the
 * overlapping runs of the same class in the row above (N4 neighbourhood:
 * runs touch when their column ranges overlap).  Pass 2 reduces every set of
 * joined runs to a region: class, pixel count, centroid, bounding box.
 * Only classes in `class_mask` (bit c = class c) produce runs, so the
 * carpet can be skipped.  Plain C11, no LCM, no allocation after create. */
#ifndef XBV_SEGMENT_H
#define XBV_SEGMENT_H
#include <stddef.h>
#include <stdint.h>

#include "xbv_lut.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    int16_t y, x0, x1;  /* row, first and last column (inclusive) */
    uint8_t cls;
    int32_t parent;     /* union-find link; region index after pass 2 */
} xbv_run_t;

typedef struct {
    uint8_t cls;
    int32_t area;
    double cx, cy;       /* centroid, pixels */
    int16_t x0, y0, x1, y1;
} xbv_region_t;

typedef enum { XBV_RGB = 0, XBV_BGR = 1 } xbv_order_t;

typedef struct {
    int max_width, max_height;
    size_t max_runs, max_regions;
    xbv_run_t *runs;
    size_t num_runs;
    xbv_region_t *regions;
    size_t num_regions;
    int overflow;        /* runs or regions beyond the capacity were dropped */
    uint8_t *row;        /* class row buffer, max_width + 16 */
    uint64_t *pure;      /* blocks of the row known to be NONE (xbv_classify.h) */
} xbv_seg_t;

/* 0, or -1 on bad sizes / no memory. */
int xbv_seg_init(xbv_seg_t *s, int max_width, int max_height, size_t max_runs, size_t max_regions);
void xbv_seg_free(xbv_seg_t *s);

/* Pass 1 on an RGB8/BGR8 image: classify and extract runs of classes in mask. */
int xbv_seg_runs_rgb(xbv_seg_t *s, const xbv_lut_t *lut, const uint8_t *img, int w, int h, size_t stride,
                     xbv_order_t order, uint32_t class_mask);
/* Pass 1 on an image of class bytes (already classified). */
int xbv_seg_runs_classes(xbv_seg_t *s, const uint8_t *cls, int w, int h, size_t stride, uint32_t class_mask);
/* Pass 2: regions of at least min_area pixels, in order of their first run. */
size_t xbv_seg_regions(xbv_seg_t *s, int32_t min_area);

/* Both passes; returns the number of regions or -1 on bad arguments. */
long xbv_segment_rgb(xbv_seg_t *s, const xbv_lut_t *lut, const uint8_t *img, int w, int h, size_t stride,
                     xbv_order_t order, uint32_t class_mask, int32_t min_area);

#ifdef __cplusplus
}
#endif
#endif
