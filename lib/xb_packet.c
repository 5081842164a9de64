#include "xb_packet.h"

#include <string.h>

#include "xb_crc16.h"

const char *xb_strerror(int err)
{
    switch (err) {
    case XB_OK: return "ok";
    case XB_ERR_CRC: return "CRC mismatch";
    case XB_ERR_CMD: return "unknown command code";
    case XB_ERR_ADDR: return "address not allowed";
    case XB_ERR_PARAM: return "invalid parameter byte";
    case XB_ERR_RANGE: return "value out of range";
    case XB_ERR_PART: return "multi-part command inconsistent";
    default: return "unknown error";
    }
}

void xb_packet_pack(const xb_packet_t *p, uint8_t out[XB_PACKET_LEN])
{
    out[0] = p->dst;
    out[1] = p->src;
    out[2] = p->cmd;
    out[3] = p->param;
    memcpy(out + 4, p->data, XB_DATA_LEN);
    uint16_t crc = xb_crc16(out, 10);
    out[10] = (uint8_t)(crc >> 8);
    out[11] = (uint8_t)(crc & 0xFF);
}

static bool robot_or_broadcast(uint8_t a) { return xb_addr_is_robot(a) || a == XB_ADDR_BROADCAST; }

int xb_packet_validate(const xb_packet_t *p)
{
    uint8_t code = XB_CMD_CODE(p->cmd);
    if (code <= XB_CMD_LAST_MASTER) {
        if (p->src != XB_ADDR_MASTER || !robot_or_broadcast(p->dst))
            return XB_ERR_ADDR;
        return XB_OK;
    }
    if (code == XB_CMD_STATUS || code == XB_CMD_ACK) {
        /* Replies never ask for an ACK and always go robot -> master. */
        if (p->cmd & XB_CMD_ACK_FLAG)
            return XB_ERR_CMD;
        if (p->dst != XB_ADDR_MASTER || !xb_addr_is_robot(p->src))
            return XB_ERR_ADDR;
        return XB_OK;
    }
    return XB_ERR_CMD;
}

int xb_packet_unpack(const uint8_t in[XB_PACKET_LEN], xb_packet_t *p)
{
    uint16_t crc = xb_crc16(in, 10);
    if (in[10] != (uint8_t)(crc >> 8) || in[11] != (uint8_t)(crc & 0xFF))
        return XB_ERR_CRC;
    p->dst = in[0];
    p->src = in[1];
    p->cmd = in[2];
    p->param = in[3];
    memcpy(p->data, in + 4, XB_DATA_LEN);
    return xb_packet_validate(p);
}

void xb_frame_packet(const xb_packet_t *p, uint8_t out[XB_FRAME_LEN])
{
    out[0] = XB_SYNC;
    xb_packet_pack(p, out + 1);
}

void xb_deframer_init(xb_deframer_t *d)
{
    memset(d, 0, sizeof *d);
}

/* Drop the leading sync byte of a failed candidate and keep whatever follows
 * from the next sync byte on: it may be the start of the real packet. */
static void resync(xb_deframer_t *d)
{
    uint8_t i = 1;
    while (i < d->len && d->buf[i] != XB_SYNC)
        i++;
    d->skipped += (uint32_t)(i - 1);
    memmove(d->buf, d->buf + i, (size_t)(d->len - i));
    d->len = (uint8_t)(d->len - i);
}

int xb_deframer_push(xb_deframer_t *d, uint8_t byte, xb_packet_t *out)
{
    if (d->len == 0 && byte != XB_SYNC) {
        d->skipped++;
        return 0;
    }
    d->buf[d->len++] = byte;
    while (d->len == XB_FRAME_LEN) {
        int rc = xb_packet_unpack(d->buf + 1, out);
        if (rc == XB_OK) {
            /* A packet truncated by its last byte completes with the next
             * sync byte when its CRC ends in 0xA5; so a CRC byte 0xA5 may
             * also be the sync of the next packet: keep it as a tentative start. */
            d->borrowed = d->buf[XB_FRAME_LEN - 1] == XB_SYNC;
            d->len = d->borrowed ? 1 : 0;
            d->packets++;
            return 1;
        }
        if (!d->borrowed) {
            d->rejected++;
            d->last_error = rc;
        }
        d->borrowed = false;
        resync(d);
    }
    return 0;
}
