/* Row classification of xbv_classify.h. */
#include "xbv_classify.h"

static void classify_plain(const uint8_t *restrict p, uint8_t *restrict out, int w, const uint8_t *restrict table,
                           int bits, int ri, int bi)
{
    const int sh = 8 - bits, s1 = bits, s2 = 2 * bits;
    for (int x = 0; x < w; x++, p += 3)
        out[x] = table[((unsigned)(p[ri] >> sh) << s2) | ((unsigned)(p[1] >> sh) << s1) | (unsigned)(p[bi] >> sh)];
}

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

/* Classes of a 5-bit LUT for pixels [0, n), n leaving 4 readable bytes past
 * the last 8-pixel group; returns n.  The table has 3 readable bytes past
 * its end (xbv_lut_init pads it) for the 32-bit gathers. */
__attribute__((target("avx2"))) static int classify5_avx2(const uint8_t *p, int w, int bgr, const uint8_t *table,
                                                           uint8_t *out)
{
    /* Per 128-bit lane, 4 pixels (12 bytes) -> R0 G0 R1 G1 R2 G2 R3 G3 | B0 0 B1 0 B2 0 B3 0. */
    const int r = bgr ? 2 : 0, b = bgr ? 0 : 2;
    const __m256i shuf = _mm256_setr_epi8(
        r, 1, r + 3, 4, r + 6, 7, r + 9, 10, b, -1, b + 3, -1, b + 6, -1, b + 9, -1, /* lane 0 */
        r, 1, r + 3, 4, r + 6, 7, r + 9, 10, b, -1, b + 3, -1, b + 6, -1, b + 9, -1);
    const __m256i weights = _mm256_setr_epi8(32, 1, 32, 1, 32, 1, 32, 1, 1, 0, 1, 0, 1, 0, 1, 0, /* R*32+G, B */
                                             32, 1, 32, 1, 32, 1, 32, 1, 1, 0, 1, 0, 1, 0, 1, 0);
    const __m256i low5 = _mm256_set1_epi8(0x1f);
    /* byte 0 of each gathered dword -> the low 4 bytes of each lane */
    const __m256i pick = _mm256_setr_epi8(0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, /* lane 0 */
                                          0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1);
    const __m256i gather_order = _mm256_setr_epi32(0, 4, 1, 1, 1, 1, 1, 1);
    int x = 0;
    for (; x + 10 <= w; x += 8) {
        const uint8_t *q = p + 3 * x;
        __m256i v = _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_loadu_si128((const __m128i *)q)),
                                            _mm_loadu_si128((const __m128i *)(q + 12)), 1);
        v = _mm256_shuffle_epi8(v, shuf);
        v = _mm256_and_si256(_mm256_srli_epi16(v, 3), low5);
        __m256i t = _mm256_maddubs_epi16(v, weights);
        __m256i id = _mm256_add_epi16(_mm256_slli_epi16(t, 5), _mm256_unpackhi_epi64(t, t));
        /* the four indices of each lane sit in its low 64 bits */
        __m128i id8 = _mm256_castsi256_si128(_mm256_permute4x64_epi64(id, 0x08));
        __m256i cls = _mm256_i32gather_epi32((const int *)table, _mm256_cvtepu16_epi32(id8), 1);
        cls = _mm256_permutevar8x32_epi32(_mm256_shuffle_epi8(cls, pick), gather_order);
        _mm_storel_epi64((__m128i *)(out + x), _mm256_castsi256_si128(cls));
    }
    return x;
}

int xbv_classify_vectorised(void) { return __builtin_cpu_supports("avx2"); }
#else
int xbv_classify_vectorised(void) { return 0; }
#endif

void xbv_classify_row(const xbv_lut_t *lut, const uint8_t *px, int w, xbv_order_t order, uint8_t *out)
{
    int ri = order == XBV_BGR ? 2 : 0, bi = order == XBV_BGR ? 0 : 2, done = 0;
#if defined(__x86_64__) && defined(__GNUC__)
    if (lut->bits == 5 && __builtin_cpu_supports("avx2"))
        done = classify5_avx2(px, w, order == XBV_BGR, lut->table, out);
#endif
    classify_plain(px + 3 * done, out + done, w - done, lut->table, lut->bits, ri, bi);
}

int xbv_classify_image(const xbv_lut_t *lut, const uint8_t *img, int w, int h, size_t stride, xbv_order_t order,
                       uint8_t *out, size_t out_stride)
{
    if (!lut || !lut->table || !img || !out || w <= 0 || h <= 0 || stride < (size_t)w * 3 || out_stride < (size_t)w)
        return -1;
    for (int y = 0; y < h; y++)
        xbv_classify_row(lut, img + (size_t)y * stride, w, order, out + (size_t)y * out_stride);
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
