/* Row classification of xbv_classify.h. */
#include "xbv_classify.h"

#include <string.h>

static void classify_plain(const uint8_t *restrict p, uint8_t *restrict out, int w, const uint8_t *restrict table,
                           int bits, int ri, int bi)
{
    const int sh = 8 - bits, s1 = bits, s2 = 2 * bits;
    for (int x = 0; x < w; x++, p += 3)
        out[x] = table[((unsigned)(p[ri] >> sh) << s2) | ((unsigned)(p[1] >> sh) << s1) | (unsigned)(p[bi] >> sh)];
}

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

typedef struct {
    __m256i shuf, weights, low5, pick, order;
} gather_t;

/* The classes of the eight pixels at q (reads 28 bytes) into out[0..7]. */
__attribute__((target("avx2"))) static inline void classify8(const uint8_t *q, const uint8_t *table,
                                                              const gather_t *g, uint8_t *out)
{
    __m256i v = _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_loadu_si128((const __m128i *)q)),
                                        _mm_loadu_si128((const __m128i *)(q + 12)), 1);
    v = _mm256_shuffle_epi8(v, g->shuf);
    v = _mm256_and_si256(_mm256_srli_epi16(v, 3), g->low5);
    __m256i t = _mm256_maddubs_epi16(v, g->weights);
    __m256i id = _mm256_add_epi16(_mm256_slli_epi16(t, 5), _mm256_unpackhi_epi64(t, t));
    /* the four indices of each lane sit in its low 64 bits */
    __m128i id8 = _mm256_castsi256_si128(_mm256_permute4x64_epi64(id, 0x08));
    __m256i cls = _mm256_i32gather_epi32((const int *)table, _mm256_cvtepu16_epi32(id8), 1);
    cls = _mm256_permutevar8x32_epi32(_mm256_shuffle_epi8(cls, g->pick), g->order);
    _mm_storel_epi64((__m128i *)out, _mm256_castsi256_si128(cls));
}

/* Which of the 96 bytes of the 32 pixels at q lie within the per-byte limits lo[3], hi[3]: bit i of
 * in[i / 32] for byte i. */
__attribute__((target("avx2"))) static inline void in_box32(const uint8_t *q, const __m256i *lo, const __m256i *hi,
                                                             uint32_t in[3])
{
    for (int k = 0; k < 3; k++) {
        __m256i v = _mm256_loadu_si256((const __m256i *)(q + 32 * k));
        __m256i ok = _mm256_and_si256(_mm256_cmpeq_epi8(_mm256_max_epu8(v, lo[k]), v),
                                      _mm256_cmpeq_epi8(_mm256_min_epu8(v, hi[k]), v));
        in[k] = (uint32_t)_mm256_movemask_epi8(ok);
    }
}

/* How far ahead the classifier prefetches: about two rows at 768 px, and
 * enough lines in flight to hide DRAM latency at a frame's streaming rate. */
#ifndef PREFETCH_AHEAD /* -DPREFETCH_AHEAD=N builds try other distances */
#define PREFETCH_AHEAD 4096
#endif

/* Classes of a 5-bit LUT for pixels [0, n), n leaving 4 readable bytes past
 * the last 8-pixel group; returns n.  The table has 3 readable bytes past
 * its end (xbv_lut_init pads it) for the 32-bit gathers.  Blocks of 32
 * pixels inside the LUT's NONE box skip the table (bit x/32 of pure set).
 * Every step prefetches PREFETCH_AHEAD bytes ahead into L2 (not L1, where
 * the table lives), so the frame streams in while the row is worked on
 * instead of in bursts. */
__attribute__((target("avx2"))) static int classify5_avx2(const uint8_t *p, int w, const xbv_classifier_t *c,
                                                           uint8_t *out, uint64_t *pure)
{
    const int bgr = c->order == XBV_BGR;
    /* Per 128-bit lane, 4 pixels (12 bytes) -> R0 G0 R1 G1 R2 G2 R3 G3 | B0 0 B1 0 B2 0 B3 0. */
    const int r = bgr ? 2 : 0, b = bgr ? 0 : 2;
    gather_t g;
    g.shuf = _mm256_setr_epi8(r, 1, r + 3, 4, r + 6, 7, r + 9, 10, b, -1, b + 3, -1, b + 6, -1, b + 9, -1, /* lane 0 */
                              r, 1, r + 3, 4, r + 6, 7, r + 9, 10, b, -1, b + 3, -1, b + 6, -1, b + 9, -1);
    g.weights = _mm256_setr_epi8(32, 1, 32, 1, 32, 1, 32, 1, 1, 0, 1, 0, 1, 0, 1, 0, /* R*32+G, B */
                                 32, 1, 32, 1, 32, 1, 32, 1, 1, 0, 1, 0, 1, 0, 1, 0);
    g.low5 = _mm256_set1_epi8(0x1f);
    /* byte 0 of each gathered dword -> the low 4 bytes of each lane */
    g.pick = _mm256_setr_epi8(0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, /* lane 0 */
                              0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1);
    g.order = _mm256_setr_epi32(0, 4, 1, 1, 1, 1, 1, 1);
    const uint8_t *table = c->lut->table;
    int x = 0;
    if (c->box) {
        __m256i lo[3], hi[3];
        for (int k = 0; k < 3; k++) {
            lo[k] = _mm256_loadu_si256((const __m256i *)(c->box_lo + 32 * k));
            hi[k] = _mm256_loadu_si256((const __m256i *)(c->box_hi + 32 * k));
        }
        const __m256i none = _mm256_set1_epi8((char)XBV_LUT_NONE);
        for (; x + 34 <= w; x += 32) {
            const uint8_t *q = p + 3 * x;
            _mm_prefetch((const char *)q + PREFETCH_AHEAD, _MM_HINT_T1);
            _mm_prefetch((const char *)q + PREFETCH_AHEAD + 64, _MM_HINT_T1);
            uint32_t in[3];
            in_box32(q, lo, hi, in);
            if ((in[0] & in[1] & in[2]) == 0xffffffffu) {
                _mm256_storeu_si256((__m256i *)(out + x), none);
                if (pure)
                    pure[x >> 11] |= 1ull << ((x >> 5) & 63);
                continue;
            }
            /* A mixed block (a line, a robot): only its 8-pixel groups with a byte outside the box are looked up. */
            unsigned __int128 bits = (unsigned __int128)in[2] << 64 | (uint64_t)in[1] << 32 | in[0];
            for (int k = 0; k < 4; k++, bits >>= 24) {
                if (((uint32_t)bits & 0xffffffu) == 0xffffffu)
                    _mm_storel_epi64((__m128i *)(out + x + 8 * k), _mm256_castsi256_si128(none));
                else
                    classify8(q + 24 * k, table, &g, out + x + 8 * k);
            }
        }
    }
    for (; x + 10 <= w; x += 8) {
        _mm_prefetch((const char *)p + 3 * x + PREFETCH_AHEAD, _MM_HINT_T1);
        classify8(p + 3 * x, table, &g, out + x);
    }
    return x;
}

int xbv_classify_vectorised(void) { return __builtin_cpu_supports("avx2"); }
#else
int xbv_classify_vectorised(void) { return 0; }
#endif

void xbv_classifier_prepare(xbv_classifier_t *c, const xbv_lut_t *lut, xbv_order_t order)
{
    c->lut = lut;
    c->order = order;
    c->box = lut->box_valid;
    /* channel (R 0, G 1, B 2) of each byte of a pixel in memory */
    const int chan[3] = {order == XBV_BGR ? 2 : 0, 1, order == XBV_BGR ? 0 : 2};
    for (int i = 0, k = 0; i < 96; i++, k = k == 2 ? 0 : k + 1) {
        c->box_lo[i] = lut->box_lo[chan[k]];
        c->box_hi[i] = lut->box_hi[chan[k]];
    }
}

void xbv_classify_row_prepared(const xbv_classifier_t *c, const uint8_t *px, int w, uint8_t *out, uint64_t *pure)
{
    const xbv_lut_t *lut = c->lut;
    int ri = c->order == XBV_BGR ? 2 : 0, bi = c->order == XBV_BGR ? 0 : 2, done = 0;
    if (pure)
        memset(pure, 0, XBV_PURE_WORDS(w) * sizeof *pure);
#if defined(__x86_64__) && defined(__GNUC__)
    if (lut->bits == 5 && __builtin_cpu_supports("avx2"))
        done = classify5_avx2(px, w, c, out, pure);
#endif
    classify_plain(px + 3 * done, out + done, w - done, lut->table, lut->bits, ri, bi);
}

void xbv_classify_row(const xbv_lut_t *lut, const uint8_t *px, int w, xbv_order_t order, uint8_t *out)
{
    xbv_classifier_t c;
    xbv_classifier_prepare(&c, lut, order);
    xbv_classify_row_prepared(&c, px, w, out, NULL);
}

int xbv_classify_image(const xbv_lut_t *lut, const uint8_t *img, int w, int h, size_t stride, xbv_order_t order,
                       uint8_t *out, size_t out_stride)
{
    if (!lut || !lut->table || !img || !out || w <= 0 || h <= 0 || stride < (size_t)w * 3 || out_stride < (size_t)w)
        return -1;
    xbv_classifier_t c;
    xbv_classifier_prepare(&c, lut, order);
    for (int y = 0; y < h; y++)
        xbv_classify_row_prepared(&c, img + (size_t)y * stride, w, out + (size_t)y * out_stride, NULL);
    return 0;
}

/* carpet, white, green, orange, yellow, blue, black, none */
const uint8_t xbv_class_palette[8][3] = {{0, 90, 0},     {255, 255, 255}, {0, 255, 0}, {255, 128, 0},
                                         {255, 255, 0}, {0, 0, 255},     {60, 60, 60}, {255, 0, 255}};

int xbv_class_colours(const uint8_t *cls, int w, int h, size_t cls_stride, uint8_t *out, size_t out_stride, int bgr)
{
    if (!cls || !out || w <= 0 || h <= 0 || cls_stride < (size_t)w || out_stride < (size_t)w * 3)
        return -1;
    for (int y = 0; y < h; y++) {
        const uint8_t *c = cls + (size_t)y * cls_stride;
        uint8_t *o = out + (size_t)y * out_stride;
        for (int x = 0; x < w; x++, o += 3) {
            const uint8_t *p = xbv_class_palette[c[x] < 7 ? c[x] : 7];
            o[0] = p[bgr ? 2 : 0];
            o[1] = p[1];
            o[2] = p[bgr ? 0 : 2];
        }
    }
    return 0;
}
