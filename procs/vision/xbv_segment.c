/* Runs, union-find joining and region statistics of xbv_segment.h. */
#include "xbv_segment.h"

#include <stdlib.h>
#include <string.h>

#include "xbv_classify.h"

int xbv_seg_init(xbv_seg_t *s, int max_width, int max_height, size_t max_runs, size_t max_regions)
{
    memset(s, 0, sizeof *s);
    if (max_width <= 0 || max_height <= 0 || max_width > 32767 || max_height > 32767 || !max_runs || !max_regions)
        return -1;
    s->max_width = max_width;
    s->max_height = max_height;
    s->max_runs = max_runs;
    s->max_regions = max_regions;
    s->runs = malloc(max_runs * sizeof *s->runs);
    s->regions = malloc(max_regions * sizeof *s->regions);
    s->row = calloc((size_t)max_width + 16, 1);
    s->pure = calloc(XBV_PURE_WORDS(max_width), sizeof *s->pure);
    if (!s->runs || !s->regions || !s->row || !s->pure) {
        xbv_seg_free(s);
        return -1;
    }
    return 0;
}

void xbv_seg_free(xbv_seg_t *s)
{
    free(s->runs);
    free(s->regions);
    free(s->row);
    free(s->pure);
    memset(s, 0, sizeof *s);
}

static int32_t find_root(xbv_run_t *runs, int32_t i)
{
    int32_t r = i;
    while (runs[r].parent != r)
        r = runs[r].parent;
    while (runs[i].parent != r) { /* path compression */
        int32_t next = runs[i].parent;
        runs[i].parent = r;
        i = next;
    }
    return r;
}

/* Joins the runs of the current row [cur, end) with those of the row above [prev, cur). */
static void join_rows(xbv_run_t *runs, size_t prev, size_t cur, size_t end)
{
    size_t a = prev, b = cur;
    while (a < cur && b < end) {
        xbv_run_t *ra = &runs[a], *rb = &runs[b];
        if (ra->x0 <= rb->x1 && rb->x0 <= ra->x1 && ra->cls == rb->cls) {
            int32_t pa = find_root(runs, (int32_t)a), pb = find_root(runs, (int32_t)b);
            /* The older root wins, so roots come first in scan order. */
            if (pa < pb)
                runs[pb].parent = pa;
            else if (pb < pa)
                runs[pa].parent = pb;
        }
        if (ra->x1 < rb->x1)
            a++;
        else
            b++;
    }
}

/* 1 if block x/32 (x a multiple of 32) is known to be all NONE. */
static inline int pure_block(const uint64_t *pure, int x) { return pure && ((pure[x >> 11] >> ((x >> 5) & 63)) & 1); }

/* Cuts one row of class bytes into runs; returns the new run count.  pure
 * (may be NULL): blocks of 32 known to be NONE (xbv_classify_row_prepared). */
static size_t row_runs(xbv_seg_t *s, const uint8_t *c, const uint64_t *pure, int w, int y, uint32_t mask, size_t n)
{
    int x = 0;
    while (x < w) {
        uint8_t k = c[x];
        int start = x;
        /* Skip ahead a known-NONE block, or 8 bytes at a time to the first that differs (little endian). */
        uint64_t rep = 0x0101010101010101ull * k;
        for (;;) {
            if (k == XBV_LUT_NONE && !(x & 31) && pure_block(pure, x)) {
                x += 32;
                continue;
            }
            if (x + 8 > w) {
                while (x < w && c[x] == k)
                    x++;
                break;
            }
            uint64_t v;
            memcpy(&v, c + x, 8);
            if (v != rep) {
                x += __builtin_ctzll(v ^ rep) >> 3;
                break;
            }
            x += 8 - (x & 7); /* to the next multiple of 8, so the steps reach block starts */
        }
        if (k < 32 && ((mask >> k) & 1)) {
            if (n >= s->max_runs) {
                s->overflow = 1;
                continue;
            }
            xbv_run_t *r = &s->runs[n];
            r->y = (int16_t)y;
            r->x0 = (int16_t)start;
            r->x1 = (int16_t)(x - 1);
            r->cls = k;
            r->parent = (int32_t)n;
            n++;
        }
    }
    return n;
}

static int check_args(const xbv_seg_t *s, const void *img, int w, int h, size_t stride, size_t bpp)
{
    return s && img && w > 0 && h > 0 && w <= s->max_width && h <= s->max_height && stride >= (size_t)w * bpp ? 0 : -1;
}

int xbv_seg_runs_classes(xbv_seg_t *s, const uint8_t *cls, int w, int h, size_t stride, uint32_t mask)
{
    if (check_args(s, cls, w, h, stride, 1))
        return -1;
    size_t n = 0, prev = 0;
    s->overflow = 0;
    for (int y = 0; y < h; y++) {
        size_t cur = n;
        n = row_runs(s, cls + (size_t)y * stride, NULL, w, y, mask, n);
        join_rows(s->runs, prev, cur, n);
        prev = cur;
    }
    s->num_runs = n;
    return 0;
}

int xbv_seg_runs_rgb(xbv_seg_t *s, const xbv_lut_t *lut, const uint8_t *img, int w, int h, size_t stride,
                     xbv_order_t order, uint32_t mask)
{
    if (check_args(s, img, w, h, stride, 3) || !lut || !lut->table)
        return -1;
    size_t n = 0, prev = 0;
    s->overflow = 0;
    xbv_classifier_t cl;
    xbv_classifier_prepare(&cl, lut, order);
    for (int y = 0; y < h; y++) {
        xbv_classify_row_prepared(&cl, img + (size_t)y * stride, w, s->row, s->pure);
        size_t cur = n;
        n = row_runs(s, s->row, s->pure, w, y, mask, n);
        join_rows(s->runs, prev, cur, n);
        prev = cur;
    }
    s->num_runs = n;
    return 0;
}

size_t xbv_seg_regions(xbv_seg_t *s, int32_t min_area)
{
    /* The root of a set is its first run in scan order (join_rows keeps the
     * older root), so after full path compression one forward pass labels
     * every run: a root opens a region, a member takes its root's region.
     * The parent field then holds -1 - region index. */
    size_t nr = 0;
    xbv_run_t *runs = s->runs;
    for (size_t i = 0; i < s->num_runs; i++)
        find_root(runs, (int32_t)i);
    for (size_t i = 0; i < s->num_runs; i++) {
        xbv_run_t *r = &runs[i];
        int32_t reg;
        if (r->parent == (int32_t)i) {
            if (nr >= s->max_regions) {
                s->overflow = 1;
                r->parent = INT32_MIN;
                continue;
            }
            reg = (int32_t)nr++;
            xbv_region_t *g = &s->regions[reg];
            g->cls = r->cls;
            g->area = 0;
            g->cx = g->cy = 0;
            g->x0 = r->x0;
            g->x1 = r->x1;
            g->y0 = g->y1 = r->y;
            r->parent = -1 - reg;
        } else {
            int32_t p = runs[r->parent].parent;
            if (p == INT32_MIN) {
                r->parent = INT32_MIN;
                continue;
            }
            reg = -1 - p;
            r->parent = p;
        }
        xbv_region_t *g = &s->regions[reg];
        int32_t len = r->x1 - r->x0 + 1;
        g->area += len;
        g->cx += (double)(r->x0 + r->x1) * len; /* twice the column sum; halved below */
        g->cy += (double)r->y * len;
        if (r->x0 < g->x0)
            g->x0 = r->x0;
        if (r->x1 > g->x1)
            g->x1 = r->x1;
        if (r->y > g->y1)
            g->y1 = r->y;
    }
    size_t out = 0;
    for (size_t k = 0; k < nr; k++) {
        xbv_region_t g = s->regions[k];
        if (g.area < min_area)
            continue;
        g.cx = g.cx / (2.0 * g.area);
        g.cy = g.cy / g.area;
        s->regions[out++] = g;
    }
    s->num_regions = out;
    return out;
}

long xbv_segment_rgb(xbv_seg_t *s, const xbv_lut_t *lut, const uint8_t *img, int w, int h, size_t stride,
                     xbv_order_t order, uint32_t class_mask, int32_t min_area)
{
    if (xbv_seg_runs_rgb(s, lut, img, w, h, stride, order, class_mask))
        return -1;
    return (long)xbv_seg_regions(s, min_area);
}
