/* The 12-byte radio packet of Tab. 3.1 and its serial framing (docs/protocol.md).
 *
 *   byte 0 destination, 1 source, 2 command, 3 parameter, 4..9 data,
 *   10..11 CRC-16/CCITT-FALSE over bytes 0..9, high byte first.
 *
 * On the line every packet is preceded by the sync byte 0xA5.  The deframer
 * takes bytes one at a time and returns only packets whose CRC and header are
 * valid; after a bad candidate it rescans the bytes it already holds, so it
 * resynchronises on the next real sync byte without losing the packet behind
 * a truncated one.  A packet's last byte can double as the next sync byte
 * (a packet truncated by one byte whose CRC ends in 0xA5 is recovered, and so
 * is the one after it).  Plain C11, no heap: the firmware links this file. */
#ifndef XB_PACKET_H
#define XB_PACKET_H
#include <stdbool.h>
#include <stdint.h>

#define XB_PACKET_LEN 12
#define XB_DATA_LEN 6
#define XB_FRAME_LEN 13
#define XB_SYNC 0xA5u

#define XB_ADDR_MASTER 0xF0u
#define XB_ADDR_BROADCAST 0xFFu
#define XB_MAX_ROBOT_ID 15

/* Command byte: low 7 bits the code, bit 7 asks the robot for an ACK. */
#define XB_CMD_ACK_FLAG 0x80u
#define XB_CMD_CODE(c) ((uint8_t)((c) & 0x7Fu))

enum xb_cmd_code {
    XB_CMD_STOP = 0x00,
    XB_CMD_VOLTAGE = 0x01,
    XB_CMD_WHEEL_SPEED = 0x02,
    XB_CMD_WHEEL_POSITION = 0x03,
    XB_CMD_BODY_VELOCITY = 0x04,
    XB_CMD_LOCAL_POSITION = 0x05,
    XB_CMD_LISSAJOUS = 0x06,
    XB_CMD_TRACK = 0x07,
    XB_CMD_AUX = 0x08,
    XB_CMD_PARAM = 0x09,
    XB_CMD_STATUS_REQUEST = 0x0A,
    XB_CMD_POSE = 0x0B,        /* pose correction: tracked pose and its age (§4.7.3) */
    XB_CMD_LAST_MASTER = 0x0B, /* codes up to here go master -> robot */
    XB_CMD_STATUS = 0x40,      /* robot -> master */
    XB_CMD_ACK = 0x41,         /* robot -> master */
};

enum xb_err {
    XB_OK = 0,
    XB_ERR_CRC = -1,   /* checksum mismatch */
    XB_ERR_CMD = -2,   /* unknown command code */
    XB_ERR_ADDR = -3,  /* source/destination not allowed for this command */
    XB_ERR_PARAM = -4, /* parameter byte or reserved bits invalid */
    XB_ERR_RANGE = -5, /* a value does not fit its wire field */
    XB_ERR_PART = -6,  /* multi-part command incomplete or inconsistent */
};

typedef struct {
    uint8_t dst, src, cmd, param;
    uint8_t data[XB_DATA_LEN];
} xb_packet_t;

const char *xb_strerror(int err);

/* Robot address: team (0 yellow, 1 blue) in bit 4, id 0..15 in bits 0..3. */
static inline uint8_t xb_robot_addr(int team, int id) { return (uint8_t)(((team & 1) << 4) | (id & 0x0F)); }
static inline bool xb_addr_is_robot(uint8_t a) { return a < 0x20u; }
static inline int xb_addr_team(uint8_t a) { return (a >> 4) & 1; }
static inline int xb_addr_id(uint8_t a) { return a & 0x0F; }

void xb_packet_pack(const xb_packet_t *p, uint8_t out[XB_PACKET_LEN]);
/* CRC, command code and addressing checks; XB_OK or an xb_err. */
int xb_packet_unpack(const uint8_t in[XB_PACKET_LEN], xb_packet_t *p);
int xb_packet_validate(const xb_packet_t *p);

/* Sync byte + packed packet. */
void xb_frame_packet(const xb_packet_t *p, uint8_t out[XB_FRAME_LEN]);

typedef struct {
    uint8_t buf[XB_FRAME_LEN];
    uint8_t len;
    bool borrowed;      /* buf[0] is the last CRC byte of the previous packet */
    uint32_t packets;   /* valid packets returned */
    uint32_t rejected;  /* candidates with a sync byte that failed CRC or header checks */
    uint32_t skipped;   /* bytes discarded while hunting for a sync byte */
    int last_error;     /* xb_err of the last rejected candidate */
} xb_deframer_t;

void xb_deframer_init(xb_deframer_t *d);
/* Feed one byte.  Returns 1 and fills *out when a valid packet completes. */
int xb_deframer_push(xb_deframer_t *d, uint8_t byte, xb_packet_t *out);
#endif
