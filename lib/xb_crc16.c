#include "xb_crc16.h"

uint16_t xb_crc16_update(uint16_t crc, const uint8_t *buf, size_t len)
{
    // A byte at a time without a table: the polynomial's three terms
    // (x^12, x^5, 1) applied to the high nibble-folded byte.
    for (size_t i = 0; i < len; i++) {
        uint16_t x = (uint16_t)((crc >> 8) ^ buf[i]);
        x ^= (uint16_t)(x >> 4);
        crc = (uint16_t)((crc << 8) ^ (x << 12) ^ (x << 5) ^ x);
    }
    return crc;
}
