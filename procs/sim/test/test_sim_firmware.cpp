/* Firmware in the loop: the RoboCon code on the host HAL drives the robot
 * model through radio packets.
 *  - wheel-speed level (no dynamics controller), a step to 2 m/s diagonal:
 *    the wheel PI saturates and the wheels slip beyond the adhesion limit;
 *  - body-velocity level (the dynamics controller of §3.5.5), same command:
 *    the robot keeps the commanded direction within 2 degrees. */
#include <cmath>

#include "sim_test_util.h"
#include "radio_util.h"

extern "C" {
#include "xb_kinematics.h"
}

using namespace sim;

// Commanded direction in the robot frame and speed of the step.
static const double kDir = 30 * M_PI / 180, kSpeed = 2.0;

struct StepResult {
    double max_slip, worst_dir_deg, speed_end, heading_drift_deg;
};

// Runs 1.2 s, resending the command every 20 ms (the radio cycle).
template <typename Send>
static StepResult run_step(Send send)
{
    World w(WorldParams(), field_2008());
    const int i = w.add_robot(0, 4, lukas_params(), Drive::FIRMWARE, -1.5, 0, 0);
    SimRobot &r = w.robot(i);
    StepResult res = {0, 0, 0, 0};
    for (int64_t t = 0; t < 1200000; t += 20000) {
        send(w);
        for (int64_t k = t; k < t + 20000; k += w.params().step_us) {
            w.step();
            res.max_slip = std::fmax(res.max_slip, r.state.slip.cwiseAbs().maxCoeff());
            const Vec3 v = robot_velocity(r.model, r.state);
            if (v.head<2>().norm() > 0.2) {
                const double err = std::remainder(std::atan2(v(1), v(0)) - kDir, 2 * M_PI);
                res.worst_dir_deg = std::fmax(res.worst_dir_deg, std::fabs(err) * 180 / M_PI);
            }
        }
    }
    res.speed_end = robot_velocity(r.model, r.state).head<2>().norm();
    res.heading_drift_deg = r.state.phi * 180 / M_PI;
    return res;
}

START_TEST(wheel_speed_step_slips)
{
    const xb_robot_params_t p = lukas_params();
    const xb_wheel_geom_t g = {p.wheel_a, p.wheel_b, p.wheel_radius};
    xb_vec3 robot = {kSpeed * std::cos(kDir), kSpeed * std::sin(kDir), 0}, thesis, w;
    xb_kin_from_robot(robot, thesis);
    xb_kin_local_to_wheels(&g, thesis, w);
    const Vec3 wheels(w[0], w[1], w[2]);
    const StepResult r = run_step([&](World &wd) { send_wheel_speeds(wd, 0, 4, wheels); });
    printf("wheel-speed level, 2 m/s step at 30 deg: max slip %.2f, direction error up to %.1f deg, "
           "heading drift %.1f deg, %.2f m/s at 1.2 s\n",
           r.max_slip, r.worst_dir_deg, r.heading_drift_deg, r.speed_end);
    ck_assert_double_gt(r.max_slip, p.adhesion.slip_at_max);
}
END_TEST

START_TEST(body_velocity_keeps_direction)
{
    const StepResult r = run_step(
        [](World &wd) { send_body_velocity(wd, 0, 4, kSpeed * std::cos(kDir), kSpeed * std::sin(kDir), 0); });
    printf("body-velocity level, same step: max slip %.2f, direction error up to %.2f deg, heading drift %.2f deg, "
           "%.2f m/s at 1.2 s\n",
           r.max_slip, r.worst_dir_deg, r.heading_drift_deg, r.speed_end);
    ck_assert_double_lt(r.worst_dir_deg, 2.0);
    ck_assert_double_gt(r.speed_end, 0.5 * kSpeed);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("sim_firmware");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, wheel_speed_step_slips);
    tcase_add_test(tc, body_velocity_keeps_direction);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
