/* Local position control (§3.5.5): the square-root characteristic, and the
 * robot reaching a relative pose through robocon_step (BUSY until there). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rc_test_rig.h"

START_TEST(square_root_characteristic)
{
    /* k sqrt(d) above the linear band, continuous at its edge, linear below. */
    ck_assert_float_eq_tol(rc_sqrt_characteristic(0.25f, 2.0f, 0.005f), 1.0f, 1e-6f);
    ck_assert_float_eq_tol(rc_sqrt_characteristic(1.0f, 2.0f, 0.005f), 2.0f, 1e-6f);
    float edge = 2.0f * sqrtf(0.005f);
    ck_assert_float_eq_tol(rc_sqrt_characteristic(0.005f, 2.0f, 0.005f), edge, 1e-6f);
    ck_assert_float_eq_tol(rc_sqrt_characteristic(0.0025f, 2.0f, 0.005f), edge / 2.0f, 1e-6f);
    ck_assert_float_eq(rc_sqrt_characteristic(0.0f, 2.0f, 0.005f), 0.0f);
    /* Speed command points at the target and respects max_speed. */
    rc_params_t p;
    rc_params_default(&p);
    rc_position_t c;
    rc_position_hold(&c, (rc_pose_t){3.0f, 4.0f, 0.0f});
    float body[3];
    rc_position_step(&c, &p, (rc_pose_t){0.0f, 0.0f, 0.0f}, body);
    ck_assert_float_eq_tol(hypotf(body[0], body[1]), p.max_speed, 1e-5f);
    ck_assert_float_eq_tol(atan2f(body[1], body[0]), atan2f(4.0f, 3.0f), 1e-5f);
    /* Seen from a robot turned by 90 degrees the same target lies to its right. */
    rc_position_step(&c, &p, (rc_pose_t){0.0f, 0.0f, 1.5707963f}, body);
    ck_assert_float_eq_tol(atan2f(body[1], body[0]), atan2f(4.0f, 3.0f) - 1.5707963f, 1e-4f);
}
END_TEST

START_TEST(robot_reaches_relative_pose)
{
    static rc_rig_t r;
    rig_init(&r, 0x07, RIG_BODY);
    xb_msg_t m = rig_msg(XB_CMD_LOCAL_POSITION);
    m.u.pos.dx = 0.6f;
    m.u.pos.dy = -0.3f;
    m.u.pos.dphi = 1.0f;
    rig_send(&r, &m, 0x07);
    rig_cycle(&r);
    xb_status_basic_t s;
    robocon_get_status(&r.rc, &s);
    ck_assert_int_eq(s.level, XB_LEVEL_LOCAL_POSITION);
    ck_assert_int_ne(s.flags & XB_STATUS_BUSY, 0);
    xb_msg_t poll = rig_msg(XB_CMD_STATUS_REQUEST);
    float t_done = -1.0f, peak = 0.0f;
    for (int k = 0; k < 150 && t_done < 0.0f; k++) { /* up to 3 s */
        rig_drive(&r, &poll, 0x07, 0.02f);
        peak = fmaxf(peak, hypotf(r.rc.odom.vel[0], r.rc.odom.vel[1]));
        robocon_get_status(&r.rc, &s);
        if (!(s.flags & XB_STATUS_BUSY))
            t_done = 0.02f * (float)(k + 1);
    }
    printf("local position: reached after %.2f s, peak speed %.2f m/s\n", (double)t_done, (double)peak);
    ck_assert_float_gt(t_done, 0.0f);
    ck_assert_float_lt(t_done, 2.0f);
    ck_assert_float_le(peak, r.rc.prm.max_speed * 1.05f);
    rig_drive(&r, &poll, 0x07, 0.3f);
    ck_assert_float_eq_tol(r.rc.odom.pose.x, 0.6f, 0.005f);
    ck_assert_float_eq_tol(r.rc.odom.pose.y, -0.3f, 0.005f);
    ck_assert_float_eq_tol(r.rc.odom.pose.phi, 1.0f, 0.0175f);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("rc_position");
    TCase *tc = tcase_create("position");
    tcase_add_test(tc, square_root_characteristic);
    tcase_add_test(tc, robot_reaches_relative_pose);
    suite_add_tcase(s, tc);
    return rig_run_suite(s);
}
