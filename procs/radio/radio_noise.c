/* Line noise on the simulator link (radio_noise.h). */
#include "radio_noise.h"

static uint64_t next(radio_noise_t *n)
{
    n->rng ^= n->rng >> 12;
    n->rng ^= n->rng << 25;
    n->rng ^= n->rng >> 27;
    return n->rng * 2685821657736338717ULL;
}

void radio_noise_init(radio_noise_t *n, double p, uint64_t seed)
{
    *n = (radio_noise_t){.p = p, .rng = seed ? seed : 0x9e3779b97f4a7c15ULL};
}

void radio_noise_apply(radio_noise_t *n, uint8_t *buf, size_t len)
{
    if (!n->on || !(n->p > 0))
        return;
    /* 53 random bits as a fraction of 1: p is compared exactly, whatever its size */
    for (size_t i = 0; i < len; i++) {
        if ((double)(next(n) >> 11) * 0x1p-53 < n->p) {
            /* a different value: a flip of at least one bit */
            buf[i] ^= (uint8_t)(1 + next(n) % 255);
            n->corrupted++;
        }
    }
    n->bytes += (int64_t)len;
}
