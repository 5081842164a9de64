/* Dynamic model of §3.4.3 with the LUKAS parameters: load transfer equals the
 * closed form of eq. 3.32/3.33, the design targets of §3.1 (> 2 m/s and
 * > 4 m/s^2 along the frontal axis at full voltage) are met, lateral and
 * rotational limits are reported, and a voltage step beyond the adhesion
 * limit makes the wheels slip. */
#include <cmath>

#include "robot.h"
#include "sim_test_util.h"

using namespace sim;

static const double kDt = 0.001;

START_TEST(load_transfer_is_eq_3_32)
{
    xb_robot_params_t p = lukas_params();
    p.cog_x = 0.004;  // exercise both offsets
    p.cog_y = -0.012;
    const RobotModel m = make_robot_model(p);
    const double a = p.wheel_a, b = p.wheel_b, sX = p.cog_x, sY = p.cog_y, sZ = p.cog_height;
    const double Mg = p.mass * 9.81;
    Mat3 F;
    F << -a, -a, -b, -a, -a, b, 2 * a, 2 * a, 0;
    F *= sZ / (2 * a * b);
    const Vec3 G = Mg / (2 * a * b) * Vec3(a * b + b * sX + a * sY, a * b - b * sX + a * sY, -2 * a * sY);
    ck_assert_double_lt((m.F - F).cwiseAbs().maxCoeff(), 1e-12);
    ck_assert_double_lt((m.G - G).cwiseAbs().maxCoeff(), 1e-12);
    // eq. 3.33: lever arms of the torque about S
    const Vec3 arm(a - sX, -a - sX, b + sY);
    ck_assert_double_lt((m.arm - arm).cwiseAbs().maxCoeff(), 1e-12);
    // eq. 3.35 keeps f_r = mu f_Z
    Vec3 f, z;
    wheel_forces(m, Vec3(0.5, 0.4, -0.3), &f, &z);
    ck_assert_double_lt((f - Vec3(0.5, 0.4, -0.3).cwiseProduct(z)).cwiseAbs().maxCoeff(), 1e-12);
    ck_assert_double_eq_tol(z.sum(), Mg, 1e-9);
}
END_TEST

struct Run {
    double v_max, a_max, omega_max, alpha_max, slip_max;
};

// Constant voltages for t seconds from rest; a_max is the largest speed gain
// over 20 ms windows.
static Run run_voltage(const RobotModel &m, const Vec3 &u, double t)
{
    RobotState s;
    robot_place(m, s, 0, 0, 0);
    Run r = {0, 0, 0, 0, 0};
    const int n = (int)std::lround(t / kDt), win = 20;
    std::vector<Vec3> vel(n + 1);
    vel[0] = Vec3::Zero();
    for (int k = 1; k <= n; k++) {
        step_dynamic(m, s, u, kDt);
        const Vec3 v = robot_velocity(m, s);
        // speed along the robot's heading, or across it for the lateral run
        vel[k] = v;
        r.v_max = std::fmax(r.v_max, v.head<2>().norm());
        r.omega_max = std::fmax(r.omega_max, std::fabs(v(2)));
        r.slip_max = std::fmax(r.slip_max, s.slip.cwiseAbs().maxCoeff());
        if (k >= win) {
            r.a_max = std::fmax(r.a_max, (vel[k].head<2>() - vel[k - win].head<2>()).norm() / (win * kDt));
            r.alpha_max = std::fmax(r.alpha_max, std::fabs(vel[k](2) - vel[k - win](2)) / (win * kDt));
        }
    }
    return r;
}

START_TEST(frontal_design_targets)
{
    const RobotModel m = make_robot_model(lukas_params());
    const double U = m.p.battery_voltage;
    const Run fr = run_voltage(m, Vec3(U, U, 0), 3.0);
    printf("frontal, full voltage: %.2f m/s, peak %.2f m/s^2, max slip %.2f\n", fr.v_max, fr.a_max, fr.slip_max);
    ck_assert_double_gt(fr.v_max, 2.0);
    ck_assert_double_gt(fr.a_max, 4.0);
    ck_assert_double_lt(fr.omega_max, 1e-6);  // symmetric drive: no turn

    const Run rot = run_voltage(m, Vec3(U, -U, 0), 3.0);
    printf("rotation, +U/-U: %.1f rad/s, peak %.1f rad/s^2\n", rot.omega_max, rot.alpha_max);
    ck_assert_double_gt(rot.omega_max, 10.0);

    // Lateral: only wheel 3 drives across, on its share of the weight; no
    // load moves onto it when it pushes (row 3 of F has no f_r3 term).
    const double f_z3 = m.G(2);
    const double a_lat = m.p.adhesion.mu_max * f_z3 / m.p.mass;
    const WheelCoeffs &w = m.wheel[2];
    const double v_lat = (w.K_U * U - w.f_C) / w.K_Omega;
    printf("lateral limits: adhesion %.2f m/s^2 (wheel 3 carries %.0f %% of the weight), no-load %.2f m/s\n",
           a_lat, 100 * f_z3 / m.G.sum(), v_lat);
    ck_assert_double_lt(a_lat, fr.a_max);  // Tab. 3.2 A: asymmetric acceleration
}
END_TEST

START_TEST(voltage_step_slips)
{
    const RobotModel m = make_robot_model(lukas_params());
    // A quarter of the battery is already far beyond what adhesion transmits.
    const Run r = run_voltage(m, Vec3(4, 4, 0), 0.3);
    printf("voltage step 4 V: max slip %.2f (adhesion limit at %.2f)\n", r.slip_max, m.p.adhesion.slip_at_max);
    ck_assert_double_gt(r.slip_max, m.p.adhesion.slip_at_max);
    // A gentle ramp stays inside the adhesion limit.
    RobotState s;
    robot_place(m, s, 0, 0, 0);
    double gentle = 0;
    for (int k = 0; k < 1000; k++) {
        step_dynamic(m, s, Vec3(1, 1, 0) * (k * 1e-3), kDt);
        gentle = std::fmax(gentle, s.slip.head<2>().cwiseAbs().maxCoeff());
    }
    printf("voltage ramp 1 V/s: max slip %.3f\n", gentle);
    ck_assert_double_lt(gentle, m.p.adhesion.slip_at_max);
}
END_TEST

START_TEST(coasting_robot_stops)
{
    const RobotModel m = make_robot_model(lukas_params());
    RobotState s;
    robot_place(m, s, 0, 0, 0);
    s.cog_vel = Vec2(1.0, 0.5);
    s.v_r = ground_speeds(m, s);
    for (int k = 0; k < 5000; k++)
        step_dynamic(m, s, Vec3::Zero(), kDt);
    ck_assert_double_lt(robot_velocity(m, s).norm(), 1e-3);
    ck_assert(std::isfinite(s.cog_pos.x()) && std::isfinite(s.phi));
}
END_TEST

int main(void)
{
    Suite *s = suite_create("sim_dynamics");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, load_transfer_is_eq_3_32);
    tcase_add_test(tc, frontal_design_targets);
    tcase_add_test(tc, voltage_step_slips);
    tcase_add_test(tc, coasting_robot_stops);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
