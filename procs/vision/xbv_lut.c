/* LUT storage and file format of xbv_lut.h. */
#include "xbv_lut.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char kMagic[8] = {'X', 'B', 'L', 'U', 'T', 0, 0, 0};

int xbv_lut_init(xbv_lut_t *lut, int bits)
{
    memset(lut, 0, sizeof *lut);
    if (bits < XBV_LUT_MIN_BITS || bits > XBV_LUT_MAX_BITS)
        return -1;
    lut->bits = bits;
    lut->size = (size_t)1 << (3 * bits);
    /* 64-byte aligned; 64 bytes of padding let vector code read 32-bit words at any entry. */
    lut->table = aligned_alloc(64, lut->size + 64);
    if (!lut->table)
        return -1;
    memset(lut->table, XBV_LUT_NONE, lut->size);
    return 0;
}

void xbv_lut_free(xbv_lut_t *lut)
{
    free(lut->table);
    memset(lut, 0, sizeof *lut);
}

/* 1 if every cell of the box [lo, hi] (cell coordinates, R G B) is NONE. */
static int box_none(const xbv_lut_t *lut, const int lo[3], const int hi[3])
{
    int b = lut->bits;
    for (int r = lo[0]; r <= hi[0]; r++)
        for (int g = lo[1]; g <= hi[1]; g++)
            for (int c = lo[2]; c <= hi[2]; c++)
                if (lut->table[((size_t)r << (2 * b)) | ((size_t)g << b) | (size_t)c] != XBV_LUT_NONE)
                    return 0;
    return 1;
}

int xbv_lut_set_none_box(xbv_lut_t *lut, const double seed[3])
{
    int n = 1 << lut->bits, s = 8 - lut->bits, lo[3], hi[3];
    lut->box_valid = 0;
    for (int k = 0; k < 3; k++) {
        if (!(seed[k] >= 0 && seed[k] <= 255))
            return 0;
        lo[k] = hi[k] = (int)seed[k] >> s;
    }
    if (!box_none(lut, lo, hi))
        return 0;
    for (int grown = 1; grown;) {
        grown = 0;
        for (int side = 0; side < 6; side++) {
            int k = side / 2, slab_lo[3], slab_hi[3];
            for (int j = 0; j < 3; j++)
                slab_lo[j] = lo[j], slab_hi[j] = hi[j];
            if (side % 2 ? hi[k] + 1 >= n : lo[k] == 0)
                continue;
            slab_lo[k] = slab_hi[k] = side % 2 ? hi[k] + 1 : lo[k] - 1;
            if (box_none(lut, slab_lo, slab_hi)) {
                (side % 2 ? hi : lo)[k] = slab_lo[k];
                grown = 1;
            }
        }
    }
    for (int k = 0; k < 3; k++) {
        lut->box_lo[k] = (uint8_t)(lo[k] << s);
        lut->box_hi[k] = (uint8_t)((hi[k] << s) | ((1 << s) - 1));
    }
    lut->box_valid = 1;
    return 1;
}

/* Pixels of px whose cells lie in the slab [lo, hi]. */
static size_t count_in(const uint8_t (*px)[3], size_t n, int s, const int lo[3], const int hi[3])
{
    size_t c = 0;
    for (size_t i = 0; i < n; i++) {
        int in = 1;
        for (int k = 0; k < 3 && in; k++)
            in = (px[i][k] >> s) >= lo[k] && (px[i][k] >> s) <= hi[k];
        c += in;
    }
    return c;
}

int xbv_lut_fit_none_box(xbv_lut_t *lut, const uint8_t (*px)[3], size_t n)
{
    int nc = 1 << lut->bits, s = 8 - lut->bits, lo[3], hi[3];
    lut->box_valid = 0;
    if (n == 0)
        return 0;
    for (int k = 0; k < 3; k++) { /* the median of each channel, by counting */
        size_t hist[256] = {0}, seen = 0;
        for (size_t i = 0; i < n; i++)
            hist[px[i][k]]++;
        int v = 0;
        while ((seen += hist[v]) <= n / 2)
            v++;
        lo[k] = hi[k] = v >> s;
    }
    if (!box_none(lut, lo, hi))
        return 0;
    for (;;) {
        int best = -1;
        size_t gain = 0;
        for (int side = 0; side < 6; side++) {
            int k = side / 2, slab_lo[3], slab_hi[3];
            if (side % 2 ? hi[k] + 1 >= nc : lo[k] == 0)
                continue;
            for (int j = 0; j < 3; j++)
                slab_lo[j] = lo[j], slab_hi[j] = hi[j];
            slab_lo[k] = slab_hi[k] = side % 2 ? hi[k] + 1 : lo[k] - 1;
            size_t g = count_in(px, n, s, slab_lo, slab_hi);
            if (g > gain && box_none(lut, slab_lo, slab_hi)) {
                gain = g;
                best = side;
            }
        }
        if (best < 0)
            break;
        if (best % 2)
            hi[best / 2]++;
        else
            lo[best / 2]--;
    }
    for (int k = 0; k < 3; k++) {
        lut->box_lo[k] = (uint8_t)(lo[k] << s);
        lut->box_hi[k] = (uint8_t)((hi[k] << s) | ((1 << s) - 1));
    }
    lut->box_valid = 1;
    return 1;
}

void xbv_lut_cell_rgb(const xbv_lut_t *lut, size_t index, double rgb[3])
{
    int b = lut->bits;
    size_t m = ((size_t)1 << b) - 1;
    double step = (double)(1 << (8 - b));
    rgb[0] = ((index >> (2 * b)) & m) * step + (step - 1) / 2;
    rgb[1] = ((index >> b) & m) * step + (step - 1) / 2;
    rgb[2] = (index & m) * step + (step - 1) / 2;
}

static void put32(uint8_t *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (uint8_t)(v >> (8 * i));
}

static uint32_t get32(const uint8_t *p) { return p[0] | p[1] << 8 | p[2] << 16 | (uint32_t)p[3] << 24; }

int xbv_lut_save(const xbv_lut_t *lut, const char *path, char *err, size_t errlen)
{
    uint8_t hdr[16];
    memcpy(hdr, kMagic, 8);
    put32(hdr + 8, XBV_LUT_VERSION);
    put32(hdr + 12, (uint32_t)lut->bits);
    FILE *f = fopen(path, "wb");
    if (!f) {
        snprintf(err, errlen, "cannot write LUT '%s': %s", path, strerror(errno));
        return -1;
    }
    int ok = fwrite(hdr, 1, 16, f) == 16 && fwrite(lut->table, 1, lut->size, f) == lut->size;
    ok = (fclose(f) == 0) && ok;
    if (!ok) {
        snprintf(err, errlen, "cannot write LUT '%s': %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

int xbv_lut_load(xbv_lut_t *lut, const char *path, char *err, size_t errlen)
{
    memset(lut, 0, sizeof *lut);
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "cannot open LUT '%s': %s", path, strerror(errno));
        return -1;
    }
    uint8_t hdr[16];
    int rc = -1;
    if (fread(hdr, 1, 16, f) != 16 || memcmp(hdr, kMagic, 8) != 0) {
        snprintf(err, errlen, "LUT '%s': not a LUT file (bad magic)", path);
    } else if (get32(hdr + 8) != XBV_LUT_VERSION) {
        snprintf(err, errlen, "LUT '%s': version %u, expected %d", path, get32(hdr + 8), XBV_LUT_VERSION);
    } else if (xbv_lut_init(lut, (int)get32(hdr + 12)) != 0) {
        snprintf(err, errlen, "LUT '%s': %u bits per channel, expected %d..%d", path, get32(hdr + 12),
                 XBV_LUT_MIN_BITS, XBV_LUT_MAX_BITS);
    } else {
        size_t got = fread(lut->table, 1, lut->size, f);
        int extra = fgetc(f) != EOF;
        if (got != lut->size || extra)
            snprintf(err, errlen, "LUT '%s': wrong size (%s %zu table bytes for %d bits)", path,
                     extra ? "more than" : "fewer than", lut->size, lut->bits);
        else
            rc = 0;
        for (size_t i = 0; rc == 0 && i < lut->size; i++)
            if (lut->table[i] >= 7 && lut->table[i] != XBV_LUT_NONE) {
                snprintf(err, errlen, "LUT '%s': entry %zu has unknown class %u", path, i, lut->table[i]);
                rc = -1;
            }
    }
    fclose(f);
    if (rc)
        xbv_lut_free(lut);
    return rc;
}
