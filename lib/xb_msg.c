/* The schema walk behind xb_msg_check (see xb_msg.h). */
#include "xb_msg.h"

#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

/* Nested structs deeper than this are a malformed schema, not a message. */
#define MAX_DEPTH 8
/* Longest string any of our messages carries (names, reasons, errors). */
#define MAX_STRING (1 << 20)
#define MAX_FIELDS 64

typedef struct {
    const uint8_t *b;
    int64_t len, pos;
    char *why;
    size_t why_len;
    bool finite; /* also every float and double must be finite */
    xb_msg_visit_fn visit; /* xb_msg_visit: told of every field as it is passed */
    void *visit_ctx;
    const xb_msg_type_t *in; /* the struct whose field is being walked */
} cursor_t;

static int fail(cursor_t *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int fail(cursor_t *c, const char *fmt, ...)
{
    if (c->why && c->why_len) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(c->why, c->why_len, fmt, ap);
        va_end(ap);
    }
    return -1;
}

static int64_t be(const uint8_t *p, int n)
{
    uint64_t v = 0;
    for (int i = 0; i < n; i++)
        v = v << 8 | p[i];
    /* sign-extend n-byte two's complement */
    if (n < 8 && (v >> (8 * n - 1)) & 1)
        v |= ~(uint64_t)0 << (8 * n);
    return (int64_t)v;
}

static int prim_size(xb_field_kind_t k)
{
    switch (k) {
    case XB_F_I8: case XB_F_BYTE: case XB_F_BOOL: return 1;
    case XB_F_I16: return 2;
    case XB_F_I32: case XB_F_F32: return 4;
    case XB_F_I64: case XB_F_F64: return 8;
    default: return 0;
    }
}

static int walk_struct(cursor_t *c, const xb_msg_type_t *t, int depth);

/* NaN and infinities: no field of ours means them (xb_msg_check_values). */
static int check_finite(cursor_t *c, const xb_msg_field_t *f, int64_t count)
{
    int size = f->kind == XB_F_F64 ? 8 : 4;
    for (int64_t i = 0; i < count; i++) {
        const uint8_t *p = c->b + c->pos + i * size;
        uint64_t bits = (uint64_t)be(p, size);
        double v;
        if (size == 8) {
            memcpy(&v, &bits, 8);
        } else {
            uint32_t b32 = (uint32_t)bits;
            float fv;
            memcpy(&fv, &b32, 4);
            v = fv;
        }
        if (!isfinite(v))
            return fail(c, "%s = %s at byte %lld", f->name, isnan(v) ? "nan" : v > 0 ? "inf" : "-inf",
                        (long long)(c->pos + i * size));
    }
    return 0;
}

static int walk_strings(cursor_t *c, const xb_msg_field_t *f, int64_t count)
{
    int64_t max = f->max ? f->max : MAX_STRING;
    for (int64_t i = 0; i < count; i++) {
        if (c->len - c->pos < 4)
            return fail(c, "%s: string length cut off at byte %lld", f->name, (long long)c->pos);
        int64_t n = be(c->b + c->pos, 4);
        if (n < 1 || n - 1 > max || n > c->len - c->pos - 4)
            return fail(c, "%s: string length %lld at byte %lld (%lld bytes left, at most %lld)", f->name,
                        (long long)n, (long long)c->pos, (long long)(c->len - c->pos - 4), (long long)max);
        /* exactly one NUL, at the end: the C bindings' strings are C strings */
        if (memchr(c->b + c->pos + 4, 0, (size_t)n) != c->b + c->pos + 4 + n - 1)
            return fail(c, "%s: string at byte %lld does not end in its only NUL", f->name, (long long)c->pos);
        if (c->visit)
            c->visit(c->visit_ctx, c->in, f, c->pos, 1);
        c->pos += 4 + n;
    }
    return 0;
}

/* The element count of field f; counts come from earlier integer fields. */
static int field_count(cursor_t *c, const xb_msg_field_t *f, const int64_t *ints, int64_t *count)
{
    *count = f->fixed_count ? f->fixed_count : ints[f->dim_field];
    if (*count < 0)
        return fail(c, "%s: count %lld is negative", f->name, (long long)*count);
    if (f->fixed_count == 1)
        return 0; /* a scalar: walk_field says if it is cut off */
    if (f->max && *count > f->max && f->fixed_count == 0)
        return fail(c, "%s: count %lld above its limit %lld", f->name, (long long)*count, (long long)f->max);
    /* Bounds the decoder's allocation by the bytes that are really there. */
    if (*count > (c->len - c->pos) / (f->min_size > 0 ? f->min_size : 1))
        return fail(c, "%s: count %lld does not fit the %lld bytes left at byte %lld", f->name, (long long)*count,
                    (long long)(c->len - c->pos), (long long)c->pos);
    return 0;
}

static int walk_field(cursor_t *c, const xb_msg_field_t *f, int64_t count, int64_t *int_value, int depth)
{
    if (f->kind == XB_F_STRING)
        return walk_strings(c, f, count);
    if (f->kind == XB_F_STRUCT) {
        for (int64_t i = 0; i < count; i++)
            if (walk_struct(c, f->type, depth + 1) < 0)
                return -1;
        return 0;
    }
    int64_t n = prim_size(f->kind) * count;
    if (n > c->len - c->pos)
        return fail(c, "%s: cut off at byte %lld", f->name, (long long)c->pos);
    if (c->finite && (f->kind == XB_F_F32 || f->kind == XB_F_F64) && check_finite(c, f, count) < 0)
        return -1;
    if (c->visit && count > 0)
        c->visit(c->visit_ctx, c->in, f, c->pos, count);
    if (count == 1 && f->fixed_count == 1 && f->kind != XB_F_F32 && f->kind != XB_F_F64)
        *int_value = be(c->b + c->pos, prim_size(f->kind));
    c->pos += n;
    return 0;
}

static int walk_struct(cursor_t *c, const xb_msg_type_t *t, int depth)
{
    if (depth > MAX_DEPTH || t->num_fields > MAX_FIELDS)
        return fail(c, "%s: schema nested too deep", t->name);
    int64_t ints[MAX_FIELDS];
    for (int i = 0; i < t->num_fields; i++) {
        const xb_msg_field_t *f = &t->fields[i];
        c->in = t;
        int64_t count;
        ints[i] = 0;
        if (field_count(c, f, ints, &count) < 0 || walk_field(c, f, count, &ints[i], depth) < 0) {
            if (depth == 0 || !c->why)
                return -1;
            /* name the enclosing struct so the reason reads "robots.team_name: ..." */
            char inner[200];
            snprintf(inner, sizeof inner, "%s", c->why);
            return fail(c, "%s.%s", t->name, inner);
        }
    }
    return 0;
}

static int check(const xb_msg_type_t *t, const void *buf, int len, char *why, size_t why_len, bool finite)
{
    cursor_t c = {buf, len, 0, why, why_len, finite, NULL, NULL, NULL};
    if (why && why_len)
        why[0] = 0;
    if (!buf || len < 8)
        return fail(&c, "%d bytes: shorter than a fingerprint", len);
    if (be(c.b, 8) != t->hash()) {
        const xb_msg_type_t *other = xb_msg_type_of(buf, len);
        return fail(&c, "not a %s (fingerprint of %s)", t->name, other ? other->name : "no known type");
    }
    c.pos = 8;
    if (walk_struct(&c, t, 0) < 0)
        return -1;
    if (c.pos != c.len)
        return fail(&c, "%lld bytes after the end of the %s", (long long)(c.len - c.pos), t->name);
    return 0;
}

int xb_msg_check(const xb_msg_type_t *t, const void *buf, int len, char *why, size_t why_len)
{
    return check(t, buf, len, why, why_len, false);
}

int xb_msg_check_values(const xb_msg_type_t *t, const void *buf, int len, char *why, size_t why_len)
{
    return check(t, buf, len, why, why_len, true);
}

int xb_msg_visit(const xb_msg_type_t *t, const void *buf, int len, xb_msg_visit_fn fn, void *ctx)
{
    cursor_t c = {buf, len, 8, NULL, 0, false, fn, ctx, t};
    if (xb_msg_check(t, buf, len, NULL, 0) < 0)
        return -1;
    return walk_struct(&c, t, 0);
}

int xb_msg_decode(const xb_msg_type_t *t, const void *buf, int len, void *out, char *why, size_t why_len)
{
    if (xb_msg_check(t, buf, len, why, why_len) < 0)
        return -1;
    if (t->c_decode(buf, 0, len, out) != len) {
        /* cannot happen after the check; reported rather than trusted */
        snprintf(why, why_len, "%s: generated decoder disagrees with the schema", t->name);
        return -1;
    }
    return 0;
}

void xb_msg_free(const xb_msg_type_t *t, void *msg)
{
    t->c_cleanup(msg);
}

const xb_msg_type_t *xb_msg_type_by_hash(int64_t hash)
{
    for (const xb_msg_type_t *const *t = xb_msg_all_types; *t; t++)
        if ((*t)->hash() == hash)
            return *t;
    return NULL;
}

const xb_msg_type_t *xb_msg_type_of(const void *buf, int len)
{
    return buf && len >= 8 ? xb_msg_type_by_hash(be(buf, 8)) : NULL;
}

const xb_msg_type_t *xb_msg_type_by_name(const char *name)
{
    const char *dot = strrchr(name, '.');
    if (dot)
        name = dot + 1;
    for (const xb_msg_type_t *const *t = xb_msg_all_types; *t; t++)
        if (!strcmp((*t)->name, name))
            return *t;
    return NULL;
}

int64_t xb_msg_peek_i64(const void *buf, int len, int32_t at)
{
    return at >= 0 && at + 8 <= len ? be((const uint8_t *)buf + at, 8) : 0;
}

void xb_msg_sender(const xb_msg_type_t *t, const void *buf, int len, char *out, size_t out_len)
{
    if (t->source_at >= 0) {
        xb_msg_peek_string(buf, len, t->source_at, out, out_len);
    } else if (t->camera_at >= 0 && t->camera_at + 2 <= len && out_len) {
        snprintf(out, out_len, "cam%d", (int)be((const uint8_t *)buf + t->camera_at, 2));
    } else if (out_len) {
        out[0] = 0;
    }
}

void xb_msg_peek_string(const void *buf, int len, int32_t at, char *out, size_t out_len)
{
    out[0] = 0;
    if (at < 0 || at + 4 > len || !out_len)
        return;
    int64_t n = be((const uint8_t *)buf + at, 4);
    if (n < 1 || n > len - at - 4)
        return;
    size_t k = (size_t)n - 1 < out_len - 1 ? (size_t)n - 1 : out_len - 1;
    memcpy(out, (const uint8_t *)buf + at + 4, k);
    out[k] = 0;
}
