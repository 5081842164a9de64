/* Pose correction (rc_fusion): the pose history and its interpolation, the
 * latency compensation from it, anchoring, blending, jumps, stale
 * corrections; and through robocon_step, that a motion running when the
 * odometry is re-anchored goes on relative to the robot. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rc_fusion.h"
#include "rc_test_rig.h"
#include "xb_geom.h"

/* A robot driving along x at v (m/s) while turning at w (rad/s), seen in
 * an odometry frame rotated by rot and shifted by (dx, dy) from the field;
 * recorded every 1.6 ms cycle with the integer ms stamps of hal->millis. */
typedef struct {
    double v, w, rot, dx, dy;
} motion_t;

static rc_pose_t field_at(const motion_t *m, double t)
{
    return (rc_pose_t){(float)(m->v * t), (float)(0.2 * m->v * t * t), (float)(m->w * t)};
}

static rc_pose_t odom_of(const motion_t *m, rc_pose_t f)
{
    xb_vec2_t p = xb_rotate((xb_vec2_t){f.x, f.y}, (float)m->rot);
    return (rc_pose_t){p.x + (float)m->dx, p.y + (float)m->dy, f.phi + (float)m->rot};
}

static double record(rc_fusion_t *f, const motion_t *m, int cycles)
{
    double t = 0;
    for (int k = 0; k <= cycles; k++) {
        t = k * 0.0016;
        rc_fusion_record(f, (uint32_t)(t * 1000.0), odom_of(m, field_at(m, t)));
    }
    return t;
}

START_TEST(history_interpolates)
{
    static rc_fusion_t f;
    rc_fusion_reset(&f);
    motion_t m = {1.0, 0.5, 0, 0, 0};
    double now = record(&f, &m, 200); /* 0.32 s */
    double worst = 0;
    for (int age = 0; age <= 300; age += 7) {
        rc_pose_t p;
        uint32_t ms = (uint32_t)(now * 1000.0) - (uint32_t)age;
        ck_assert(rc_fusion_at(&f, ms, &p));
        rc_pose_t want = field_at(&m, ms * 1e-3);
        worst = fmax(worst, hypot(p.x - want.x, p.y - want.y));
    }
    printf("history: worst interpolation error %.2f mm at 1 m/s over 0..300 ms\n", worst * 1e3);
    ck_assert_double_lt(worst, 0.002); /* the 1 ms stamps: < 1.6 mm at 1 m/s */
    rc_pose_t p;
    ck_assert(!rc_fusion_at(&f, (uint32_t)(now * 1000.0) - 330u, &p)); /* before the first entry */
}
END_TEST

static xb_pose_params_t seen(const motion_t *m, double t, double now)
{
    rc_pose_t p = field_at(m, t);
    return (xb_pose_params_t){p.x, p.y, p.phi, (uint8_t)lround((now - t) * 1000.0 - RC_FUSION_TRANSIT_MS)};
}

START_TEST(anchoring_compensates_the_latency)
{
    /* 2 m/s: the 40 ms since the capture are 80 mm the robot has moved. */
    static rc_fusion_t f;
    rc_fusion_reset(&f);
    motion_t m = {2.0, 1.0, 0.7, 0.4, -1.1};
    double now = record(&f, &m, 150);
    rc_pose_t pose = odom_of(&m, field_at(&m, now)), before = pose;
    xb_pose_params_t z = seen(&m, now - 0.040, now);
    rc_frame_map_t map;
    ck_assert_int_eq(rc_fusion_correct(&f, (uint32_t)(now * 1000.0), &z, &pose, &map), RC_FUSE_ANCHORED);
    rc_pose_t truth = field_at(&m, now);
    double err = hypot(pose.x - truth.x, pose.y - truth.y);
    printf("anchoring at 2 m/s, 40 ms old pose: odometry %.2f mm from the true pose now (uncompensated %.0f mm)\n",
           err * 1e3, hypot(z.x - truth.x, z.y - truth.y) * 1e3);
    ck_assert_double_lt(err, 0.004);
    ck_assert_double_lt(fabs(pose.phi - truth.phi), 0.002);
    /* The map takes the old frame's pose to the new one; the history moved with it. */
    rc_pose_t mapped = rc_frame_apply(&map, before);
    ck_assert_float_eq_tol(mapped.x, pose.x, 1e-5f);
    ck_assert_float_eq_tol(mapped.phi, pose.phi, 1e-5f);
    rc_pose_t h;
    ck_assert(rc_fusion_at(&f, (uint32_t)(now * 1000.0) - 100u, &h));
    rc_pose_t want = field_at(&m, now - 0.1);
    ck_assert_double_lt(hypot(h.x - want.x, h.y - want.y), 0.005);
}
END_TEST

START_TEST(blending_jumps_and_stale)
{
    static rc_fusion_t f;
    rc_fusion_reset(&f);
    motion_t m = {0, 0, 0, 0, 0};
    double now = record(&f, &m, 100);
    rc_pose_t pose = {0, 0, 0};
    rc_frame_map_t map;
    xb_pose_params_t z = {0, 0, 0, 20};
    uint32_t ms = (uint32_t)(now * 1000.0);
    ck_assert_int_eq(rc_fusion_correct(&f, ms, &z, &pose, &map), RC_FUSE_ANCHORED);
    /* A steady 10 mm, 0.02 rad disagreement is taken in share by share, each
     * spread over the control cycles up to the next POSE (12.5 at 50 Hz);
     * no cycle moves the odometry by more than a share of the step. */
    z = (xb_pose_params_t){0.010f, 0, 0.02f, 20};
    float biggest = 0.0f;
    double clock_ms = ms;
    for (int k = 0; k < 400; k++) {
        ck_assert_int_eq(rc_fusion_correct(&f, (uint32_t)clock_ms, &z, &pose, &map), RC_FUSE_BLENDED);
        for (int c = 0; c < 12; c++) {
            float before = pose.x;
            clock_ms += 1.6;
            rc_fusion_step(&f, (uint32_t)clock_ms, &pose);
            biggest = fmaxf(biggest, fabsf(pose.x - before));
        }
    }
    ms = (uint32_t)clock_ms;
    printf("blending: odometry at %.2f mm (of 10) after 400 corrections, at most %.3f mm per cycle\n",
           (double)(pose.x * 1e3f), (double)(biggest * 1e3f));
    ck_assert_float_eq_tol(pose.x, 0.010f, 2e-4f);
    ck_assert_float_eq_tol(pose.phi, 0.02f, 0.001f);
    ck_assert_float_lt(biggest, 0.5f * 0.010f * 0.2f); /* the first share of 10 mm is 1/2 of it; spread */
    /* One second of corrections 1 m off: ignored twice, then taken (the robot was moved). */
    for (int c = 0; c < 100; c++) { /* the pending share in */
        clock_ms += 1.6;
        rc_fusion_step(&f, (uint32_t)clock_ms, &pose);
    }
    ms = (uint32_t)clock_ms;
    z = (xb_pose_params_t){1.010f, 0, 0.02f, 20};
    ck_assert_int_eq(rc_fusion_correct(&f, ms, &z, &pose, &map), RC_FUSE_IGNORED);
    ck_assert_int_eq(rc_fusion_correct(&f, ms, &z, &pose, &map), RC_FUSE_IGNORED);
    ck_assert_float_eq_tol(pose.x, 0.010f, 2e-4f);
    ck_assert_int_eq(rc_fusion_correct(&f, ms, &z, &pose, &map), RC_FUSE_ANCHORED);
    ck_assert_float_eq_tol(pose.x, 1.010f, 1e-4f);
    ck_assert_uint_eq(f.ignored, 2);
    ck_assert_uint_eq(f.anchors, 2);
    /* Older than the history (0.4 s; here 50 ms after power-up): stale. */
    static rc_fusion_t young;
    rc_fusion_reset(&young);
    double now2 = record(&young, &m, 31);
    z.age_ms = 200;
    ck_assert_int_eq(rc_fusion_correct(&young, (uint32_t)(now2 * 1000.0), &z, &pose, &map), RC_FUSE_STALE);
    ck_assert_uint_eq(young.stale, 1);
}
END_TEST

/* Through the firmware: a LOCAL_POSITION 0.5 m ahead is running when the
 * first POSE re-anchors the odometry into a frame turned by 1 rad and
 * shifted by metres; the robot still ends 0.5 m ahead of where it started
 * (the target moved with the frame), and the POSE is acknowledged. */
START_TEST(running_motion_survives_anchoring)
{
    static rc_rig_t r;
    rig_init(&r, 0x01, RIG_BODY);
    xb_msg_t m = rig_msg(XB_CMD_LOCAL_POSITION);
    m.u.pos.dx = 0.5f;
    rig_send(&r, &m, 0x01);
    rig_run(&r, 0.2f);
    ck_assert_int_eq(r.rc.level, XB_LEVEL_LOCAL_POSITION);
    rc_pose_t mid = r.rc.odom.pose; /* the rig's world is the power-up odometry frame */
    xb_msg_t p = rig_msg(XB_CMD_POSE);
    xb_pose_t field = xb_pose_compose((xb_pose_t){2.0f, -1.0f, 1.0f}, (xb_pose_t){mid.x, mid.y, mid.phi});
    p.u.pose = (xb_pose_params_t){field.x, field.y, field.phi, 0};
    p.want_ack = true;
    rig_send(&r, &p, 0x01);
    rig_cycle(&r);
    xb_msg_t ack;
    ck_assert(rig_reply(&r, &ack));
    ck_assert_int_eq(ack.code, XB_CMD_ACK);
    ck_assert_int_eq(ack.u.ack.cmd, XB_CMD_POSE);
    ck_assert_int_eq(ack.u.ack.accepted, 1);
    ck_assert_uint_eq(r.rc.fusion.anchors, 1);
    ck_assert_int_eq(r.rc.level, XB_LEVEL_LOCAL_POSITION);
    xb_msg_t poll = rig_msg(XB_CMD_STATUS_REQUEST);
    rig_drive(&r, &poll, 0x01, 1.5f);
    /* In the field frame the robot is 0.5 m ahead of (2, -1) along 1 rad. */
    float ex = 2.0f + 0.5f * cosf(1.0f), ey = -1.0f + 0.5f * sinf(1.0f);
    printf("re-anchored mid-motion: ends %.1f mm from the target in the new frame\n",
           (double)(1e3f * hypotf(r.rc.odom.pose.x - ex, r.rc.odom.pose.y - ey)));
    ck_assert_float_lt(hypotf(r.rc.odom.pose.x - ex, r.rc.odom.pose.y - ey), 0.006f);
    ck_assert_float_eq_tol(r.rc.odom.pose.phi, 1.0f, 0.02f);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("rc_fusion");
    TCase *tc = tcase_create("fusion");
    tcase_add_test(tc, history_interpolates);
    tcase_add_test(tc, anchoring_compensates_the_latency);
    tcase_add_test(tc, blending_jumps_and_stale);
    tcase_add_test(tc, running_motion_survives_anchoring);
    suite_add_tcase(s, tc);
    return rig_run_suite(s);
}
