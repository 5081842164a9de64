/* OBJECTS as a process receives it, for the C benchmarks' baseline: encoded
 * into fresh memory and decoded (what LCM's generated code costs before the
 * benchmarked work starts).  *buf keeps the bytes; xb_bench_objects_free()
 * releases both. */
#ifndef XB_BENCH_OBJECTS_H
#define XB_BENCH_OBJECTS_H
#include <stdlib.h>

#include "xb_objects_t.h"

static inline void xb_bench_objects_receive(const xb_objects_t *o, xb_objects_t *d, void **buf)
{
    const int size = xb_objects_t_encoded_size(o);
    *buf = malloc((size_t)size);
    xb_objects_t_encode(*buf, 0, size, o);
    xb_objects_t_decode(*buf, 0, size, d);
}

static inline void xb_bench_objects_free(xb_objects_t *d, void *buf)
{
    xb_objects_t_decode_cleanup(d);
    free(buf);
}
#endif
