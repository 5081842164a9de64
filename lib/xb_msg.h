/* Checked decoding of every LCM message type (docs/DEVELOPING.md, "Stage 2
 * contracts").  LCM 1.3.1's generated decoders trust the lengths and counts in
 * the bytes: a negative string length or a count of 2^31-1 crashes them or
 * allocates gigabytes, and a failed decode leaks.  xb_msg_check walks the
 * encoded bytes against the schema that scripts/lcm-schema generates from
 * lcmtypes/ — every count and length must fit the bytes that remain and
 * the field's "[max N]" — so the generated C or C++ decoder, run after it,
 * cannot fail.  Types: XB_MSG(objects_t) is &xb_msg_objects_t. */
#ifndef XB_MSG_H
#define XB_MSG_H
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    XB_F_I8, XB_F_BYTE, XB_F_BOOL, XB_F_I16, XB_F_I32, XB_F_I64, XB_F_F32, XB_F_F64, XB_F_STRING, XB_F_STRUCT
} xb_field_kind_t;

typedef struct xb_msg_type xb_msg_type_t;

typedef struct {
    const char *name;
    xb_field_kind_t kind;
    const xb_msg_type_t *type; /* XB_F_STRUCT */
    int32_t fixed_count;       /* 1 = scalar, N = fixed array, 0 = counted by dim_field */
    int32_t dim_field;         /* index of the earlier integer field holding the count, -1 = none */
    int64_t max;               /* limit of the count (or of a string's length), 0 = the bytes only */
    int32_t min_size;          /* fewest encoded bytes of one element */
} xb_msg_field_t;

typedef int (*xb_msg_decode_fn)(const void *buf, int offset, int maxlen, void *msg);
typedef int (*xb_msg_cleanup_fn)(void *msg);
typedef int (*xb_msg_encode_fn)(void *buf, int offset, int maxlen, const void *msg);
typedef int (*xb_msg_size_fn)(const void *msg);

struct xb_msg_type {
    const char *name;       /* "objects_t" */
    int64_t (*hash)(void);  /* the fingerprint in the first 8 bytes */
    int num_fields;
    const xb_msg_field_t *fields;
    int32_t min_size;       /* fewest encoded bytes, without the fingerprint */
    size_t c_size;          /* sizeof the generated C struct */
    xb_msg_decode_fn c_decode;
    xb_msg_cleanup_fn c_cleanup;
    xb_msg_encode_fn c_encode;
    xb_msg_size_fn c_encoded_size;
    /* Byte offsets in the encoding of fields the harness reads without
     * decoding (utime, seq: int64; source: string; camera_id: int16), -1 =
     * absent or not at a fixed place; offsets in the C struct of utime and
     * frame_utime.  source and camera_id tell senders apart for seq counting. */
    int32_t utime_at, seq_at, source_at, camera_at;
    ptrdiff_t c_utime, c_frame_utime;
};

#define XB_MSG(T) (&xb_msg_##T)
extern const xb_msg_type_t *const xb_msg_all_types[]; /* NULL-terminated */

/* The type whose fingerprint starts buf, or NULL. */
const xb_msg_type_t *xb_msg_type_of(const void *buf, int len);
const xb_msg_type_t *xb_msg_type_by_name(const char *name);
const xb_msg_type_t *xb_msg_type_by_hash(int64_t hash);

/* 0 if buf[0..len) is exactly one well-formed message of type t; else -1 with
 * the reason ("num_robots = -13 at byte 34") in why (may be NULL). */
int xb_msg_check(const xb_msg_type_t *t, const void *buf, int len, char *why, size_t why_len);
/* xb_msg_check, and every float and double field finite (no field of ours
 * means NaN or an infinity; "robots.phi = inf at byte 120"): what the
 * harness's subscriptions check. */
int xb_msg_check_values(const xb_msg_type_t *t, const void *buf, int len, char *why, size_t why_len);
/* Tells fn of every field of a well-formed message as the walk passes it:
 * the struct type it belongs to, the field, the byte offset and the element
 * count (a string: at its length prefix, count 1).  For tools that take
 * messages apart (the probe suite, test/robustness/).  0, or -1 if buf is
 * not a well-formed message of type t. */
typedef void (*xb_msg_visit_fn)(void *ctx, const xb_msg_type_t *in, const xb_msg_field_t *f, int64_t at,
                                int64_t count);
int xb_msg_visit(const xb_msg_type_t *t, const void *buf, int len, xb_msg_visit_fn fn, void *ctx);
/* xb_msg_check, then the generated C decoder into out (t->c_size bytes).
 * On failure nothing is allocated.  Free a decoded message with xb_msg_free. */
int xb_msg_decode(const xb_msg_type_t *t, const void *buf, int len, void *out, char *why, size_t why_len);
void xb_msg_free(const xb_msg_type_t *t, void *msg);

/* Reads an int64 field at a fixed byte offset of an encoding (big-endian);
 * returns 0 if at < 0 or beyond len. */
int64_t xb_msg_peek_i64(const void *buf, int len, int32_t at);
/* The sender of a message for per-sender seq counting: its source string,
 * or "cam<N>" from camera_id, or "" (one sender per channel). */
void xb_msg_sender(const xb_msg_type_t *t, const void *buf, int len, char *out, size_t out_len);
/* Copies the string at a fixed offset into out (""): for the sender's name. */
void xb_msg_peek_string(const void *buf, int len, int32_t at, char *out, size_t out_len);

#ifdef __cplusplus
}
#endif
#endif
