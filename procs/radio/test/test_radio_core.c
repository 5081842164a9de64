/* Unit tests of the radio cycle (radio_core.c, radio_robot.c, radio_rx.c):
 * every cycle is decoded back with lib/xb_protocol.h as a robot would. */
#include <check.h>
#include <stdlib.h>
#include <string.h>

#include "radio_core.h"
#include "radio_test_util.h"

#define T0 1000000000000LL
#define MS 1000LL

static radio_config_t cfg;
static radio_core_t core;
static uint8_t buf[RADIO_CYCLE_MAX_BYTES];
static rt_decoded_t dec;
static int reports, notices;
static char last_report[256];

static void on_report(void *ctx, int count, const char *msg)
{
    (void)ctx;
    if (count)
        reports += count;
    else
        notices++;
    snprintf(last_report, sizeof last_report, "%s", msg);
}

static void setup(void)
{
    char err[256];
    radio_config_defaults(&cfg);
    ck_assert_int_eq(radio_config_add_owner(&cfg, "COMMANDS_YELLOW", 0, 0xFFFF, err, sizeof err), 0);
    ck_assert_int_eq(radio_config_add_owner(&cfg, "COMMANDS_BLUE", 1, 0x0007, err, sizeof err), 0);
    radio_core_init(&core, &cfg, on_report, NULL);
    reports = notices = 0;
    last_report[0] = 0;
}

static const rt_decoded_t *cycle(int64_t now)
{
    size_t n = radio_core_cycle(&core, now, buf);
    ck_assert_uint_eq(n % XB_FRAME_LEN, 0);
    rt_decode(buf, n, &dec);
    ck_assert_int_eq(dec.bad, 0);
    return &dec;
}

/* A robot's reply frames fed back into the radio. */
static int reply(const xb_msg_t *m, int64_t now, xb_robot_status_t *out, int max)
{
    xb_packet_t p[XB_MAX_PARTS];
    ck_assert_int_eq(xb_encode(m, 0, p), 1);
    uint8_t f[XB_FRAME_LEN];
    xb_frame_packet(&p[0], f);
    return radio_core_rx(&core, f, sizeof f, now, out, max);
}

static void ack(uint8_t robot, uint8_t code, uint8_t param, int64_t now)
{
    xb_msg_t m = rt_reply_msg(XB_CMD_ACK, robot);
    m.u.ack.cmd = code;
    m.u.ack.param = param;
    m.u.ack.accepted = 1;
    xb_robot_status_t st;
    reply(&m, now, &st, 1);
}

START_TEST(push_sixteen_robots_motion_first)
{
    xb_robot_cmd_t m;
    xb_robot_command_t c[16];
    rt_cmd_init(&m, c, 16, 0, XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    for (int i = 0; i < 16; i++)
        c[i].vx = 0.1 * i;
    ck_assert_int_eq(radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0), 0);
    const rt_decoded_t *d = cycle(T0 + 5 * MS);
    /* 16 motion + 16 first AUX + one poll (pages 1 and 0). */
    ck_assert_int_eq(d->n, 16 + 16 + 2);
    for (int i = 0; i < 16; i++) {
        ck_assert_int_eq(d->msg[i].code, XB_CMD_BODY_VELOCITY);
        ck_assert_uint_eq(d->msg[i].dst, (unsigned)i);
        ck_assert_float_eq_tol(d->msg[i].u.vel.vx, 0.1f * i, 1e-3f);
        ck_assert(!d->msg[i].want_ack);
    }
    ck_assert_int_eq(rt_count(d, XB_CMD_AUX, -1), 16);
    ck_assert_int_eq(d->msg[32].code, XB_CMD_STATUS_REQUEST);
    ck_assert_int_eq(d->msg[32].u.status_page, XB_STATUS_PAGE_WHEELS);
    ck_assert_int_eq(d->msg[33].u.status_page, XB_STATUS_PAGE_BASIC);
    /* The AUX of a robot that acknowledged it is not sent again; velocity is, every cycle. */
    for (int i = 0; i < 16; i++)
        ack(xb_robot_addr(0, i), XB_CMD_AUX, 0, T0 + 10 * MS);
    ck_assert_int_eq(radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0 + 15 * MS), 0);
    d = cycle(T0 + 25 * MS);
    ck_assert_int_eq(rt_count(d, XB_CMD_BODY_VELOCITY, -1), 16);
    ck_assert_int_eq(rt_count(d, XB_CMD_AUX, -1), 0);
    ck_assert_int_eq(core.st.acked[XB_CMD_AUX], 16);
    ck_assert_int_eq(core.st.sent[XB_CMD_BODY_VELOCITY], 32);
}
END_TEST

START_TEST(ownership_refuses_other_team_and_foreign_ids)
{
    xb_robot_cmd_t m;
    xb_robot_command_t c[4];
    rt_cmd_init(&m, c, 4, 1, XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    /* The blue agent owns blue 0..2: id 3 is not its robot. */
    ck_assert_int_eq(radio_core_commands(&core, "COMMANDS_BLUE", &m, T0), 1);
    ck_assert_ptr_nonnull(strstr(last_report, "may not command BLUE robot 3"));
    /* A yellow agent naming team blue in its message reaches nothing. */
    ck_assert_int_eq(radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0), 4);
    ck_assert_ptr_nonnull(strstr(last_report, "other team"));
    /* An agent channel the table does not know reaches nothing either. */
    ck_assert_int_eq(radio_core_commands(&core, "COMMANDS_ROGUE", &m, T0), 4);
    ck_assert_int_eq(core.st.refused, 9);
    ck_assert_int_eq(reports, 9);
    const rt_decoded_t *d = cycle(T0 + 5 * MS);
    ck_assert_int_eq(rt_count(d, XB_CMD_BODY_VELOCITY, -1), 3);
    for (int i = 0; i < d->n; i++)
        ck_assert_msg(d->msg[i].dst == 0x10 || d->msg[i].dst == 0x11 || d->msg[i].dst == 0x12,
                      "packet to 0x%02x", d->msg[i].dst);
}
END_TEST

static void send_lissajous(double amp, int64_t now)
{
    xb_robot_cmd_t m;
    xb_robot_command_t c[1];
    rt_cmd_init(&m, c, 1, 0, XB_ROBOT_COMMAND_T_LEVEL_LISSAJOUS);
    c[0].lissajous = (xb_lissajous_t){.amp_x = amp, .amp_y = 0.3, .period_x = 2.0, .period_y = 2.0,
                                      .end_x = 1.0, .end_y = 1.0};
    ck_assert_int_eq(radio_core_commands(&core, "COMMANDS_YELLOW", &m, now), 0);
}

START_TEST(lissajous_sent_once_resent_until_acked)
{
    send_lissajous(0.5, T0);
    const rt_decoded_t *d = cycle(T0 + 1 * MS);
    ack(0, XB_CMD_AUX, 0, T0 + 2 * MS);
    int k = rt_find(d, XB_CMD_LISSAJOUS, 0);
    ck_assert_int_ge(k, 0);
    ck_assert_uint_eq(d->msg[k].u.liss.dur_x, 100);
    ck_assert_float_eq_tol(d->msg[k].u.liss.amp_x, 0.5f, 1e-3f);
    ck_assert(d->msg[k].want_ack);
    uint8_t tag1 = XB_PARAM_TAG(d->param[k]);
    /* The same figure again: the firmware runs it, nothing is resent. */
    send_lissajous(0.5, T0 + 20 * MS);
    ck_assert_int_eq(rt_count(cycle(T0 + 21 * MS), XB_CMD_LISSAJOUS, 0), 0);
    /* No ACK within ack_timeout: resent with the SAME tag, so a firmware
     * that ran it and only lost the ACK ignores the repeat. */
    send_lissajous(0.5, T0 + 40 * MS);
    d = cycle(T0 + 61 * MS);
    k = rt_find(d, XB_CMD_LISSAJOUS, 0);
    ck_assert_int_ge(k, 0);
    uint8_t tag2 = XB_PARAM_TAG(d->param[k]);
    ck_assert_uint_eq(tag1, tag2);
    /* An ACK of another command code does not count; the right one does. */
    ack(0, XB_CMD_TRACK, XB_MAKE_PARAM(tag1, 1, 0), T0 + 70 * MS);
    ck_assert_int_eq(core.robot[0].path.state, RADIO_SLOT_WAIT);
    ack(0, XB_CMD_LISSAJOUS, XB_MAKE_PARAM(tag2, 3, 0), T0 + 71 * MS);
    send_lissajous(0.5, T0 + 80 * MS);
    ck_assert_int_eq(rt_count(cycle(T0 + 200 * MS), XB_CMD_LISSAJOUS, 0), 0);
    ck_assert_int_eq(core.st.resent, 1);
    /* A changed figure goes out at once. */
    send_lissajous(0.6, T0 + 210 * MS);
    d = cycle(T0 + 211 * MS);
    k = rt_find(d, XB_CMD_LISSAJOUS, 0);
    ck_assert_int_ge(k, 0);
    ck_assert_float_eq_tol(d->msg[k].u.liss.amp_x, 0.6f, 1e-3f);
}
END_TEST

START_TEST(one_shot_given_up_after_retries)
{
    send_lissajous(0.5, T0);
    int sent = 0;
    for (int64_t t = T0; t < T0 + 300 * MS; t += 20 * MS) {
        send_lissajous(0.5, t);
        sent += rt_count(cycle(t + MS), XB_CMD_LISSAJOUS, 0);
    }
    ck_assert_int_eq(sent, 1 + cfg.ack_retries);
    ck_assert_int_eq(core.st.ack_lost, 2); /* the figure and the AUX */
    ck_assert_int_gt(notices, 0);
}
END_TEST

/* issue #12: a robot whose agent dies stops within 200 ms: the radio never
 * pushes a velocity older than max_age (100 ms), it sends STOP instead. */
START_TEST(max_age_replaces_old_velocity_by_stop)
{
    xb_robot_cmd_t m;
    xb_robot_command_t c[2];
    rt_cmd_init(&m, c, 2, 0, XB_ROBOT_COMMAND_T_LEVEL_WHEEL_SPEED);
    radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0);
    ck_assert_int_eq(rt_count(cycle(T0 + 10 * MS), XB_CMD_WHEEL_SPEED, -1), 2);
    /* No fresh command, but not yet max_age old: repeated each cycle. */
    ck_assert_int_eq(rt_count(cycle(T0 + 25 * MS), XB_CMD_WHEEL_SPEED, -1), 0); /* sent 15 ms ago */
    ck_assert_int_eq(rt_count(cycle(T0 + 40 * MS), XB_CMD_WHEEL_SPEED, -1), 2);
    ck_assert_int_eq(rt_count(cycle(T0 + 90 * MS), XB_CMD_WHEEL_SPEED, -1), 2);
    /* Robot 1 keeps being commanded, robot 0 not. */
    m.num_commands = 1;
    c[0] = c[1];
    radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0 + 95 * MS);
    const rt_decoded_t *d = cycle(T0 + 101 * MS);
    int k = rt_find(d, XB_CMD_STOP, 0);
    ck_assert_int_ge(k, 0);
    ck_assert(d->msg[k].want_ack);
    ck_assert_int_eq(rt_count(d, XB_CMD_WHEEL_SPEED, 0), 0);
    ck_assert_int_eq(rt_count(d, XB_CMD_WHEEL_SPEED, 1), 1);
    ck_assert_int_eq(rt_count(d, XB_CMD_STOP, 1), 0);
    ck_assert_int_eq(core.st.timeouts, 1);
    /* Resent until acknowledged, then silence (but for status polls). */
    ck_assert_int_eq(rt_count(cycle(T0 + 170 * MS), XB_CMD_STOP, 0), 1);
    ack(0, XB_CMD_STOP, 0, T0 + 175 * MS);
    for (int64_t t = T0 + 200 * MS; t < T0 + 800 * MS; t += 20 * MS) {
        d = cycle(t);
        ck_assert_int_eq(rt_count(d, XB_CMD_STOP, 0), 0);
        ck_assert_int_eq(rt_count(d, XB_CMD_WHEEL_SPEED, 0), 0);
    }
    /* A new command revives the robot. */
    rt_cmd_init(&m, c, 1, 0, XB_ROBOT_COMMAND_T_LEVEL_VOLTAGE);
    radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0 + 900 * MS);
    ck_assert_int_eq(rt_count(cycle(T0 + 910 * MS), XB_CMD_VOLTAGE, 0), 1);
}
END_TEST

/* A path runs on the robot by itself: it is stopped after command_timeout. */
START_TEST(path_stopped_after_command_timeout)
{
    send_lissajous(0.5, T0);
    const rt_decoded_t *d = cycle(T0 + MS);
    ck_assert_int_eq(rt_count(d, XB_CMD_LISSAJOUS, 0), 1);
    ack(0, XB_CMD_LISSAJOUS, d->param[rt_find(d, XB_CMD_LISSAJOUS, 0)], T0 + 2 * MS);
    ack(0, XB_CMD_AUX, 0, T0 + 2 * MS);
    for (int64_t t = T0 + 21 * MS; t < T0 + 250 * MS; t += 20 * MS)
        ck_assert_int_eq(rt_count(cycle(t), XB_CMD_STOP, 0), 0);
    ck_assert_int_eq(rt_count(cycle(T0 + 261 * MS), XB_CMD_STOP, 0), 1);
}
END_TEST

/* A frame's push: what changed goes first; the keep-alive cycle then sends
 * nothing the push already carried. */
START_TEST(push_sends_changes_first_and_cycle_only_the_rest)
{
    xb_robot_cmd_t m;
    xb_robot_command_t c[3];
    rt_cmd_init(&m, c, 3, 0, XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    for (int i = 0; i < 3; i++)
        c[i].vx = 0.5;
    radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0);
    size_t n = radio_core_push(&core, T0, buf);
    rt_decode(buf, n, &dec);
    ck_assert_int_eq(rt_count(&dec, XB_CMD_BODY_VELOCITY, -1), 3);
    for (int i = 0; i < 3; i++)
        ack(xb_robot_addr(0, i), XB_CMD_AUX, 0, T0 + MS);
    /* Next frame: only robot 2's command changed. */
    c[2].vx = 0.7;
    radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0 + 20 * MS);
    n = radio_core_push(&core, T0 + 20 * MS, buf);
    rt_decode(buf, n, &dec);
    ck_assert_int_eq(dec.n, 3 + 2); /* + one poll */
    ck_assert_int_eq(dec.msg[0].code, XB_CMD_BODY_VELOCITY);
    ck_assert_uint_eq(dec.msg[0].dst, 2);
    ck_assert_float_eq_tol(dec.msg[0].u.vel.vx, 0.7f, 1e-3f);
    ck_assert_uint_eq(dec.msg[1].dst, 0);
    ck_assert_uint_eq(dec.msg[2].dst, 1);
    /* The keep-alive cycle 5 ms later: everything went out with the push. */
    ck_assert_int_eq(cycle(T0 + 25 * MS)->n, 0);
    /* A frame nobody commanded (agent skipped it): the cycle repeats the
     * velocities once they are 1.5 cycles old. */
    ck_assert_int_eq(rt_count(cycle(T0 + 40 * MS), XB_CMD_BODY_VELOCITY, -1), 0);
    ck_assert_int_eq(rt_count(cycle(T0 + 50 * MS), XB_CMD_BODY_VELOCITY, -1), 3);
    ck_assert_int_eq(core.st.pushes, 2);
}
END_TEST

/* 115 200 Bd carries 230 bytes per 20 ms cycle: a push keeps within what the
 * line has room for, changes always included. */
START_TEST(push_keeps_within_the_line_rate)
{
    xb_robot_cmd_t m;
    xb_robot_command_t c[16];
    rt_cmd_init(&m, c, 16, 0, XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0 - 50 * MS);
    radio_core_push(&core, T0 - 50 * MS, buf); /* no line limit yet: motion, AUX, a poll */
    for (int i = 0; i < 16; i++)
        ack(xb_robot_addr(0, i), XB_CMD_AUX, 0, T0 - 45 * MS);
    radio_core_set_line(&core, 115200);
    for (int i = 0; i < 16; i++)
        c[i].vx = 0.1;
    radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0);
    size_t n = radio_core_push(&core, T0, buf);
    rt_decode(buf, n, &dec);
/* 16 changed packets = 208 bytes; the poll (26 bytes) would not fit */
    ck_assert_int_eq(dec.n, 16);
    ck_assert_int_eq(rt_count(&dec, XB_CMD_STATUS_REQUEST, -1), 0);
    /* 5 ms later the line is still busy for 13 ms (150 bytes): of the 16
     * commanded robots the 2 that changed go, and what fits of the rest. */
    c[3].vx = c[9].vx = 0.2;
    radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0 + 5 * MS);
    n = radio_core_push(&core, T0 + 5 * MS, buf);
    rt_decode(buf, n, &dec);
    ck_assert_uint_eq(dec.msg[0].dst, 3);
    ck_assert_uint_eq(dec.msg[1].dst, 9);
    ck_assert_int_le((int)n, 230 - 150 + XB_FRAME_LEN);
    ck_assert_int_ge(dec.n, 2);
    ck_assert_int_gt(core.st.deferred, 0);
}
END_TEST

START_TEST(status_pages_become_robot_status)
{
    xb_msg_t m = rt_reply_msg(XB_CMD_STATUS, xb_robot_addr(1, 2));
    m.u.status.page = XB_STATUS_PAGE_WHEELS;
    m.u.status.wheel_speed[0] = 1.5f;
    m.u.status.wheel_speed[2] = -2.25f;
    xb_robot_status_t st[4];
    ck_assert_int_eq(reply(&m, T0, st, 4), 0);
    m.u.status.page = XB_STATUS_PAGE_BASIC;
    m.u.status.basic = (xb_status_basic_t){.level = XB_LEVEL_TRACK, .flags = XB_STATUS_BALL | XB_STATUS_BUSY,
                                           .battery = 14.8f, .kicker_voltage = 25.0f, .accepted = 7, .rejected = 2};
    ck_assert_int_eq(reply(&m, T0 + MS, st, 4), 1);
    ck_assert_int_eq(st[0].team, 1);
    ck_assert_int_eq(st[0].id, 2);
    ck_assert_int_eq(st[0].level, XB_LEVEL_TRACK);
    ck_assert(st[0].ball && st[0].busy && !st[0].watchdog && !st[0].dribbler);
    ck_assert_double_eq_tol(st[0].battery, 14.8, 0.05);
    ck_assert_double_eq_tol(st[0].wheel_speed[0], 1.5, 0.01);
    ck_assert_double_eq_tol(st[0].wheel_speed[2], -2.25, 0.01);
    ck_assert_int_eq(st[0].accepted, 7);
    ck_assert_int_eq(st[0].seq, 0);
    ck_assert_int_eq(st[0].utime, T0 + MS);
    /* The robot that answered is now polled. */
    const rt_decoded_t *d = cycle(T0 + 2 * MS);
    ck_assert_int_eq(rt_count(d, XB_CMD_STATUS_REQUEST, xb_robot_addr(1, 2)), 2);
}
END_TEST

START_TEST(watchdog_stopped_path_resent_once)
{
    send_lissajous(0.5, T0);
    const rt_decoded_t *d = cycle(T0 + MS);
    int k = rt_find(d, XB_CMD_LISSAJOUS, 0);
    ack(0, XB_CMD_LISSAJOUS, d->param[k], T0 + 2 * MS);
    ack(0, XB_CMD_AUX, 0, T0 + 2 * MS);
    xb_msg_t m = rt_reply_msg(XB_CMD_STATUS, 0);
    m.u.status.page = XB_STATUS_PAGE_BASIC;
    m.u.status.basic.level = XB_LEVEL_LOCAL_POSITION; /* the figure ended by itself */
    xb_robot_status_t st[2];
    reply(&m, T0 + 10 * MS, st, 2);
    send_lissajous(0.5, T0 + 20 * MS);
    ck_assert_int_eq(rt_count(cycle(T0 + 21 * MS), XB_CMD_LISSAJOUS, 0), 0);
    m.u.status.basic.level = XB_LEVEL_STOP; /* the watchdog stopped it */
    m.u.status.basic.flags = XB_STATUS_WATCHDOG;
    reply(&m, T0 + 30 * MS, st, 2);
    send_lissajous(0.5, T0 + 40 * MS);
    ck_assert_int_eq(rt_count(cycle(T0 + 41 * MS), XB_CMD_LISSAJOUS, 0), 1);
    ck_assert_int_eq(core.st.path_restarts, 1);
    /* Still flagged while the resend is unacknowledged: no second restart. */
    reply(&m, T0 + 50 * MS, st, 2);
    ck_assert_int_eq(core.st.path_restarts, 1);
}
END_TEST

START_TEST(corrupt_replies_counted_and_resynchronised)
{
    xb_msg_t m = rt_reply_msg(XB_CMD_STATUS, 3);
    m.u.status.page = XB_STATUS_PAGE_BASIC;
    xb_packet_t p[XB_MAX_PARTS];
    xb_encode(&m, 0, p);
    uint8_t stream[4 * XB_FRAME_LEN];
    for (int i = 0; i < 4; i++)
        xb_frame_packet(&p[0], stream + i * XB_FRAME_LEN);
    stream[5] ^= 0x10; /* frame 0: a flipped bit */
    /* frame 1: its byte 7 lost, so it would swallow frame 2's sync byte */
    memmove(stream + 13 + 7, stream + 13 + 8, sizeof stream - (13 + 8));
    xb_robot_status_t st[4];
    int k = radio_core_rx(&core, stream, sizeof stream - 1, T0, st, 4);
    ck_assert_int_eq(k, 2); /* frames 2 and 3 */
    ck_assert_int_eq(core.st.replies_bad, 2);
    ck_assert_int_eq(reports, 2);
}
END_TEST

START_TEST(aux_refresh_never_kicks_twice)
{
    xb_robot_cmd_t m;
    xb_robot_command_t c[1];
    rt_cmd_init(&m, c, 1, 0, XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    c[0].kick_mode = XB_KICK_NOW;
    c[0].kick_speed = 2.0;
    c[0].dribbler = XB_DRIBBLER_ON;
    int64_t t = T0;
    int kicks = 0, aux = 0;
    for (; t < T0 + 2500 * MS; t += 20 * MS) {
        radio_core_commands(&core, "COMMANDS_YELLOW", &m, t);
        const rt_decoded_t *d = cycle(t + MS);
        int k = rt_find(d, XB_CMD_AUX, 0);
        if (k >= 0) {
            aux++;
            kicks += d->msg[k].u.aux.kick_mode == XB_KICK_NOW;
            ck_assert_uint_eq(d->msg[k].u.aux.dribbler, XB_DRIBBLER_ON);
            ack(0, XB_CMD_AUX, 0, t + 2 * MS);
        }
    }
    ck_assert_int_eq(kicks, 1);
    ck_assert_int_eq(aux, 3); /* the change, then a refresh each second */
}
END_TEST

START_TEST(path_robot_gets_keepalive)
{
    int64_t t = T0;
    int requests = 0;
    for (; t < T0 + 200 * MS; t += 20 * MS) {
        send_lissajous(0.5, t);
        const rt_decoded_t *d = cycle(t + MS);
        int k = rt_find(d, XB_CMD_LISSAJOUS, 0);
        if (k >= 0)
            ack(0, XB_CMD_LISSAJOUS, d->param[k], t + 2 * MS);
        if (rt_find(d, XB_CMD_AUX, 0) >= 0)
            ack(0, XB_CMD_AUX, 0, t + 2 * MS);
        requests += rt_count(d, XB_CMD_STATUS_REQUEST, 0);
    }
    /* Polled (2 requests) every cycle it is the only robot known; never silent
     * longer than keepalive. */
    ck_assert_int_ge(requests, 10);
    ck_assert_int_eq(core.st.sent[XB_CMD_LISSAJOUS], 4);
}
END_TEST

/* A command's tracked pose goes out once, behind the changed motion and the
 * one-shots (here the first AUX), with its age at transmission; a pose older
 * than a POSE can carry is counted and not sent. */
START_TEST(pose_sent_once_with_its_age)
{
    xb_robot_cmd_t m;
    xb_robot_command_t c[1];
    rt_cmd_init(&m, c, 1, 0, XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    c[0].vx = 0.5;
    c[0].pose_valid = true;
    c[0].pose_x = 1.25;
    c[0].pose_y = -0.5;
    c[0].pose_phi = 4.0; /* unwrapped: goes out wrapped */
    c[0].pose_utime = T0 - 31 * MS;
    ck_assert_int_eq(radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0), 0);
    const rt_decoded_t *d = cycle(T0 + 5 * MS);
    int k = rt_find(d, XB_CMD_POSE, 0);
    ck_assert_int_eq(k, 2);
    ck_assert_int_eq(d->msg[0].code, XB_CMD_BODY_VELOCITY);
    ck_assert_int_eq(d->msg[1].code, XB_CMD_AUX);
    ck_assert_int_eq(d->msg[k].u.pose.age_ms, 36);
    ck_assert_float_eq_tol(d->msg[k].u.pose.x, 1.25f, 1e-3f);
    ck_assert_float_eq_tol(d->msg[k].u.pose.y, -0.5f, 1e-3f);
    ck_assert_float_eq_tol(d->msg[k].u.pose.phi, (float)(4.0 - 2 * M_PI), 1e-4f);
    ck_assert_int_eq(rt_count(cycle(T0 + 25 * MS), XB_CMD_POSE, 0), 0); /* once */
    /* The next command's pose, too old by the time of the cycle. */
    c[0].pose_utime = T0 + 25 * MS - 300 * MS;
    radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0 + 30 * MS);
    ck_assert_int_eq(rt_count(cycle(T0 + 45 * MS), XB_CMD_POSE, 0), 0);
    ck_assert_int_eq(core.st.poses_stale, 1);
    /* A pose a value the wire cannot hold refuses the command. */
    c[0].pose_utime = T0;
    c[0].pose_x = NAN;
    ck_assert_int_eq(radio_core_commands(&core, "COMMANDS_YELLOW", &m, T0 + 50 * MS), 1);
}
END_TEST

int main(void)
{
    const TTest *tests[] = {
        pose_sent_once_with_its_age,
        push_sixteen_robots_motion_first,
        ownership_refuses_other_team_and_foreign_ids,
        lissajous_sent_once_resent_until_acked,
        one_shot_given_up_after_retries,
        max_age_replaces_old_velocity_by_stop,
        path_stopped_after_command_timeout,
        push_sends_changes_first_and_cycle_only_the_rest,
        push_keeps_within_the_line_rate,
        status_pages_become_robot_status,
        watchdog_stopped_path_resent_once,
        corrupt_replies_counted_and_resynchronised,
        aux_refresh_never_kicks_twice,
        path_robot_gets_keepalive,
        NULL,
    };
    return rt_run_tests("radio_core", setup, NULL, tests);
}
