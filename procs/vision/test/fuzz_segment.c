/* libFuzzer target: classification + segmentation on arbitrary images.
 * Bytes 0-2 choose width, height and class mask; the rest are pixels.  The
 * regions must account for every pixel of a segmented class exactly once,
 * lie inside their boxes, and the RGB path (AVX2 or plain) must give the
 * same regions as segmenting the per-pixel classified image.  With bit 7
 * of byte 2 the table gets a NONE box (the classifier's carpet shortcut)
 * and most pixel bytes are folded into it. */
#include <stdlib.h>
#include <string.h>

#include "../xbv_segment.h"

static int cmp_region(const void *a, const void *b)
{
    const xbv_region_t *x = a, *y = b;
    if (x->cls != y->cls)
        return x->cls - y->cls;
    if (x->y0 != y->y0)
        return x->y0 - y->y0;
    if (x->x0 != y->x0)
        return x->x0 - y->x0;
    return x->area - y->area;
}

static void check_regions(const xbv_seg_t *s, const uint8_t *cls, int w, int h, uint32_t mask)
{
    long masked = 0, sum = 0;
    for (int i = 0; i < w * h; i++)
        masked += cls[i] < 32 && ((mask >> cls[i]) & 1);
    for (size_t i = 0; i < s->num_regions; i++) {
        const xbv_region_t *g = &s->regions[i];
        sum += g->area;
        if (!((mask >> g->cls) & 1) || g->cx < g->x0 || g->cx > g->x1 || g->cy < g->y0 || g->cy > g->y1 ||
            g->area > (long)(g->x1 - g->x0 + 1) * (g->y1 - g->y0 + 1))
            abort();
    }
    if (!s->overflow && sum != masked)
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 4)
        return 0;
    int w = 1 + data[0] % 80, h = 1 + data[1] % 40;
    uint32_t mask = data[2] & 0x7f;
    int boxed = data[2] >> 7;
    data += 3;
    size -= 3;
    xbv_lut_t lut;
    if (xbv_lut_init(&lut, 5))
        return 0;
    for (size_t i = 0; i < lut.size; i++) /* a fixed, scattered table */
        lut.table[i] = (uint8_t)((i * 2654435761u >> 13) % 8 == 7 ? XBV_LUT_NONE : (i * 2654435761u >> 13) % 8);
    uint8_t *rgb = calloc((size_t)w * h * 3, 1), *cls = malloc((size_t)w * h);
    memcpy(rgb, data, size < (size_t)w * h * 3 ? size : (size_t)w * h * 3);
    if (boxed) {
        for (int r = 2; r <= 9; r++) /* NONE for the colours 16..79 in every channel */
            for (int g = 2; g <= 9; g++)
                for (int b = 2; b <= 9; b++)
                    lut.table[(r << 10) | (g << 5) | b] = XBV_LUT_NONE;
        const double seed[3] = {40, 40, 40};
        if (xbv_lut_set_none_box(&lut, seed) != 1)
            abort();
        for (int i = 0; i < w * h * 3; i++) /* bytes below 240 into the box, the rest anywhere */
            rgb[i] = rgb[i] < 240 ? (uint8_t)(16 + rgb[i] % 64) : (uint8_t)(rgb[i] * 7);
    }
    for (int i = 0; i < w * h; i++)
        cls[i] = lut.table[xbv_lut_index(&lut, rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2])];
    xbv_seg_t a, b;
    if (xbv_seg_init(&a, w, h, (size_t)w * h, (size_t)w * h) || xbv_seg_init(&b, w, h, (size_t)w * h, (size_t)w * h))
        abort();
    for (int order = 0; order < 2; order++) {
        if (order) /* BGR: the same pixels read the other way round */
            for (int i = 0; i < w * h; i++)
                cls[i] = lut.table[xbv_lut_index(&lut, rgb[3 * i + 2], rgb[3 * i + 1], rgb[3 * i])];
        if (xbv_segment_rgb(&a, &lut, rgb, w, h, (size_t)w * 3, (xbv_order_t)order, mask, 1) < 0 ||
            xbv_seg_runs_classes(&b, cls, w, h, (size_t)w, mask))
            abort();
        xbv_seg_regions(&b, 1);
        check_regions(&b, cls, w, h, mask);
        if (a.num_regions != b.num_regions)
            abort();
        qsort(a.regions, a.num_regions, sizeof *a.regions, cmp_region);
        qsort(b.regions, b.num_regions, sizeof *b.regions, cmp_region);
        for (size_t i = 0; i < a.num_regions; i++)
            if (cmp_region(&a.regions[i], &b.regions[i]) || a.regions[i].x1 != b.regions[i].x1 ||
                a.regions[i].y1 != b.regions[i].y1)
                abort();
    }
    xbv_seg_free(&a);
    xbv_seg_free(&b);
    xbv_lut_free(&lut);
    free(rgb);
    free(cls);
    return 0;
}
