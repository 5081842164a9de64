/* RoboCon command handling over the host HAL: status polls, ACKs,
 * corrupted packets, addressing, priorities of §3.5.1, the radio watchdog. */
#include <check.h>
#include <math.h>
#include <string.h>

#include "rc_test_rig.h"

static const uint8_t ADDR = 0x13; /* blue robot 3 */

static xb_msg_t velocity(float vx, float vy, float w, bool ack)
{
    xb_msg_t m = rig_msg(XB_CMD_BODY_VELOCITY);
    m.u.vel.vx = vx;
    m.u.vel.vy = vy;
    m.u.vel.omega = w;
    m.want_ack = ack;
    return m;
}

static xb_status_basic_t poll(rc_rig_t *r)
{
    xb_msg_t q = rig_msg(XB_CMD_STATUS_REQUEST), a;
    rig_send(r, &q, ADDR);
    rig_cycle(r);
    ck_assert_int_eq(rig_reply(r, &a), 1);
    ck_assert_int_eq(a.code, XB_CMD_STATUS);
    ck_assert_int_eq(a.src, ADDR);
    return a.u.status.basic;
}

START_TEST(status_and_ack)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_BODY);
    rig_cycle(&r);
    xb_status_basic_t s = poll(&r);
    ck_assert_int_eq(s.level, XB_LEVEL_STOP);
    ck_assert_float_eq_tol(s.battery, 14.8f, 0.051f);
    ck_assert_int_eq(s.accepted, 0);

    xb_msg_t v = velocity(0.5f, 0.0f, 0.0f, true), a;
    rig_send(&r, &v, ADDR);
    rig_cycle(&r);
    ck_assert_int_eq(rig_reply(&r, &a), 1);
    ck_assert_int_eq(a.code, XB_CMD_ACK);
    ck_assert_int_eq(a.u.ack.cmd, XB_CMD_BODY_VELOCITY);
    ck_assert_int_eq(a.u.ack.accepted, 1);
    s = poll(&r);
    ck_assert_int_eq(s.level, XB_LEVEL_BODY_VELOCITY);
    ck_assert_int_eq(s.accepted, 1);
    ck_assert_int_eq(s.flags & XB_STATUS_WATCHDOG, 0);

    /* A refused parameter is NACKed and counted. */
    xb_msg_t pm = rig_msg(XB_CMD_PARAM);
    pm.u.param.id = XB_PARAM_MU;
    pm.u.param.value = 5.0f;
    pm.want_ack = true;
    rig_send(&r, &pm, ADDR);
    rig_cycle(&r);
    ck_assert_int_eq(rig_reply(&r, &a), 1);
    ck_assert_int_eq(a.u.ack.accepted, 0);
}
END_TEST

START_TEST(corrupted_and_foreign_packets)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_BODY);
    xb_msg_t v = velocity(0.3f, 0.0f, 0.0f, true), a;
    xb_packet_t pk[XB_MAX_PARTS];
    v.dst = ADDR;
    v.src = XB_ADDR_MASTER;
    ck_assert_int_eq(xb_encode(&v, 0, pk), 1);
    uint8_t f[XB_FRAME_LEN];
    xb_frame_packet(&pk[0], f);
    f[6] ^= 0x40; /* a data bit flipped on the air */
    rc_host_rx_push(&r.host, f, sizeof f);
    rig_cycle(&r);
    ck_assert_int_eq(rig_reply(&r, &a), 0); /* no ACK for a corrupt packet */
    xb_status_basic_t s = poll(&r);
    ck_assert_int_eq(s.rejected, 1);
    ck_assert_int_eq(s.level, XB_LEVEL_STOP);

    /* Another robot's command is neither executed nor answered. */
    rig_send(&r, &v, 0x12);
    rig_cycle(&r);
    ck_assert_int_eq(rig_reply(&r, &a), 0);
    ck_assert_int_eq(r.rc.level, XB_LEVEL_STOP);
    /* Broadcast: executed, not answered. */
    rig_send(&r, &v, XB_ADDR_BROADCAST);
    rig_cycle(&r);
    ck_assert_int_eq(rig_reply(&r, &a), 0);
    ck_assert_int_eq(r.rc.level, XB_LEVEL_BODY_VELOCITY);
}
END_TEST

START_TEST(stop_preempts_motion)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_BODY);
    xb_msg_t v = velocity(1.0f, 0.0f, 0.0f, false);
    rig_drive(&r, &v, ADDR, 0.3f);
    ck_assert_float_gt(r.host.pwm[0], 0.05f);
    /* Velocity then stop in the same cycle: stop wins. */
    xb_msg_t v2 = velocity(-1.0f, 0.0f, 0.0f, false), st = rig_msg(XB_CMD_STOP);
    rig_send(&r, &v2, ADDR);
    rig_send(&r, &st, ADDR);
    rig_cycle(&r);
    for (int i = 0; i < 3; i++)
        ck_assert_float_eq(r.host.pwm[i], 0.0f);
    ck_assert_int_eq(r.rc.level, XB_LEVEL_STOP);
}
END_TEST

START_TEST(watchdog_stops_motors)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_BODY);
    xb_msg_t v = velocity(1.0f, 0.0f, 0.0f, false);
    rig_drive(&r, &v, ADDR, 1.0f); /* link alive for a second: no trip */
    ck_assert(!r.rc.watchdog);
    ck_assert_float_gt(fabsf(r.host.pwm[0]), 0.05f);
    uint32_t last = r.rc.last_rx_ms, timeout = r.rc.prm.watchdog_ms;
    ck_assert_uint_eq(timeout, 200);
    uint32_t stopped_at = 0;
    for (int k = 0; k < 400 && !stopped_at; k++) {
        rig_cycle(&r);
        bool zero = r.host.pwm[0] == 0.0f && r.host.pwm[1] == 0.0f && r.host.pwm[2] == 0.0f;
        if (zero)
            stopped_at = r.host.millis;
        else
            ck_assert_uint_lt(r.host.millis - last, timeout); /* running only before the timeout */
    }
    ck_assert_uint_gt(stopped_at, 0);
    /* Within the timeout plus one control cycle (1.6 ms, rounded up to 2 ms ticks). */
    ck_assert_uint_le(stopped_at - last, timeout + 2u);
    ck_assert_uint_ge(stopped_at - last, timeout);
    xb_status_basic_t s = poll(&r);
    ck_assert_int_ne(s.flags & XB_STATUS_WATCHDOG, 0);
    ck_assert_int_eq(s.level, XB_LEVEL_STOP);
    /* Polls keep the link alive but neither clear the flag nor restart motion. */
    s = poll(&r);
    ck_assert_int_ne(s.flags & XB_STATUS_WATCHDOG, 0);
    ck_assert_int_eq(s.level, XB_LEVEL_STOP);
    /* The next command clears it. */
    rig_send(&r, &v, ADDR);
    rig_cycle(&r);
    s = poll(&r);
    ck_assert_int_eq(s.flags & XB_STATUS_WATCHDOG, 0);
    ck_assert_int_eq(s.level, XB_LEVEL_BODY_VELOCITY);
}
END_TEST

START_TEST(body_velocity_reaches_setpoint)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_BODY);
    xb_msg_t v = velocity(0.8f, 0.1f, 0.3f, false);
    rig_drive(&r, &v, ADDR, 0.8f);
    ck_assert_float_eq_tol(r.rc.odom.vel[0], 0.8f, 0.02f);
    ck_assert_float_eq_tol(r.rc.odom.vel[1], 0.1f, 0.02f);
    ck_assert_float_eq_tol(r.rc.odom.vel[2], 0.3f, 0.03f);
}
END_TEST

START_TEST(wheel_status_page)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_WHEELS);
    xb_msg_t w = rig_msg(XB_CMD_WHEEL_SPEED), q = rig_msg(XB_CMD_STATUS_REQUEST), a;
    w.u.wheels[0] = 20.0f;
    w.u.wheels[1] = -10.0f;
    w.u.wheels[2] = 5.0f;
    rig_drive(&r, &w, ADDR, 0.4f);
    while (rig_reply(&r, &a) == 1)
        ;
    q.u.status_page = XB_STATUS_PAGE_WHEELS;
    rig_send(&r, &q, ADDR);
    rig_cycle(&r);
    ck_assert_int_eq(rig_reply(&r, &a), 1);
    ck_assert_int_eq(a.code, XB_CMD_STATUS);
    ck_assert_int_eq(a.u.status.page, XB_STATUS_PAGE_WHEELS);
    for (int i = 0; i < 3; i++)
        ck_assert_float_eq_tol(a.u.status.wheel_speed[i], w.u.wheels[i], 0.3f);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("robocon");
    TCase *tc = tcase_create("commands");
    tcase_add_test(tc, status_and_ack);
    tcase_add_test(tc, corrupted_and_foreign_packets);
    tcase_add_test(tc, stop_preempts_motion);
    tcase_add_test(tc, watchdog_stops_motors);
    tcase_add_test(tc, body_velocity_reaches_setpoint);
    tcase_add_test(tc, wheel_status_page);
    suite_add_tcase(s, tc);
    return rig_run_suite(s);
}
