/* Typed RoboCon commands and replies <-> 12-byte packets (docs/protocol.md).
 *
 * Values are SI floats (m, m/s, rad, rad/s, V) in the robot frame (+x forward,
 * +y left); the wire holds scaled little-endian integers.  Encoding refuses a
 * value that does not fit its field (XB_ERR_RANGE) instead of clipping it.
 * Lissajous figures (4 packets) and track elements (2 packets) span several
 * packets tied together by a 2-bit tag and a part index in the parameter
 * byte; xb_assembler_t puts them back together.  Plain C11, no heap. */
#ifndef XB_PROTOCOL_H
#define XB_PROTOCOL_H
#include <stdbool.h>
#include <stdint.h>

#include "xb_packet.h"

#define XB_MAX_PARTS 4
#define XB_LISSAJOUS_PARTS 4
#define XB_TRACK_PARTS 2
#define XB_GENERATOR_TICK_S 0.02f /* Lissajous and track generator cycle, 20 ms */

/* Parameter byte of multi-part commands. */
#define XB_PARAM_TAG(p) (((p) >> 6) & 3u)
#define XB_PARAM_PART(p) (((p) >> 4) & 3u)
#define XB_PARAM_LOW(p) ((p) & 0x0Fu)
#define XB_MAKE_PARAM(tag, part, low) ((uint8_t)((((tag) & 3u) << 6) | (((part) & 3u) << 4) | ((low) & 0x0Fu)))

enum xb_track_kind {
    XB_TRACK_STRAIGHT = 0,
    XB_TRACK_ARC = 1,
    XB_TRACK_ELLIPSE = 2,
    XB_TRACK_AVOID_EARLY = 3,
    XB_TRACK_AVOID_LATE = 4,
    XB_TRACK_AVOID_LONG = 5,
    XB_TRACK_DRIBBLE = 6,
    XB_TRACK_SHOT = 7,
    XB_TRACK_KINDS = 8,
};

enum xb_kick_mode { XB_KICK_OFF = 0, XB_KICK_NOW = 1, XB_KICK_ON_BARRIER = 2 };
enum xb_dribbler_mode { XB_DRIBBLER_OFF = 0, XB_DRIBBLER_ON = 1, XB_DRIBBLER_AUTO = 2 };

/* Controller parameters settable by XB_CMD_PARAM (parameter byte = id). */
enum xb_param_id {
    XB_PARAM_WHEEL_KP = 0,      /* V per rad/s */
    XB_PARAM_WHEEL_KI = 1,      /* V per rad */
    XB_PARAM_POSITION_KP = 2,   /* 1/s, wheel position cascade */
    XB_PARAM_LOCAL_GAIN = 3,    /* m^0.5/s, square-root position characteristic */
    XB_PARAM_MAX_SPEED = 4,     /* m/s */
    XB_PARAM_MAX_ACCEL = 5,     /* m/s^2 */
    XB_PARAM_WATCHDOG_MS = 6,   /* ms, 0 disables */
    XB_PARAM_MU = 7,            /* adhesion coefficient used by the dynamics controller */
    XB_PARAM_COUNT = 8,
};

/* Control level reported in the status; same numbers as robot_command_t.LEVEL_*. */
enum xb_level {
    XB_LEVEL_STOP = 0,
    XB_LEVEL_VOLTAGE = 1,
    XB_LEVEL_WHEEL_SPEED = 2,
    XB_LEVEL_WHEEL_POSITION = 3,
    XB_LEVEL_BODY_VELOCITY = 4,
    XB_LEVEL_LOCAL_POSITION = 5,
    XB_LEVEL_LISSAJOUS = 6,
    XB_LEVEL_TRACK = 7,
};

/* Status flags, page 0 byte 1. */
#define XB_STATUS_WATCHDOG 0x01u
#define XB_STATUS_BALL 0x02u
#define XB_STATUS_KICKER_READY 0x04u
#define XB_STATUS_DRIBBLER 0x08u
#define XB_STATUS_BUSY 0x10u
#define XB_STATUS_QUEUE_FULL 0x20u

typedef struct {
    float amp_x, amp_y;   /* m */
    float phase;          /* rad */
    uint16_t dur_x, dur_y;  /* period of each oscillation, generator ticks (20 ms) */
    uint16_t periods;     /* periods of the slower oscillation, 0 = until replaced */
    uint16_t x_min, x_max, y_min, y_max; /* tick window of each oscillation (XMinTakt ...) */
    float rotation;       /* rad/s, superimposed rotation (pirouette) */
} xb_lissajous_params_t;

typedef struct {
    uint8_t kind;         /* xb_track_kind */
    bool chain;           /* append behind the running element instead of replacing */
    float length;         /* m, 0 .. 65.535 */
    float direction;      /* rad, direction of the end point from the start */
    float end_phi;        /* rad, end orientation relative to the start */
    float start_phi;      /* rad, start tangent relative to the chord */
    float width;          /* m, signed lateral bulge */
    float speed;          /* m/s, 0 .. 5.1 */
} xb_track_params_t;

/* POSE: where the camera saw the robot, field frame, and how long ago
 * (capture -> this packet's transmission). */
typedef struct {
    float x, y;           /* m, -32.767 .. 32.767 */
    float phi;            /* rad, wrapped into (-pi, pi] by the encoder */
    uint8_t age_ms;       /* 0 .. 255 */
} xb_pose_params_t;

typedef struct {
    uint8_t kick_mode;    /* xb_kick_mode */
    float kick_speed;     /* m/s, 0 .. 6.5535 */
    uint8_t dribbler;     /* xb_dribbler_mode */
    bool stop_on_ball;    /* light barrier stops the motion */
} xb_aux_params_t;

typedef struct {
    uint8_t level;        /* xb_level */
    uint8_t flags;        /* XB_STATUS_* */
    float battery;        /* V, 0 .. 25.5 */
    float kicker_voltage; /* V, 0 .. 255 */
    uint8_t accepted;     /* commands accepted, mod 256 */
    uint8_t rejected;     /* packets rejected, mod 256 */
} xb_status_basic_t;

enum xb_status_page { XB_STATUS_PAGE_BASIC = 0, XB_STATUS_PAGE_WHEELS = 1, XB_STATUS_PAGES = 2 };

typedef struct {
    uint8_t code;         /* xb_cmd_code */
    uint8_t dst, src;
    bool want_ack;        /* commands only */
    union {
        float wheels[3];                  /* VOLTAGE (V), WHEEL_SPEED (rad/s), WHEEL_POSITION (rad) */
        struct { float vx, vy, omega; } vel;      /* BODY_VELOCITY */
        struct { float dx, dy, dphi; } pos;       /* LOCAL_POSITION */
        xb_lissajous_params_t liss;
        xb_track_params_t track;
        xb_aux_params_t aux;
        xb_pose_params_t pose;            /* POSE */
        struct { uint8_t id; float value; } param; /* PARAM */
        uint8_t status_page;              /* STATUS_REQUEST */
        struct {
            uint8_t page;
            xb_status_basic_t basic;      /* page 0 */
            float wheel_speed[3];         /* page 1, rad/s */
        } status;                         /* STATUS */
        struct { uint8_t cmd, param, accepted; } ack; /* ACK */
    } u;
} xb_msg_t;

/* Encode into 1..XB_MAX_PARTS packets; tag (0..3) ties multi-part packets
 * together.  Returns the packet count or an xb_err. */
int xb_encode(const xb_msg_t *m, uint8_t tag, xb_packet_t out[XB_MAX_PARTS]);

/* Reassembles multi-part commands from one sender. */
typedef struct {
    uint8_t code, tag, low, have;
    uint8_t parts[XB_MAX_PARTS][XB_DATA_LEN];
} xb_assembler_t;

void xb_assembler_init(xb_assembler_t *a);

/* Decode one validated packet.  Returns 1 with *out filled when a message is
 * complete, 0 when a part was stored, or an xb_err. */
int xb_decode(xb_assembler_t *a, const xb_packet_t *p, xb_msg_t *out);
#endif
