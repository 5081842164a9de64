/* libFuzzer target: the serial deframer and the packet decoder, fed the
 * fuzzer's bytes as a serial stream.  Every packet that comes out must be one
 * that re-encodes to the same bytes (decode is the exact inverse of the wire). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "xb_packet.h"
#include "xb_protocol.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    xb_deframer_t d;
    xb_assembler_t a;
    xb_deframer_init(&d);
    xb_assembler_init(&a);
    for (size_t i = 0; i < size; i++) {
        xb_packet_t p;
        if (!xb_deframer_push(&d, data[i], &p))
            continue;
        uint8_t wire[XB_PACKET_LEN], again[XB_PACKET_LEN];
        xb_packet_pack(&p, wire);
        xb_packet_t q;
        if (xb_packet_unpack(wire, &q) != XB_OK)
            abort();
        xb_packet_pack(&q, again);
        if (memcmp(wire, again, sizeof wire) != 0)
            abort();
        xb_msg_t m;
        (void)xb_decode(&a, &p, &m);
    }
    return 0;
}
