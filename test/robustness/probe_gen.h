/* The probes of one valid message (docs/robustness.md, "Probe suite"):
 * every kind of malformed or hostile variant a process must count and
 * survive.  Built from the schema (lib/xb_msg.h) by walking the valid bytes,
 * so a field added to lcmtypes/ is probed without touching this code. */
#ifndef PROBE_GEN_H
#define PROBE_GEN_H
#include <stddef.h>
#include <stdint.h>

#include "xb_msg.h"

enum probe_kind {
    PROBE_RANDOM,      /* random bytes, with and without the right fingerprint */
    PROBE_TRUNCATED,   /* the valid message cut at a length (or one byte longer) */
    PROBE_COUNT,       /* an array count of -1, -13, 2^31-1, -2^31 (the extremes of its integer type) */
    PROBE_STRING,      /* a string length of -1, 0, 2^31-1, one too many */
    PROBE_WRONG_TYPE,  /* another type's message on the channel */
    PROBE_NONFINITE,   /* NaN, +inf, -inf in one double or float field */
    PROBE_TIME,        /* utime (and DETECTIONS frame_utime) a day or 10 s ahead or behind */
    PROBE_VALUE,       /* well-formed, values out of range: id 99, x = 1e300, a frame of the wrong size (per process) */
    PROBE_KINDS
};

extern const char *const probe_kind_names[PROBE_KINDS];

typedef struct {
    int kind;
    char what[96];     /* "robots.x = nan at byte 61" */
    uint8_t *data;
    int len;
} probe_t;

typedef struct {
    probe_t *p;
    int n, cap;
} probe_list_t;

/* Appends every probe of the valid message buf[0..len) of type t; at most
 * max_truncations cut lengths (all of them when the message is shorter,
 * else the first and last bytes and an even spread).  seed: the random
 * probes.  Returns 0, or -1 if buf is not a valid t. */
int probe_generate(probe_list_t *l, const xb_msg_type_t *t, const uint8_t *buf, int len, int max_truncations,
                   unsigned seed);
void probe_list_free(probe_list_t *l);
/* Appends one probe (a copy of data). */
void probe_add(probe_list_t *l, int kind, const uint8_t *data, int len, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
#endif
