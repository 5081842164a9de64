/* The messages behind the hex test vectors of docs/protocol.md, by name.
 * test_protocol reads the hex from the document itself, so the document and
 * the codec cannot drift apart. */
#ifndef PROTOCOL_VECTORS_H
#define PROTOCOL_VECTORS_H
#include "xb_protocol.h"

typedef struct {
    const char *name;
    xb_msg_t msg;
    uint8_t tag;
} protocol_vector_t;

#define Y3 0x03 /* yellow 3 */
#define B12 0x1C /* blue 12 */
#define M XB_ADDR_MASTER

static const protocol_vector_t protocol_vectors[] = {
    {"stop", {.code = XB_CMD_STOP, .dst = Y3, .src = M}, 0},
    {"stop-broadcast", {.code = XB_CMD_STOP, .dst = XB_ADDR_BROADCAST, .src = M}, 0},
    {"voltage", {.code = XB_CMD_VOLTAGE, .dst = Y3, .src = M, .u.wheels = {12.0f, -12.0f, 0.5f}}, 0},
    {"wheel-speed", {.code = XB_CMD_WHEEL_SPEED, .dst = Y3, .src = M, .u.wheels = {31.25f, -31.25f, 0.0f}}, 0},
    {"wheel-position", {.code = XB_CMD_WHEEL_POSITION, .dst = B12, .src = M, .u.wheels = {6.283f, 6.283f, -1.5f}}, 0},
    {"body-velocity", {.code = XB_CMD_BODY_VELOCITY, .dst = Y3, .src = M, .want_ack = true,
                       .u.vel = {1.5f, -0.25f, 3.0f}}, 0},
    {"local-position", {.code = XB_CMD_LOCAL_POSITION, .dst = B12, .src = M, .u.pos = {0.5f, 0.2f, 1.5708f}}, 0},
    {"lissajous-circle", {.code = XB_CMD_LISSAJOUS, .dst = Y3, .src = M,
                          .u.liss = {.amp_x = 0.5f, .amp_y = 0.5f, .phase = 0.0f, .dur_x = 200, .dur_y = 200,
                                     .periods = 1, .x_min = 0, .x_max = 199, .y_min = 0, .y_max = 199,
                                     .rotation = 0.0f}}, 1},
    {"track-arc-chained", {.code = XB_CMD_TRACK, .dst = Y3, .src = M,
                           .u.track = {.kind = XB_TRACK_ARC, .chain = true, .length = 1.0f, .direction = 0.0f,
                                       .end_phi = 0.7854f, .start_phi = 0.3927f, .width = 0.25f, .speed = 1.0f}}, 2},
    {"aux-kick-on-barrier", {.code = XB_CMD_AUX, .dst = Y3, .src = M,
                             .u.aux = {.kick_mode = XB_KICK_ON_BARRIER, .kick_speed = 1.8f,
                                       .dribbler = XB_DRIBBLER_AUTO, .stop_on_ball = true}}, 0},
    {"param-watchdog", {.code = XB_CMD_PARAM, .dst = Y3, .src = M,
                        .u.param = {.id = XB_PARAM_WATCHDOG_MS, .value = 200.0f}}, 0},
    {"pose", {.code = XB_CMD_POSE, .dst = Y3, .src = M, .u.pose = {.x = 1.234f, .y = -2.5f, .phi = 3.0f, .age_ms = 42}}, 0},
    {"status-request", {.code = XB_CMD_STATUS_REQUEST, .dst = B12, .src = M, .u.status_page = 1}, 0},
    {"status-basic", {.code = XB_CMD_STATUS, .dst = M, .src = B12,
                      .u.status = {.page = 0, .basic = {.level = XB_LEVEL_BODY_VELOCITY,
                                                        .flags = XB_STATUS_KICKER_READY | XB_STATUS_BALL,
                                                        .battery = 14.8f, .kicker_voltage = 25.0f,
                                                        .accepted = 17, .rejected = 2}}}, 0},
    {"status-wheels", {.code = XB_CMD_STATUS, .dst = M, .src = Y3,
                       .u.status = {.page = 1, .wheel_speed = {10.5f, -10.5f, 0.25f}}}, 0},
    {"ack", {.code = XB_CMD_ACK, .dst = M, .src = Y3, .u.ack = {.cmd = XB_CMD_BODY_VELOCITY | 0x80, .param = 0,
                                                                 .accepted = 18}}, 0},
};
#define NUM_PROTOCOL_VECTORS (sizeof protocol_vectors / sizeof protocol_vectors[0])
#endif
