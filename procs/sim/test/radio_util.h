/* Test helper: typed commands -> framed radio bytes into a World, the way
 * `radio` puts them on PACKETS (lib/xb_protocol.h xb_encode + xb_frame_packet). */
#ifndef SIM_RADIO_UTIL_H
#define SIM_RADIO_UTIL_H
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "world.h"

extern "C" {
#include "xb_packet.h"
#include "xb_protocol.h"
}

static inline std::vector<uint8_t> frame_msg(const xb_msg_t &m, uint8_t tag = 0)
{
    xb_packet_t pk[XB_MAX_PARTS];
    const int n = xb_encode(&m, tag, pk);
    if (n <= 0) {  // no Check here: bench_sim uses it outside a test
        fprintf(stderr, "frame_msg: xb_encode failed (code %d)\n", m.code);
        abort();
    }
    std::vector<uint8_t> out(n * XB_FRAME_LEN);
    for (int i = 0; i < n; i++)
        xb_frame_packet(&pk[i], &out[i * XB_FRAME_LEN]);
    return out;
}

static inline void send_body_velocity(sim::World &w, int team, int id, double vx, double vy, double omega)
{
    xb_msg_t m = {};
    m.code = XB_CMD_BODY_VELOCITY;
    m.dst = xb_robot_addr(team, id);
    m.src = XB_ADDR_MASTER;
    m.u.vel.vx = (float)vx;
    m.u.vel.vy = (float)vy;
    m.u.vel.omega = (float)omega;
    const std::vector<uint8_t> b = frame_msg(m);
    w.radio_input(b.data(), b.size());
}

static inline void send_wheel_speeds(sim::World &w, int team, int id, const sim::Vec3 &rad_s)
{
    xb_msg_t m = {};
    m.code = XB_CMD_WHEEL_SPEED;
    m.dst = xb_robot_addr(team, id);
    m.src = XB_ADDR_MASTER;
    for (int i = 0; i < 3; i++)
        m.u.wheels[i] = (float)rad_s(i);
    const std::vector<uint8_t> b = frame_msg(m);
    w.radio_input(b.data(), b.size());
}

static inline void send_msg(sim::World &w, xb_msg_t m, int team, int id)
{
    m.dst = xb_robot_addr(team, id);
    m.src = XB_ADDR_MASTER;
    const std::vector<uint8_t> b = frame_msg(m);
    w.radio_input(b.data(), b.size());
}

static inline void send_param(sim::World &w, int team, int id, uint8_t param, double value)
{
    xb_msg_t m = {};
    m.code = XB_CMD_PARAM;
    m.dst = xb_robot_addr(team, id);
    m.src = XB_ADDR_MASTER;
    m.u.param.id = param;
    m.u.param.value = (float)value;
    const std::vector<uint8_t> b = frame_msg(m);
    w.radio_input(b.data(), b.size());
}
#endif
