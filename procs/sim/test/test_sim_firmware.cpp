/* Firmware in the loop: the RoboCon code on the host HAL drives the robot
 * model through radio packets.
 *  - wheel-speed level (no dynamics controller), a step to 2 m/s at 80 deg:
 *    the wheel PI saturates and the wheels slip beyond the adhesion limit;
 *  - body-velocity level (the dynamics controller of §3.5.5): the robot
 *    keeps the commanded direction within 2 degrees, both for a step within
 *    adhesion (30 deg) and for the same step as above, where the controller
 *    must scale its forces down to the adhesion limit;
 *  - one LISSAJOUS command (Abb. 3.26: circle of 1 m diameter, constant
 *    heading) while the master only polls the status: the robot drives the
 *    circle, the RMS distance from it is printed and bounded, and the
 *    status replies decode;
 *  - AUX "kick now" at 1.2 m/s with the ball at the plate: the firmware's
 *    pulse gives the ball the commanded speed. */
#include <cmath>

#include "sim_test_util.h"
#include "radio_util.h"

extern "C" {
#include "xb_kinematics.h"
}

using namespace sim;

// Steps to kSpeed in the robot frame.  At 30 deg the 4 m/s^2 the controller
// asks for are within adhesion; at 80 deg the lateral share (3.9 m/s^2) is
// beyond what wheel 3 transmits (2.5 m/s^2, test_sim_dynamics).
static const double kWithin = 30 * M_PI / 180, kBeyond = 80 * M_PI / 180, kSpeed = 2.0;

struct StepResult {
    double max_slip, worst_dir_deg, speed_end, heading_drift_deg;
    double min_lambda;  // the dynamics controller's force scaling, 1 = unlimited
};

// Runs 1.2 s, resending the command every 20 ms (the radio cycle).
template <typename Send>
static StepResult run_step(double dir, Send send)
{
    World w(WorldParams(), field_2008());
    const int i = w.add_robot(0, 4, lukas_params(), Drive::FIRMWARE, -1.5, 0, 0);
    SimRobot &r = w.robot(i);
    StepResult res = {0, 0, 0, 0, 1};
    for (int64_t t = 0; t < 1200000; t += 20000) {
        send(w);
        for (int64_t k = t; k < t + 20000; k += w.params().step_us) {
            w.step();
            res.max_slip = std::fmax(res.max_slip, r.state.slip.cwiseAbs().maxCoeff());
            res.min_lambda = std::fmin(res.min_lambda, r.fw->controller().dyn.lambda);
            const Vec3 v = robot_velocity(r.model, r.state);
            if (v.head<2>().norm() > 0.2) {
                // in the robot's own frame, where the body-velocity level works
                const double err = std::remainder(std::atan2(v(1), v(0)) - r.state.phi - dir, 2 * M_PI);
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
    xb_vec3 robot = {kSpeed * std::cos(kBeyond), kSpeed * std::sin(kBeyond), 0}, thesis, w;
    xb_kin_from_robot(robot, thesis);
    xb_kin_local_to_wheels(&g, thesis, w);
    const Vec3 wheels(w[0], w[1], w[2]);
    const StepResult r = run_step(kBeyond, [&](World &wd) { send_wheel_speeds(wd, 0, 4, wheels); });
    printf("wheel-speed level, 2 m/s step at 80 deg: max slip %.2f, direction error up to %.1f deg, "
           "heading drift %.1f deg, %.2f m/s at 1.2 s\n",
           r.max_slip, r.worst_dir_deg, r.heading_drift_deg, r.speed_end);
    ck_assert_double_gt(r.max_slip, p.adhesion.slip_at_max);
}
END_TEST

static StepResult body_step(double dir)
{
    const StepResult r = run_step(
        dir, [dir](World &wd) { send_body_velocity(wd, 0, 4, kSpeed * std::cos(dir), kSpeed * std::sin(dir), 0); });
    printf("body-velocity level, 2 m/s step at %.0f deg: force scaled down to %.2f, max slip %.2f, direction error "
           "up to %.2f deg, heading drift %.2f deg, %.2f m/s at 1.2 s\n",
           dir * 180 / M_PI, r.min_lambda, r.max_slip, r.worst_dir_deg, r.heading_drift_deg, r.speed_end);
    ck_assert_double_gt(r.speed_end, 0.5 * kSpeed);
    return r;
}

START_TEST(body_velocity_keeps_direction)
{
    const StepResult r = body_step(kWithin);
    ck_assert_double_lt(r.worst_dir_deg, 2.0);
}
END_TEST

START_TEST(body_velocity_keeps_direction_beyond_adhesion)
{
    const StepResult r = body_step(kBeyond);
    ck_assert_double_lt(r.min_lambda, 0.9);  // the adhesion limit scaled the forces
    ck_assert_double_lt(r.worst_dir_deg, 2.0);
}
END_TEST

// Reply bytes -> valid STATUS packets from robot (team, id).
static int count_status_replies(const std::vector<uint8_t> &bytes, int team, int id)
{
    xb_deframer_t d;
    xb_deframer_init(&d);
    xb_assembler_t a;
    xb_assembler_init(&a);
    int n = 0;
    for (uint8_t b : bytes) {
        xb_packet_t p;
        xb_msg_t m;
        if (xb_deframer_push(&d, b, &p) == 1 && xb_decode(&a, &p, &m) == 1 && m.code == XB_CMD_STATUS &&
            m.src == xb_robot_addr(team, id))
            n++;
    }
    ck_assert_int_eq(d.rejected, 0);
    return n;
}

START_TEST(lissajous_circle)
{
    const double A = 0.5, T = 8.0;  // 1 m diameter, one turn in 8 s (0.39 m/s)
    World w(WorldParams(), field_2008());
    // The figure starts where the robot stands: x = A cos - A, y = A sin,
    // so a robot at (A, 0) circles the field centre.
    const int i = w.add_robot(1, 7, lukas_params(), Drive::FIRMWARE, A, 0, 0);
    SimRobot &r = w.robot(i);
    xb_msg_t m = {};
    m.code = XB_CMD_LISSAJOUS;
    const uint16_t ticks = (uint16_t)std::lround(T / XB_GENERATOR_TICK_S);
    m.u.liss = {(float)A, (float)A, (float)(M_PI / 2), ticks, ticks, 1, 0, (uint16_t)(ticks - 1), 0,
                (uint16_t)(ticks - 1), 0.0f};
    send_msg(w, m, 1, 7);
    xb_msg_t poll = {};
    poll.code = XB_CMD_STATUS_REQUEST;
    std::vector<uint8_t> replies;
    double sum2 = 0, worst = 0, heading = 0, swept = 0, last_angle = 0;
    int samples = 0;
    const int64_t end = (int64_t)((T + 0.5) * 1e6);
    while (w.time_us() < end) {
        if (w.time_us() % 100000 == 0)
            send_msg(w, poll, 1, 7);  // the master polls; it sends no path
        w.step();
        const std::vector<uint8_t> b = w.take_replies();
        replies.insert(replies.end(), b.begin(), b.end());
        if (w.time_us() % 10000 == 0) {
            const Vec3 p = robot_pose(r.model, r.state);
            const double e = std::hypot(p.x(), p.y()) - A;
            sum2 += e * e;
            worst = std::fmax(worst, std::fabs(e));
            heading = std::fmax(heading, std::fabs(p.z()));
            const double ang = std::atan2(p.y(), p.x());
            swept += std::remainder(ang - last_angle, 2 * M_PI);
            last_angle = ang;
            samples++;
        }
    }
    const double rms = std::sqrt(sum2 / samples);
    const int status = count_status_replies(replies, 1, 7);
    printf("Lissajous circle, 1 m diameter in %.0f s: RMS radial error %.1f mm, max %.1f mm, swept %.0f deg, "
           "heading within %.1f deg, %d status replies\n",
           T, rms * 1e3, worst * 1e3, swept * 180 / M_PI, heading * 180 / M_PI, status);
    ck_assert_double_gt(swept, 1.9 * M_PI);   // went (nearly) all the way round
    ck_assert_double_lt(swept, 2.2 * M_PI);   // and stopped after one period
    ck_assert_double_lt(rms, 0.02);  // 13 mm measured; 4 s per turn gives 77 mm (slip the odometry cannot see)
    ck_assert_double_lt(heading, 5 * M_PI / 180);  // constant orientation
    ck_assert_int_ge(status, 40);
}
END_TEST

START_TEST(firmware_kicks_at_commanded_speed)
{
    WorldParams wp;
    World w(wp, field_2008());
    const int i = w.add_robot(0, 9, lukas_params(), Drive::FIRMWARE, 0, 0, 0);
    SimRobot &r = w.robot(i);
    w.ball().pos = Vec2(wp.front + w.params().ball.radius + 0.002, 0);
    w.run_until(20000);
    ck_assert(r.light_barrier);
    xb_msg_t m = {};
    m.code = XB_CMD_AUX;
    m.u.aux.kick_mode = XB_KICK_NOW;
    m.u.aux.kick_speed = 1.2f;
    send_msg(w, m, 0, 9);
    w.run_until(60000);
    printf("AUX kick now 1.2 m/s: ball leaves at %.3f m/s, capacitor %.1f V\n", r.last_kick_speed, r.kicker_voltage);
    ck_assert_double_eq_tol(r.last_kick_speed, 1.2, 0.012);
    ck_assert_double_gt(w.ball().vel.x(), 1.0);  // sliding friction since the kick
    ck_assert_double_lt(r.kicker_voltage, 0.9 * r.model.p.kicker.voltage);  // the charge is spent
}
END_TEST

int main(void)
{
    return run_tests("sim_firmware", wheel_speed_step_slips, body_velocity_keeps_direction,
                     body_velocity_keeps_direction_beyond_adhesion, lissajous_circle,
                     firmware_kicks_at_commanded_speed);
}
