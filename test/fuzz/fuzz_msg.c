/* libFuzzer: the checked decoder of every message type.  The first byte picks
 * the type, the rest follows its fingerprint.  Whatever xb_msg_check accepts
 * must decode with the generated decoder and re-encode to the same bytes;
 * anything else must be rejected without a crash, leak or huge allocation. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "xb_msg_types.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    int ntypes = 0;
    while (xb_msg_all_types[ntypes])
        ntypes++;
    if (size < 1 || size > (1 << 20))
        return 0;
    const xb_msg_type_t *t = xb_msg_all_types[data[0] % ntypes];
    size_t n = size - 1 + 8;
    uint8_t *buf = malloc(n);
    uint64_t h = (uint64_t)t->hash();
    for (int i = 0; i < 8; i++)
        buf[i] = (uint8_t)(h >> (56 - 8 * i));
    memcpy(buf + 8, data + 1, size - 1);
    void *m = calloc(1, t->c_size);
    char why[256];
    if (xb_msg_decode(t, buf, (int)n, m, why, sizeof why) == 0) {
        uint8_t *again = malloc(n);
        if (t->c_encoded_size(m) != (int)n || t->c_encode(again, 0, (int)n, m) != (int)n || memcmp(again, buf, n))
            abort();
        free(again);
        xb_msg_free(t, m);
    }
    free(m);
    free(buf);
    return 0;
}
