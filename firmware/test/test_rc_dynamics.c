/* Dynamics controller (§3.5.5): inverse model against the forward model,
 * the common scaling for over-limit accelerations (direction kept within
 * 1 degree, adhesion limit mu f_Z respected, limit reached), slip (eq. 3.30),
 * and the slip-weighted velocity estimator. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rc_test_rig.h"
#include "xb_kinematics.h"

static rc_params_t P;
static void setup(void) { rc_params_default(&P); }

START_TEST(inverse_matches_forward)
{
    float acc[3] = {0.7f, -1.3f, 4.0f}, v[3] = {0.0f, 0.0f, 0.0f}, f[3], back[3];
    rc_dyn_inverse(&P, acc, v, f);
    rc_dyn_forward(&P, f, back);
    for (int i = 0; i < 3; i++)
        ck_assert_float_eq_tol(back[i], acc[i], 1e-4f);
    /* Rotating frame: holding a constant local velocity while turning needs
     * the centripetal force M omega v, across the motion. */
    float hold[3] = {0.0f, 0.0f, 0.0f}, turning[3] = {0.0f, 1.0f, 0.5f};
    rc_dyn_inverse(&P, hold, turning, f);
    ck_assert_float_eq_tol(f[2], -P.mass * 0.5f * 1.0f, 1e-4f);
    ck_assert_float_eq_tol(f[0] + f[1], 0.0f, 1e-4f);
}
END_TEST

START_TEST(feasible_acceleration_unscaled)
{
    float acc[3] = {0.0f, 2.0f, 0.0f}, v[3] = {0.0f, 0.0f, 0.0f}, vr[3] = {0.0f, 0.0f, 0.0f}, f[3];
    rc_dyn_inverse(&P, acc, v, f);
    ck_assert_float_eq(rc_dyn_limit(&P, f, vr, 14.8f), 1.0f);
}
END_TEST

static float angle_deg(float y, float x) { return atan2f(y, x) * 57.2957795f; }

START_TEST(over_limit_keeps_direction)
{
    float v[3] = {0.0f, 0.0f, 0.0f}, vr[3] = {0.0f, 0.0f, 0.0f};
    float worst_dir = 0.0f, min_lambda = 1.0f;
    for (int k = 0; k < 24; k++) {
        float th = (float)k * 0.261799388f; /* 15 degree steps */
        /* 15 m/s^2 (beyond every wheel's adhesion) plus a rotation component. */
        float acc[3] = {15.0f * cosf(th), 15.0f * sinf(th), 20.0f}, f[3], fz[3];
        rc_dyn_inverse(&P, acc, v, f);
        float lambda = rc_dyn_limit(&P, f, vr, 14.8f);
        ck_assert_float_lt(lambda, 1.0f);
        ck_assert_float_gt(lambda, 0.0f);
        min_lambda = fminf(min_lambda, lambda);
        for (int i = 0; i < 3; i++)
            f[i] *= lambda;
        /* Resultant force (thesis frame: F_x = f3, F_y = f1 + f2) and rotation ratio. */
        float got[3];
        rc_dyn_forward(&P, f, got);
        float d = fabsf(remainderf(angle_deg(got[1], got[0]) - angle_deg(acc[1], acc[0]), 360.0f));
        worst_dir = fmaxf(worst_dir, d);
        ck_assert_float_le(d, 1.0f);
        ck_assert_float_eq_tol(got[2] / acc[2], lambda, 1e-3f);
        /* Adhesion: every wheel within mu f_Z, and one of them at the limit
         * (braking hard backwards, that is wheel 3 lifting: f_Z3 = f_3 = 0). */
        rc_dyn_normal(&P, f, fz);
        float slack = -1e9f;
        for (int i = 0; i < 3; i++) {
            ck_assert_float_ge(fz[i], -1e-4f);
            ck_assert_float_le(fabsf(f[i]), P.mu * fz[i] + 1e-4f);
            slack = fmaxf(slack, fabsf(f[i]) - P.mu * fz[i]);
        }
        ck_assert_float_gt(slack, -1e-3f);
    }
    printf("over-limit: worst direction error %.2e deg, lambda down to %.3f\n", (double)worst_dir, (double)min_lambda);
}
END_TEST

START_TEST(motor_limit_at_speed)
{
    /* Frontal at 3.8 m/s: the back-EMF leaves voltage for < 1 N more per wheel. */
    float acc[3] = {0.0f, 3.0f, 0.0f}, v[3] = {0.0f, 3.8f, 0.0f}, vr[3] = {3.8f, 3.8f, 0.0f}, f[3], u[3];
    float dv[3] = {0.0f, 0.0f, 0.0f};
    rc_dyn_inverse(&P, acc, v, f);
    float lambda = rc_dyn_limit(&P, f, vr, 14.8f);
    ck_assert_float_lt(lambda, 1.0f);
    for (int i = 0; i < 3; i++)
        f[i] *= lambda;
    rc_dyn_voltages(&P, f, vr, dv, u);
    ck_assert_float_le(fmaxf(fabsf(u[0]), fabsf(u[1])), 14.8f + 1e-3f);
    ck_assert_float_gt(fmaxf(fabsf(u[0]), fabsf(u[1])), 14.8f - 1e-2f);
}
END_TEST

START_TEST(slip_definition)
{
    ck_assert_float_eq_tol(rc_slip(1.0f, 0.8f), 0.2f, 1e-6f);   /* drive slip */
    ck_assert_float_eq_tol(rc_slip(0.8f, 1.0f), -0.2f, 1e-6f);  /* brake slip */
    ck_assert_float_eq_tol(rc_slip(0.5f, 0.0f), 1.0f, 1e-6f);   /* spinning in place */
    ck_assert_float_eq(rc_slip(0.0f, 0.0f), 0.0f);
}
END_TEST

START_TEST(estimator_distrusts_spinning_wheels)
{
    rc_dyn_t d;
    float rest[3] = {0.0f, 0.0f, 0.0f}, spin[3] = {40.0f, 40.0f, 0.0f}, ref[3] = {0.0f, 0.0f, 0.0f}, u[3];
    rc_dyn_reset(&d, rest, &P);
    /* The wheels suddenly read 1.28 m/s although no force was applied: slip ~1. */
    rc_dyn_step(&d, &P, ref, spin, 14.8f, u);
    ck_assert_float_gt(d.slip[0], 0.9f);
    ck_assert_float_lt(d.v_est[1], 0.05f * 1.28f);
    /* Rolling (estimate agrees with the wheels): the odometry weight is high. */
    rc_dyn_reset(&d, spin, &P);
    ck_assert_float_eq_tol(d.v_est[1], 1.28f, 1e-3f);
    ck_assert_float_lt(fabsf(d.slip[0]), 0.01f);
}
END_TEST

START_TEST(expected_slip_inverts_mu)
{
    /* mu(s) = mu_peak t (2 - t), t = s / slip_peak: odd, 0 without force,
     * the peak slip at the adhesion limit and beyond. */
    const float fz = 5.0f, lim = P.mu_peak * fz;
    ck_assert_float_eq(rc_dyn_expected_slip(&P, 0.0f, fz), 0.0f);
    ck_assert_float_eq_tol(rc_dyn_expected_slip(&P, lim, fz), P.slip_peak, 1e-6f);
    ck_assert_float_eq_tol(rc_dyn_expected_slip(&P, 2.0f * lim, fz), P.slip_peak, 1e-6f);
    ck_assert_float_eq_tol(rc_dyn_expected_slip(&P, -lim, fz), -P.slip_peak, 1e-6f);
    ck_assert_float_eq_tol(rc_dyn_expected_slip(&P, 0.75f * lim, fz), 0.5f * P.slip_peak, 1e-6f);
    ck_assert_float_eq_tol(rc_dyn_expected_slip(&P, 1.0f, 0.0f), P.slip_peak, 1e-6f); /* lifted wheel */
}
END_TEST

START_TEST(estimator_subtracts_expected_slip)
{
    /* Accelerating forward (thesis y) under 2 N on wheels 1 and 2, whose
     * rims turn faster than the ground by the slip those forces imply: the
     * estimate follows the ground speed, plain odometry over-reads it. */
    rc_dyn_t d;
    const float f[3] = {2.0f, 2.0f, 0.0f};
    float ground[3] = {0.0f, 0.5f, 0.0f}, w[3], fz[3], acc[3], odo[3];
    xb_wheel_geom_t g = {P.a, P.b, P.wheel_r};
    rc_dyn_forward(&P, f, acc);
    rc_dyn_normal(&P, f, fz);
    const float s = rc_dyn_expected_slip(&P, f[0], fz[0]);
    xb_kin_local_to_wheels(&g, ground, w);
    rc_dyn_reset(&d, w, &P);
    memcpy(d.force, f, sizeof f);
    for (int k = 0; k < 300; k++) { /* 0.48 s, 0.5 -> 1.8 m/s */
        for (int i = 0; i < 3; i++)
            ground[i] += acc[i] * P.dt;
        xb_kin_local_to_wheels(&g, ground, w);
        for (int i = 0; i < 2; i++)
            w[i] /= 1.0f - s; /* drive slip, eq. 3.30 */
        rc_dyn_estimate(&d, &P, w);
    }
    xb_kin_wheels_to_local(&g, w, odo);
    printf("estimator: slip %.3f, ground %.3f m/s, estimate %.3f, odometry %.3f\n", (double)s, (double)ground[1],
           (double)d.v_est[1], (double)odo[1]);
    ck_assert_float_gt(s, 0.02f);
    ck_assert_float_eq_tol(d.v_est[1], ground[1], 0.003f);
    ck_assert_float_eq_tol(d.v_est[0], 0.0f, 1e-3f);
    ck_assert_float_eq_tol(d.v_est[2], 0.0f, 1e-3f);
    ck_assert_float_gt(odo[1] - ground[1], 0.9f * s * ground[1]);
}
END_TEST

START_TEST(closed_loop_keeps_direction)
{
    /* A 2 m/s step at 80 degrees from rest: the lateral share is beyond what
     * wheel 3 transmits, so the forces are scaled down and the robot
     * accelerates more slowly than asked, but along the commanded direction. */
    static rc_rig_t r;
    rig_init(&r, 0x09, RIG_BODY);
    xb_msg_t m = rig_msg(XB_CMD_BODY_VELOCITY);
    const float want = 80.0f / 57.2958f, speed = 2.0f;
    m.u.vel.vx = speed * cosf(want);
    m.u.vel.vy = speed * sinf(want);
    float worst = 0.0f, min_lambda = 1.0f;
    for (int k = 0; k < 60; k++) {
        rig_drive(&r, &m, 0x09, 0.02f);
        const float *v = r.rc.odom.vel;
        min_lambda = fminf(min_lambda, fminf(r.rc.dyn.lambda, r.rc.dyn.ramp_lambda));
        /* Above 0.2 m/s, as in test_sim_firmware: below, one encoder count
         * per cycle (7 mm/s of rim speed) is degrees of direction. */
        if (hypotf(v[0], v[1]) > 0.2f)
            worst = fmaxf(worst, fabsf(atan2f(v[1], v[0]) - want) * 57.2958f);
    }
    printf("closed loop, 2 m/s at 80 deg: velocity direction within %.2f deg of the command, lambda down to %.2f\n",
           (double)worst, (double)min_lambda);
    ck_assert_float_lt(min_lambda, 0.9f);
    /* The forces keep it exactly (over_limit_keeps_direction); the rig's plant
     * differs from the controller's model (rotor inertia per axis, Coulomb
     * fade), which the feedback on the ramped set-point corrects. */
    ck_assert_float_lt(worst, 1.0f);
    ck_assert_float_eq_tol(r.rc.odom.vel[0], m.u.vel.vx, 0.03f);
    ck_assert_float_eq_tol(r.rc.odom.vel[1], m.u.vel.vy, 0.03f);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("rc_dynamics");
    TCase *tc = tcase_create("dynamics");
    tcase_add_checked_fixture(tc, setup, NULL);
    tcase_add_test(tc, inverse_matches_forward);
    tcase_add_test(tc, feasible_acceleration_unscaled);
    tcase_add_test(tc, over_limit_keeps_direction);
    tcase_add_test(tc, motor_limit_at_speed);
    tcase_add_test(tc, slip_definition);
    tcase_add_test(tc, estimator_distrusts_spinning_wheels);
    tcase_add_test(tc, expected_slip_inverts_mu);
    tcase_add_test(tc, estimator_subtracts_expected_slip);
    tcase_add_test(tc, closed_loop_keeps_direction);
    suite_add_tcase(s, tc);
    return rig_run_suite(s);
}
