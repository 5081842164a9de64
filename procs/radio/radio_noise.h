/* Line noise on the simulator link (fault injection, make soak): while on,
 * every byte radio sends on PACKETS or hears on PACKETS_REPLY is replaced by
 * a different random value with probability p, as a noisy radio channel
 * would.  The CRC-16 of every frame (lib/xb_packet.h) is what must reject
 * them: the firmware counts them as rejected, radio as replies_bad.
 * Seeded xorshift64*, independent of libc's rand(); no allocation. */
#ifndef RADIO_NOISE_H
#define RADIO_NOISE_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct {
    double p;          /* per-byte probability while on */
    bool on;
    uint64_t rng;
    int64_t bytes;     /* bytes that went through while on */
    int64_t corrupted; /* of them replaced */
} radio_noise_t;

void radio_noise_init(radio_noise_t *n, double p, uint64_t seed);
/* Corrupts buf in place (nothing when off or p == 0). */
void radio_noise_apply(radio_noise_t *n, uint8_t *buf, size_t len);
#endif
