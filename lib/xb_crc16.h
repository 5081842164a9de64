/* CRC-16/CCITT-FALSE (a.k.a. CRC-16/IBM-3740): poly 0x1021, init 0xFFFF,
 * not reflected, no final xor.  Check value for "123456789" is 0x29B1.
 * Table-free so the firmware spends no flash on a table. */
#ifndef XB_CRC16_H
#define XB_CRC16_H
#include <stddef.h>
#include <stdint.h>

#define XB_CRC16_INIT 0xFFFFu

uint16_t xb_crc16_update(uint16_t crc, const uint8_t *buf, size_t len);

static inline uint16_t xb_crc16(const uint8_t *buf, size_t len)
{
    return xb_crc16_update(XB_CRC16_INIT, buf, len);
}
#endif
