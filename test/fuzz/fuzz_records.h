/* Message records for fuzz targets that feed a process a sequence of LCM
 * messages of one type: each record is a 16-bit big-endian body length and
 * that many body bytes (cut at the end of the input).  The type's
 * fingerprint is put in front, so the fuzzer spends its time on the body,
 * and the message goes through the checked decoder with finite values, as
 * the harness hands messages to the handlers. */
#ifndef FUZZ_RECORDS_H
#define FUZZ_RECORDS_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "xb_msg.h"

/* A property the target asserts: a violation is a finding. */
static inline void must(int ok)
{
    if (!ok)
        abort();
}

/* Decodes the record at *at into out and moves *at past it.  Returns 0 when
 * decoded (free out with xb_msg_free), 1 when the checks refused it, -1 when
 * no whole length is left. */
static inline int fuzz_next_msg(const xb_msg_type_t *t, const uint8_t *data, size_t size, size_t *at, void *out)
{
    if (*at + 2 > size)
        return -1;
    size_t n = (size_t)(data[*at] << 8 | data[*at + 1]);
    *at += 2;
    if (n > size - *at)
        n = size - *at;
    uint8_t *buf = malloc(n + 8);
    uint64_t h = (uint64_t)t->hash();
    for (int i = 0; i < 8; i++)
        buf[i] = (uint8_t)(h >> (56 - 8 * i));
    memcpy(buf + 8, data + *at, n);
    *at += n;
    int len = (int)n + 8;
    int bad = xb_msg_check_values(t, buf, len, NULL, 0) != 0 || xb_msg_decode(t, buf, len, out, NULL, 0) != 0;
    free(buf);
    return bad;
}

#endif
