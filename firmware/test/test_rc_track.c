/* Track catalogue (Tab. 3.4): every element ends at the commanded relative
 * pose (1 mm / 0.5 degree) with bounded steps and the commanded bulge;
 * chained elements run in order and compose; stop pre-empts a running
 * track; a full queue is refused; dribble and shot use the light barrier. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rc_test_rig.h"
#include "rc_pathspeed.h"
#include "rc_track.h"
#include "xb_geom.h"

static const uint8_t ADDR = 0x05;
static const float T = 0.02f, VMAX = 2.0f, AMAX = 4.0f;

static xb_track_params_t element(uint8_t kind, float L, float dir, float end_phi, float width, float speed)
{
    xb_track_params_t e;
    memset(&e, 0, sizeof e);
    e.kind = kind;
    e.length = L;
    e.direction = dir;
    e.end_phi = end_phi;
    e.width = width;
    e.speed = speed;
    return e;
}

/* Lateral offset of p from the chord of e (left positive). */
static float lateral(const xb_track_params_t *e, rc_pose_t p)
{
    return -sinf(e->direction) * p.x + cosf(e->direction) * p.y;
}

START_TEST(every_element_ends_at_its_pose)
{
    const rc_pose_t origin = {0.3f, -0.2f, 0.7f};
    for (uint8_t kind = 0; kind < XB_TRACK_KINDS; kind++) {
        xb_track_params_t e = element(kind, 1.2f, 0.5f, 1.2f, kind == XB_TRACK_ARC ? -0.3f : 0.25f, 1.0f);
        rc_track_t t;
        rc_track_limits(&t, NULL); /* the pure generator: no robot's curvature limits */
        rc_track_reset(&t, origin);
        ck_assert(rc_track_add(&t, &e, origin, VMAX, AMAX));
        rc_pose_t prev = origin;
        float bulge = 0.0f, max_step = 0.0f;
        int n = 0;
        while (rc_track_tick(&t, T, VMAX, AMAX)) {
            max_step = fmaxf(max_step, hypotf(t.sp.x - prev.x, t.sp.y - prev.y));
            prev = t.sp;
            xb_vec2_t rel = xb_to_local((xb_pose_t){origin.x, origin.y, origin.phi}, (xb_vec2_t){t.sp.x, t.sp.y});
            float l = lateral(&e, (rc_pose_t){rel.x, rel.y, 0.0f});
            if (fabsf(l) > fabsf(bulge))
                bulge = l;
            ck_assert_int_lt(++n, 10000);
        }
        xb_pose_t end = xb_pose_relative((xb_pose_t){origin.x, origin.y, origin.phi}, (xb_pose_t){t.sp.x, t.sp.y, t.sp.phi});
        float ex = 1.2f * cosf(0.5f), ey = 1.2f * sinf(0.5f);
        printf("kind %d: %d ticks, end error %.3f mm / %.4f deg, bulge %.1f mm, max step %.1f mm\n", kind, n,
               (double)(1000.0f * hypotf(end.x - ex, end.y - ey)), (double)(57.3f * fabsf(end.phi - 1.2f)),
               (double)(1000.0f * bulge), (double)(1000.0f * max_step));
        ck_assert_float_lt(hypotf(end.x - ex, end.y - ey), 0.001f);
        ck_assert_float_lt(fabsf(t.sp.phi - origin.phi - 1.2f), 0.5f / 57.2958f);
        ck_assert_float_le(max_step, 1.0f * T * 1.03f); /* cruise speed, within the arc-length table error */
        ck_assert_uint_eq(t.done, 1);
        bool straight = kind == XB_TRACK_STRAIGHT || kind == XB_TRACK_DRIBBLE || kind == XB_TRACK_SHOT;
        if (straight)
            ck_assert_float_lt(fabsf(bulge), 1e-4f);
        else if (kind != XB_TRACK_AVOID_LONG)
            ck_assert_float_eq_tol(bulge, e.width, 0.002f);
        else
            ck_assert_float_eq_tol(bulge, e.width, 1e-4f);
    }
}
END_TEST

/* With the robot's limits the profile slows down where the curvature asks
 * more than the reach: an arc of radius 1.25 m at 2 m/s would need 3.2
 * m/s^2; the speed at every table point keeps v^2 kappa within
 * RC_PATH_SHARE of the reach, and the element still ends at its pose. */
START_TEST(curvature_limits_the_speed)
{
    rc_params_t prm;
    rc_params_default(&prm);
    xb_track_params_t e = element(XB_TRACK_ARC, 2.0f, 0.0f, 0.0f, 0.5f, 2.0f);
    const float R = (1.0f + 0.5f * 0.5f) / (2.0f * 0.5f); /* (L^2/4 + h^2) / 2h */
    rc_track_t t, free_run;
    rc_track_limits(&t, &prm);
    rc_track_limits(&free_run, NULL);
    rc_track_reset(&t, (rc_pose_t){0, 0, 0});
    rc_track_reset(&free_run, (rc_pose_t){0, 0, 0});
    ck_assert(rc_track_add(&t, &e, t.sp, VMAX, AMAX));
    ck_assert(rc_track_add(&free_run, &e, free_run.sp, VMAX, AMAX));
    float reach = prm.max_accel, peak = 0.0f, peak_free = 0.0f;
    for (int d = 0; d < 360; d += 5)
        reach = fminf(reach, rc_accel_reach(&prm, cosf(d * 0.0174533f), sinf(d * 0.0174533f)));
    for (int i = 1; i < RC_TRACK_TABLE; i++) {
        peak = fmaxf(peak, t.v_table[i]);
        peak_free = fmaxf(peak_free, free_run.v_table[i]);
    }
    int n = 0, n_free = 0;
    while (rc_track_tick(&t, T, VMAX, AMAX))
        n++;
    while (rc_track_tick(&free_run, T, VMAX, AMAX))
        n_free++;
    printf("arc R %.2f m at 2 m/s: peak speed %.2f m/s (free %.2f; the weakest direction reaches %.2f m/s^2), "
           "%d ticks (free %d)\n", (double)R, (double)peak, (double)peak_free, (double)reach, n, n_free);
    ck_assert_float_eq_tol(peak_free, 2.0f, 1e-4f);
    ck_assert_float_lt(peak * peak / R, RC_PATH_SHARE * prm.max_accel + 1e-3f);
    ck_assert_float_ge(peak * peak / R, RC_PATH_SHARE * reach * 0.95f); /* no slower than the reach asks */
    ck_assert_int_gt(n, n_free);
    ck_assert_float_lt(hypotf(t.sp.x - 2.0f, t.sp.y), 1e-4f);
}
END_TEST

START_TEST(arc_from_start_tangent)
{
    /* No width: the circle arc is fixed by the start tangent, 40 degrees left of the chord. */
    xb_track_params_t e = element(XB_TRACK_ARC, 1.0f, 0.0f, 0.0f, 0.0f, 0.5f);
    e.start_phi = 40.0f / 57.2958f;
    rc_pose_t p0 = rc_track_point(&e, 0.0f), p1 = rc_track_point(&e, 0.001f), pe = rc_track_point(&e, 1.0f);
    ck_assert_float_eq_tol(atan2f(p1.y - p0.y, p1.x - p0.x), e.start_phi, 0.01f);
    ck_assert_float_eq_tol(pe.x, 1.0f, 1e-6f);
    ck_assert_float_eq_tol(pe.y, 0.0f, 1e-6f);
    /* More than a half circle (sagitta beyond L/2) still ends on the chord end. */
    e = element(XB_TRACK_ARC, 0.4f, 1.0f, 0.0f, 0.5f, 0.5f);
    rc_pose_t mid = rc_track_point(&e, 0.5f), end = rc_track_point(&e, 1.0f);
    ck_assert_float_eq_tol(lateral(&e, mid), 0.5f, 1e-4f);
    ck_assert_float_eq_tol(end.x, 0.4f * cosf(1.0f), 1e-5f);
    ck_assert_float_eq_tol(end.y, 0.4f * sinf(1.0f), 1e-5f);
}
END_TEST

static void send_track(rc_rig_t *r, xb_track_params_t e, bool chain, bool ack)
{
    xb_msg_t m = rig_msg(XB_CMD_TRACK);
    m.u.track = e;
    m.u.track.chain = chain;
    m.want_ack = ack;
    rig_send(r, &m, ADDR);
}

START_TEST(chain_runs_in_order)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_BODY);
    xb_track_params_t e[3] = {element(XB_TRACK_STRAIGHT, 0.5f, 0.0f, 0.5f, 0.0f, 0.8f),
                              element(XB_TRACK_ARC, 0.6f, 0.3f, -0.5f, 0.15f, 0.8f),
                              element(XB_TRACK_AVOID_LATE, 0.4f, -1.0f, 1.0f, -0.1f, 0.8f)};
    send_track(&r, e[0], false, false);
    send_track(&r, e[1], true, false);
    send_track(&r, e[2], true, false);
    rig_cycle(&r);
    ck_assert_int_eq(r.rc.level, XB_LEVEL_TRACK);
    ck_assert_int_eq(r.rc.track.len, 2);
    uint8_t order[8];
    int seen = 0;
    uint32_t started = 0;
    xb_msg_t poll = rig_msg(XB_CMD_STATUS_REQUEST);
    for (int k = 0; k < 300 && (r.rc.track.running || seen == 0); k++) {
        rig_drive(&r, &poll, ADDR, 0.02f);
        if (r.rc.track.started != started && r.rc.track.running) {
            started = r.rc.track.started;
            ck_assert_int_lt(seen, 8);
            order[seen++] = r.rc.track.cur.kind;
        }
    }
    ck_assert_int_eq(seen, 3);
    for (int i = 0; i < 3; i++)
        ck_assert_int_eq(order[i], e[i].kind);
    /* The chain composes exactly: end = e0 (+) e1 (+) e2 from the start. */
    xb_pose_t want = {0.0f, 0.0f, 0.0f};
    for (int i = 0; i < 3; i++) {
        xb_pose_t rel = {e[i].length * cosf(e[i].direction), e[i].length * sinf(e[i].direction), e[i].end_phi};
        want = xb_pose_compose(want, rel);
    }
    ck_assert_float_eq_tol(r.rc.track.sp.x, want.x, 0.001f);
    ck_assert_float_eq_tol(r.rc.track.sp.y, want.y, 0.001f);
    ck_assert_float_eq_tol(r.rc.track.sp.phi, 1.0f, 0.5f / 57.3f);
    /* And the robot itself got there. */
    rig_drive(&r, &poll, ADDR, 0.5f);
    printf("chain: robot ends %.1f mm / %.2f deg from the composed pose\n",
           (double)(1000.0f * hypotf(r.rc.odom.pose.x - want.x, r.rc.odom.pose.y - want.y)),
           (double)(57.3f * fabsf(r.rc.odom.pose.phi - 1.0f)));
    ck_assert_float_lt(hypotf(r.rc.odom.pose.x - want.x, r.rc.odom.pose.y - want.y), 0.01f);
    ck_assert_float_lt(fabsf(r.rc.odom.pose.phi - 1.0f), 0.02f);
}
END_TEST

START_TEST(stop_preempts_track)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_BODY);
    send_track(&r, element(XB_TRACK_STRAIGHT, 3.0f, 0.0f, 0.0f, 0.0f, 1.5f), false, false);
    send_track(&r, element(XB_TRACK_STRAIGHT, 1.0f, 1.0f, 0.0f, 0.0f, 1.5f), true, false);
    xb_msg_t poll = rig_msg(XB_CMD_STATUS_REQUEST);
    rig_drive(&r, &poll, ADDR, 0.4f);
    ck_assert(r.rc.track.running);
    ck_assert_float_gt(fabsf(r.host.pwm[0]), 0.05f);
    xb_msg_t stop = rig_msg(XB_CMD_STOP);
    rig_send(&r, &stop, ADDR);
    rig_cycle(&r);
    ck_assert_int_eq(r.rc.level, XB_LEVEL_STOP);
    ck_assert(!r.rc.track.running);
    ck_assert_int_eq(r.rc.track.len, 0);
    for (int i = 0; i < 3; i++)
        ck_assert_float_eq(r.host.pwm[i], 0.0f);
    /* The queued element does not resume later. */
    rig_drive(&r, &poll, ADDR, 0.2f);
    ck_assert_int_eq(r.rc.level, XB_LEVEL_STOP);
}
END_TEST

START_TEST(retransmission_not_replayed)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_BODY);
    xb_track_params_t e = element(XB_TRACK_STRAIGHT, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    uint8_t tag = r.tag;
    send_track(&r, e, false, true);
    xb_msg_t poll = rig_msg(XB_CMD_STATUS_REQUEST), a;
    rig_drive(&r, &poll, ADDR, 0.2f);
    ck_assert_uint_eq(r.rc.track.started, 1);
    while (rig_reply(&r, &a) == 1) /* drop the ACK and the status replies: "lost" */
        ;
    /* The master resends with the same tag: acknowledged, not restarted. */
    r.tag = tag;
    send_track(&r, e, false, true);
    rig_cycle(&r);
    ck_assert_int_eq(rig_reply(&r, &a), 1);
    ck_assert_int_eq(a.code, XB_CMD_ACK);
    ck_assert_int_eq(a.u.ack.accepted, 1);
    ck_assert_uint_eq(r.rc.track.started, 1);
    ck_assert_uint_eq(r.rc.duplicates, 1);
    /* The same element under a new tag is a new command. */
    send_track(&r, e, false, false);
    rig_cycle(&r);
    ck_assert_uint_eq(r.rc.track.started, 2);
    /* And the same tag long after is new as well. */
    rig_drive(&r, &poll, ADDR, 0.6f);
    r.tag = (uint8_t)(r.tag - 1u);
    send_track(&r, e, false, false);
    rig_cycle(&r);
    ck_assert_uint_eq(r.rc.track.started, 3);
}
END_TEST

START_TEST(full_queue_refused)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_WHEELS);
    send_track(&r, element(XB_TRACK_STRAIGHT, 2.0f, 0.0f, 0.0f, 0.0f, 0.5f), false, false);
    for (int i = 0; i < RC_TRACK_QUEUE; i++) /* distinct, or they would pass for retransmissions */
        send_track(&r, element(XB_TRACK_STRAIGHT, 0.1f + 0.01f * (float)i, 0.0f, 0.0f, 0.0f, 0.5f), true, false);
    rig_cycle(&r);
    send_track(&r, element(XB_TRACK_STRAIGHT, 0.1f, 0.0f, 0.0f, 0.0f, 0.5f), true, true);
    rig_cycle(&r);
    xb_msg_t a;
    ck_assert_int_eq(rig_reply(&r, &a), 1);
    ck_assert_int_eq(a.code, XB_CMD_ACK);
    ck_assert_int_eq(a.u.ack.cmd, XB_CMD_TRACK);
    ck_assert_int_eq(a.u.ack.accepted, 0);
    xb_status_basic_t s;
    robocon_get_status(&r.rc, &s);
    ck_assert_int_ne(s.flags & XB_STATUS_QUEUE_FULL, 0);
    ck_assert_int_ne(s.flags & XB_STATUS_BUSY, 0);
}
END_TEST

START_TEST(dribble_ends_on_ball_and_shot_fires)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_BODY);
    r.host.kicker_voltage = 25.0f;
    send_track(&r, element(XB_TRACK_DRIBBLE, 1.0f, 0.0f, 0.0f, 0.0f, 0.5f), false, false);
    send_track(&r, element(XB_TRACK_SHOT, 0.5f, 0.0f, 0.0f, 0.0f, 0.5f), true, false);
    xb_msg_t poll = rig_msg(XB_CMD_STATUS_REQUEST);
    rig_drive(&r, &poll, ADDR, 0.5f);
    ck_assert(r.rc.track.running);
    ck_assert_int_eq(r.rc.track.cur.kind, XB_TRACK_DRIBBLE);
    ck_assert_float_eq(r.host.dribbler, 1.0f);
    ck_assert_float_eq(r.host.kick_pulse_ms, 0.0f);
    r.host.light_barrier = true; /* ball caught: the dribble element ends here */
    rig_drive(&r, &poll, ADDR, 0.04f);
    ck_assert_int_eq(r.rc.track.cur.kind, XB_TRACK_SHOT);
    ck_assert_float_lt(r.rc.track.origin.x, 0.5f); /* the shot started where the ball was caught */
    /* The shot fires through the barrier: ball present and kicker charged. */
    ck_assert_float_gt(r.host.kick_pulse_ms, 0.0f);
    ck_assert_uint_eq(r.rc.aux.kicks, 1);
}
END_TEST

START_TEST(kicker_strength_and_modes)
{
    rc_params_t p;
    rc_params_default(&p);
    ck_assert_float_eq(rc_kick_pulse_ms(&p, 0.0f, 25.0f), p.kick_pulse_max_ms);
    ck_assert_float_eq_tol(rc_kick_pulse_ms(&p, 0.9f, 25.0f), p.kick_pulse_max_ms * 0.25f, 1e-4f);
    ck_assert_float_eq(rc_kick_pulse_ms(&p, 3.0f, 25.0f), p.kick_pulse_max_ms); /* capped */
    ck_assert_float_lt(rc_kick_pulse_ms(&p, 1.8f, 160.0f), rc_kick_pulse_ms(&p, 1.8f, 25.0f));

    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_WHEELS);
    xb_msg_t m = rig_msg(XB_CMD_AUX);
    m.u.aux.kick_mode = XB_KICK_ON_BARRIER;
    m.u.aux.kick_speed = 1.0f;
    m.u.aux.dribbler = XB_DRIBBLER_AUTO;
    rig_send(&r, &m, ADDR);
    rig_run(&r, 0.1f);
    ck_assert(r.host.kicker_charging); /* empty capacitor: charging */
    ck_assert_float_eq(r.host.dribbler, 0.0f);
    r.host.light_barrier = true;
    rig_run(&r, 0.1f);
    ck_assert_float_eq(r.host.dribbler, 1.0f); /* auto dribbler on the ball */
    ck_assert_float_eq(r.host.kick_pulse_ms, 0.0f); /* not charged: no kick */
    r.host.kicker_voltage = 25.0f;
    rig_run(&r, 0.01f);
    ck_assert(!r.host.kicker_charging);
    ck_assert_float_gt(r.host.kick_pulse_ms, 0.0f);
    r.host.light_barrier = false;
    rig_run(&r, 0.5f);
    ck_assert_float_eq(r.host.dribbler, 0.0f); /* hold time over */
}
END_TEST

int main(void)
{
    Suite *s = suite_create("rc_track");
    TCase *tc = tcase_create("catalogue");
    tcase_add_test(tc, every_element_ends_at_its_pose);
    tcase_add_test(tc, arc_from_start_tangent);
    tcase_add_test(tc, curvature_limits_the_speed);
    tcase_add_test(tc, chain_runs_in_order);
    tcase_add_test(tc, stop_preempts_track);
    tcase_add_test(tc, retransmission_not_replayed);
    tcase_add_test(tc, full_queue_refused);
    tcase_add_test(tc, dribble_ends_on_ball_and_shot_fires);
    tcase_add_test(tc, kicker_strength_and_modes);
    suite_add_tcase(s, tc);
    return rig_run_suite(s);
}
