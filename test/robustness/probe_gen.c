/* Probe generation (probe_gen.h). */
#include "probe_gen.h"

#include <math.h>
#include <stdbool.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const probe_kind_names[PROBE_KINDS] = {"random", "truncated", "count", "string",
                                                   "wrong-type", "nonfinite", "time", "value"};

void probe_add(probe_list_t *l, int kind, const uint8_t *data, int len, const char *fmt, ...)
{
    if (l->n == l->cap) {
        l->cap = l->cap ? 2 * l->cap : 256;
        l->p = realloc(l->p, sizeof *l->p * (size_t)l->cap);
    }
    probe_t *p = &l->p[l->n++];
    p->kind = kind;
    p->len = len;
    p->data = malloc((size_t)(len > 0 ? len : 1));
    memcpy(p->data, data, (size_t)len);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(p->what, sizeof p->what, fmt, ap);
    va_end(ap);
}

void probe_list_free(probe_list_t *l)
{
    for (int i = 0; i < l->n; i++)
        free(l->p[i].data);
    free(l->p);
    memset(l, 0, sizeof *l);
}

static void put_be(uint8_t *at, uint64_t v, int bytes)
{
    for (int i = bytes - 1; i >= 0; i--, v >>= 8)
        at[i] = (uint8_t)v;
}

static uint64_t get_be(const uint8_t *at, int bytes)
{
    uint64_t v = 0;
    for (int i = 0; i < bytes; i++)
        v = v << 8 | at[i];
    return v;
}

/* ---- the fields of the valid message, from the schema walk ---- */

typedef struct {
    const xb_msg_field_t *f;
    int64_t at, count;
    int is_count; /* an integer another field takes its element count from */
} spot_t;

typedef struct {
    spot_t s[4096];
    int n;
} spots_t;

static void visit(void *ctx, const xb_msg_type_t *in, const xb_msg_field_t *f, int64_t at, int64_t count)
{
    spots_t *sp = ctx;
    if (sp->n == (int)(sizeof sp->s / sizeof sp->s[0]))
        return;
    int idx = (int)(f - in->fields), is_count = 0;
    for (int i = idx + 1; i < in->num_fields; i++)
        is_count |= in->fields[i].fixed_count == 0 && in->fields[i].dim_field == idx;
    sp->s[sp->n++] = (spot_t){f, at, count, is_count};
}

/* ---- probes ---- */

static void truncations(probe_list_t *l, const uint8_t *b, int len, int max)
{
    for (int k = 0; k < len; k++) {
        int cut = k;
        if (len > max) { /* the first and last bytes in full, an even spread between */
            int edge = max / 4;
            if (k >= edge && k < len - edge && (k - edge) % ((len - 2 * edge) / (max / 2) + 1))
                continue;
        }
        probe_add(l, PROBE_TRUNCATED, b, cut, "cut to %d of %d bytes", cut, len);
    }
    uint8_t *longer = malloc((size_t)len + 1);
    memcpy(longer, b, (size_t)len);
    longer[len] = 0;
    probe_add(l, PROBE_TRUNCATED, longer, len + 1, "one byte after the end");
    free(longer);
}

/* -1, -13 and the type's extremes (2^31-1 and -2^31 for an int32 count). */
static void counts(probe_list_t *l, const uint8_t *b, int len, const spot_t *s)
{
    int size = s->f->kind == XB_F_I64 ? 8 : s->f->kind == XB_F_I16 ? 2 : s->f->kind == XB_F_I8 ? 1 : 4;
    int64_t max = size == 8 ? INT64_MAX : ((int64_t)1 << (8 * size - 1)) - 1;
    const int64_t bad[] = {-1, -13, max, -max - 1};
    uint8_t *m = malloc((size_t)len);
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        memcpy(m, b, (size_t)len);
        put_be(m + s->at, (uint64_t)bad[k], size);
        probe_add(l, PROBE_COUNT, m, len, "%s = %lld (count) at byte %lld", s->f->name, (long long)bad[k],
            (long long)s->at);
    }
    free(m);
}

static void strings(probe_list_t *l, const uint8_t *b, int len, const spot_t *s)
{
    static const int32_t bad[] = {-1, 0, 0x7fffffff};
    uint8_t *m = malloc((size_t)len);
    int32_t now = (int32_t)get_be(b + s->at, 4);
    for (size_t k = 0; k < sizeof bad / sizeof bad[0] + 1; k++) {
        int32_t v = k < sizeof bad / sizeof bad[0] ? bad[k] : now + 1;
        memcpy(m, b, (size_t)len);
        put_be(m + s->at, (uint32_t)v, 4);
        probe_add(l, PROBE_STRING, m, len, "%s: string length %d at byte %lld", s->f->name, v, (long long)s->at);
    }
    free(m);
}

static void nonfinite(probe_list_t *l, const uint8_t *b, int len, const spot_t *s)
{
    uint8_t *m = malloc((size_t)len);
    const double vals[] = {NAN, INFINITY, -INFINITY};
    const char *names[] = {"nan", "inf", "-inf"};
    for (int64_t e = 0; e < s->count; e++)
        for (int k = 0; k < 3; k++) {
            memcpy(m, b, (size_t)len);
            int64_t at = s->at + e * (s->f->kind == XB_F_F64 ? 8 : 4);
            if (s->f->kind == XB_F_F64) {
                uint64_t u;
                memcpy(&u, &vals[k], 8);
                put_be(m + at, u, 8);
            } else {
                float fv = (float)vals[k];
                uint32_t u;
                memcpy(&u, &fv, 4);
                put_be(m + at, u, 4);
            }
            probe_add(l, PROBE_NONFINITE, m, len, "%s = %s at byte %lld", s->f->name, names[k], (long long)at);
        }
    free(m);
}

static void times(probe_list_t *l, const xb_msg_type_t *t, const uint8_t *b, int len, const spots_t *sp)
{
    static const int64_t shift[] = {86400000000LL, -86400000000LL, 10000000, -10000000};
    uint8_t *m = malloc((size_t)len);
    for (int i = 0; i < sp->n; i++) {
        const spot_t *s = &sp->s[i];
        /* the message's own utime, and the capture time the tracker could take as "newest" */
        bool frame_time = !strcmp(t->name, "detections_t") && !strcmp(s->f->name, "frame_utime");
        if (s->f->kind != XB_F_I64 || s->count != 1 || !(s->at == t->utime_at || frame_time))
            continue;
        for (size_t k = 0; k < sizeof shift / sizeof shift[0]; k++) {
            memcpy(m, b, (size_t)len);
            put_be(m + s->at, get_be(b + s->at, 8) + (uint64_t)shift[k], 8);
            probe_add(l, PROBE_TIME, m, len, "%s %+.0f s", s->f->name, (double)shift[k] * 1e-6);
        }
    }
    free(m);
}

/* The smallest message of type t: zeros, empty arrays, "" strings. */
static int minimal(const xb_msg_type_t *t, uint8_t *out)
{
    static const int size[] = {[XB_F_I8] = 1, [XB_F_BYTE] = 1, [XB_F_BOOL] = 1, [XB_F_I16] = 2,
                               [XB_F_I32] = 4, [XB_F_I64] = 8, [XB_F_F32] = 4, [XB_F_F64] = 8};
    int n = 0;
    for (int i = 0; i < t->num_fields; i++) {
        const xb_msg_field_t *f = &t->fields[i];
        for (int k = 0; k < f->fixed_count; k++) {
            if (f->kind == XB_F_STRUCT) {
                n += minimal(f->type, out + n);
            } else if (f->kind == XB_F_STRING) {
                put_be(out + n, 1, 4);
                out[n + 4] = 0;
                n += 5;
            } else {
                memset(out + n, 0, (size_t)size[f->kind]);
                n += size[f->kind];
            }
        }
    }
    return n;
}

static void wrong_types(probe_list_t *l, const xb_msg_type_t *t)
{
    static uint8_t m[1 << 16];
    for (const xb_msg_type_t *const *o = xb_msg_all_types; *o; o++) {
        if (*o == t || (*o)->min_size + 8 > (int)sizeof m)
            continue;
        put_be(m, (uint64_t)(*o)->hash(), 8);
        int n = 8 + minimal(*o, m + 8);
        probe_add(l, PROBE_WRONG_TYPE, m, n, "a %s", (*o)->name);
    }
}

static void randoms(probe_list_t *l, const uint8_t *b, int len, unsigned seed)
{
    srand(seed);
    int cap = 2 * len + 64;
    uint8_t *m = malloc((size_t)cap);
    for (int k = 0; k < 32; k++) {
        int n = 1 + rand() % cap;
        for (int i = 0; i < n; i++)
            m[i] = (uint8_t)rand();
        if (k % 2 && n >= 8)
            memcpy(m, b, 8); /* past the fingerprint: into the field walk */
        probe_add(l, PROBE_RANDOM, m, n, "%d random bytes%s", n, k % 2 && n >= 8 ? " after the fingerprint" : "");
    }
    free(m);
}

int probe_generate(probe_list_t *l, const xb_msg_type_t *t, const uint8_t *buf, int len, int max_truncations,
                   unsigned seed)
{
    static spots_t sp;
    sp.n = 0;
    if (xb_msg_visit(t, buf, len, visit, &sp) < 0)
        return -1;
    randoms(l, buf, len, seed);
    truncations(l, buf, len, max_truncations);
    for (int i = 0; i < sp.n; i++) {
        const spot_t *s = &sp.s[i];
        if (s->is_count)
            counts(l, buf, len, s);
        else if (s->f->kind == XB_F_STRING)
            strings(l, buf, len, s);
        else if (s->f->kind == XB_F_F64 || s->f->kind == XB_F_F32)
            nonfinite(l, buf, len, s);
    }
    wrong_types(l, t);
    times(l, t, buf, len, &sp);
    return 0;
}
