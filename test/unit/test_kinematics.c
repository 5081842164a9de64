/* Kinematics of §3.3.1 and the geometry helpers. */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "xb_geom.h"
#include "xb_kinematics.h"
#include "xb_check.h"

static uint32_t rng = 7;
static double urand(double lo, double hi)
{
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    return lo + (hi - lo) * (double)rng / 4294967296.0;
}

static xb_wheel_geom_t random_geom(void)
{
    return (xb_wheel_geom_t){urand(0.03, 0.12), urand(-0.1, 0.12), urand(0.01, 0.05)};
}

static void assert_identity(xb_mat3 m, double tol)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            ck_assert_double_eq_tol(m[i][j], i == j ? 1.0 : 0.0, tol);
}

START_TEST(inverses_are_inverses)
{
    for (int k = 0; k < 1000; k++) {
        xb_wheel_geom_t g = random_geom();
        double phi = urand(-10, 10);
        xb_mat3 c, ci, d, di, p;
        xb_kin_C(&g, c);
        xb_kin_C_inv(&g, ci);
        xb_mat3_mul(c, ci, p);
        assert_identity(p, 1e-12);
        xb_mat3_mul(ci, c, p);
        assert_identity(p, 1e-12);
        xb_kin_D(&g, phi, d);
        xb_kin_D_inv(&g, phi, di);
        xb_mat3_mul(d, di, p);
        assert_identity(p, 1e-12);
        xb_mat3_mul(di, d, p);
        assert_identity(p, 1e-12);
    }
}
END_TEST

/* D = R C and Ddot is its time derivative (central difference). */
START_TEST(d_is_rc_and_ddot_is_derivative)
{
    for (int k = 0; k < 200; k++) {
        xb_wheel_geom_t g = random_geom();
        double phi = urand(-4, 4), w = urand(-6, 6), h = 1e-6;
        xb_mat3 c, r = {{cos(phi), -sin(phi), 0}, {sin(phi), cos(phi), 0}, {0, 0, 1}}, rc, d, dp, dm, dd, di_dot;
        xb_kin_C(&g, c);
        xb_mat3_mul(r, c, rc);
        xb_kin_D(&g, phi, d);
        xb_kin_D(&g, phi + w * h, dp);
        xb_kin_D(&g, phi - w * h, dm);
        xb_kin_D_dot(&g, phi, w, dd);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                ck_assert_double_eq_tol(d[i][j], rc[i][j], 1e-12);
                ck_assert_double_eq_tol(dd[i][j], (dp[i][j] - dm[i][j]) / (2 * h), 1e-5);
            }
        /* d/dt(D^-1) likewise */
        xb_mat3 dip, dim;
        xb_kin_D_inv(&g, phi + w * h, dip);
        xb_kin_D_inv(&g, phi - w * h, dim);
        xb_kin_D_inv_dot(phi, w, di_dot);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                ck_assert_double_eq_tol(di_dot[i][j], (dip[i][j] - dim[i][j]) / (2 * h), 1e-5);
    }
}
END_TEST

START_TEST(cog_correction_reduces_to_c)
{
    xb_wheel_geom_t g = {0.065, 0.07, 0.032};
    xb_mat3 c, ct;
    xb_kin_C(&g, c);
    xb_kin_C_cog(&g, 0, 0, ct);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            ck_assert_double_eq_tol(ct[i][j], c[i][j], 1e-12);
    /* With an offset the frontal row still averages wheels 1 and 2. */
    xb_kin_C_cog(&g, 0.01, -0.02, ct);
    ck_assert_double_eq_tol(ct[1][0], 0.5, 1e-12);
    ck_assert_double_eq_tol(ct[1][1], 0.5, 1e-12);
    ck_assert_double_eq_tol(ct[2][0], (g.a + 0.01) / (2 * (g.a * g.a - 0.0001)), 1e-12);
}
END_TEST

/* Eq. 3.15 against RK4 integration of eq. 3.7 over one revolution. */
START_TEST(constant_wheel_speeds_give_the_circle)
{
    int circles = 0;
    for (int k = 0; k < 20; k++) {
        xb_wheel_geom_t g = {0.065, 0.07, 0.032};
        xb_vec3 w = {urand(-40, 40), urand(-40, 40), urand(-40, 40)}, local;
        xb_kin_wheels_to_local(&g, w, local);
        if (fabs(local[2]) < 0.5)
            continue;
        double T = 2 * M_PI / fabs(local[2]);
        int steps = 20000;
        double h = T / steps, X[3] = {0, 0, 0}, max_err = 0;
        xb_vec3 rw = {g.r * w[0], g.r * w[1], g.r * w[2]};
        for (int s = 1; s <= steps; s++) {
            double k1[3], k2[3], k3[3], k4[3], tmp[3];
            xb_mat3 d;
            /* eq. 3.7 depends on the state only through phi */
            xb_kin_D(&g, X[2], d), xb_mat3_apply(d, rw, k1);
            xb_kin_D(&g, X[2] + h / 2 * k1[2], d), xb_mat3_apply(d, rw, k2);
            xb_kin_D(&g, X[2] + h / 2 * k2[2], d), xb_mat3_apply(d, rw, k3);
            xb_kin_D(&g, X[2] + h * k3[2], d), xb_mat3_apply(d, rw, k4);
            for (int i = 0; i < 3; i++)
                X[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
            xb_kin_circle(local, s * h, tmp);
            double e = hypot(X[0] - tmp[0], X[1] - tmp[1]);
            if (e > max_err)
                max_err = e;
        }
        ck_assert_msg(max_err < 1e-4, "circle deviates %.3g m", max_err);
        /* one revolution closes the circle */
        ck_assert_double_eq_tol(hypot(X[0], X[1]), 0.0, 1e-4);
        circles++;
    }
    ck_assert_int_ge(circles, 10);
}
END_TEST

START_TEST(robot_frame_conversion)
{
    /* Forward in the robot frame is the thesis E_y (frontal) axis; left is -E_x. */
    xb_vec3 fwd = {1, 0, 0.5}, left = {0, 1, 0}, t, back;
    xb_kin_from_robot(fwd, t);
    ck_assert_double_eq(t[0], 0);
    ck_assert_double_eq(t[1], 1);
    ck_assert_double_eq(t[2], 0.5);
    xb_kin_from_robot(left, t);
    ck_assert_double_eq(t[0], -1);
    xb_kin_to_robot(t, back);
    ck_assert_double_eq(back[1], 1);
    /* Driving forward turns wheels 1 and 2 equally and leaves wheel 3 still. */
    xb_wheel_geom_t g = {0.065, 0.07, 0.032};
    xb_vec3 w;
    xb_kin_from_robot((xb_vec3){2.0, 0, 0}, t);
    xb_kin_local_to_wheels(&g, t, w);
    ck_assert_double_eq_tol(w[0], 2.0 / 0.032, 1e-9);
    ck_assert_double_eq_tol(w[1], 2.0 / 0.032, 1e-9);
    ck_assert_double_eq_tol(w[2], 0.0, 1e-12);
}
END_TEST

START_TEST(angles_and_poses)
{
    ck_assert_double_eq_tol(xb_wrap_angle(3 * M_PI), M_PI, 1e-12);
    ck_assert_double_eq_tol(xb_wrap_angle(-M_PI), M_PI, 1e-12);
    ck_assert_double_eq_tol(xb_wrap_angle(-3 * M_PI / 2), M_PI / 2, 1e-12);
    ck_assert_double_eq_tol(xb_angle_diff(-3.0, 3.0), 2 * M_PI - 6.0, 1e-12);
    for (int k = 0; k < 1000; k++) {
        xb_pose_t a = {urand(-3, 3), urand(-2, 2), urand(-7, 7)}, b = {urand(-3, 3), urand(-2, 2), urand(-7, 7)};
        xb_pose_t r = xb_pose_relative(a, b), back = xb_pose_compose(a, r);
        ck_assert_double_eq_tol(back.x, b.x, 1e-12);
        ck_assert_double_eq_tol(back.y, b.y, 1e-12);
        ck_assert_double_eq_tol(xb_angle_diff(back.phi, b.phi), 0, 1e-12);
        xb_vec2_t p = {urand(-1, 1), urand(-1, 1)}, q = xb_to_local(a, xb_to_global(a, p));
        ck_assert_double_eq_tol(q.x, p.x, 1e-12);
        ck_assert_double_eq_tol(q.y, p.y, 1e-12);
    }
    xb_vec2_t ahead = xb_to_global((xb_pose_t){1, 1, M_PI / 2}, (xb_vec2_t){0.5, 0});
    ck_assert_double_eq_tol(ahead.x, 1.0, 1e-12);
    ck_assert_double_eq_tol(ahead.y, 1.5, 1e-12);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("kinematics");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, inverses_are_inverses);
    tcase_add_test(tc, d_is_rc_and_ddot_is_derivative);
    tcase_add_test(tc, cog_correction_reduces_to_c);
    tcase_add_test(tc, constant_wheel_speeds_give_the_circle);
    tcase_add_test(tc, robot_frame_conversion);
    tcase_add_test(tc, angles_and_poses);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
