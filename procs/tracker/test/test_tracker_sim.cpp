/* The tracker in the closed loop, in one process and deterministic: the
 * simulator's world with the firmware (libsim), its camera model
 * (DETECTIONS: sigma 2 mm / 0.02 rad, 2 % dropouts, 0.5 % ID misreads, 30 ms
 * latency), the tracker library, and the pose corrections the system gives
 * from the tracker's own OBJECTS (what control and radio do: the measured
 * pose with its time, as XB_CMD_POSE).  Compared with the simulator's truth:
 *  - a Lissajous circle 1 m at 1 m/s, three periods: the velocity error of
 *    OBJECTS, over the whole figure (start and end included);
 *  - the same circle with the robot out of the camera's view (no detections)
 *    for 2 s: reported INVISIBLE, extrapolated no further than coast_limit,
 *    and found again when it comes back. */
#include <algorithm>
#include <cmath>
#include <functional>
#include <type_traits>
#include <vector>

#include "detections.h"
#include "render.h"
#include "tracker_core.h"
#include "tracker_io.h"

#include "sim_test_util.h"  // Check after the C++ headers (its fail() macro)
#include "radio_util.h"

using namespace sim;

namespace {

constexpr int kTeam = 0, kId = 6;

struct Sample {
    double t;            // s
    double verr;         // m/s, OBJECTS velocity against the truth at predict_utime
    double perr;         // m
    double dist_seen;    // m, OBJECTS position from the last detection-updated position
    double sigma;        // m, its pos_sigma
    int state;           // track_state, -1 = not published
    bool seen;           // the camera saw the robot in this frame
    bool full_speed;     // the figure's clock at its bound (not in the run-in or run-out)
};

// Runs `seconds` of a Lissajous command; hidden(t, truth pose) says when
// the camera does not see the robot.
std::vector<Sample> run(double seconds, const xb_lissajous_params_t &l,
                        const std::function<bool(double, const Vec3 &)> &hidden, xbt::Tracker *tracker)
{
    World w(WorldParams(), field_2008());
    // The figure starts where the robot stands, on its circle about the field centre.
    const int i = w.add_robot(kTeam, kId, lukas_params(), Drive::FIRMWARE, l.amp_x, 0.0, 0.0);
    SimRobot &r = w.robot(i);
    xb_camera_model_t cam;
    xb_camera_overhead(&cam, 768, 576, 4.0, &w.field());
    DetectionModel det(CameraNoise(), cam, 7, 1000000);
    const int64_t epoch = 1000000;
    std::vector<Sample> out;
    Vec2 last_fix(0, 0);
    bool sent_figure = false;
    std::vector<std::string> problems;
    while (w.time_us() < (int64_t)(seconds * 1e6)) {
        w.step();
        w.take_replies();
        if (!sent_figure && w.time_us() >= 500000) {  // after 0.5 s of pose corrections
            xb_msg_t m = {};
            m.code = XB_CMD_LISSAJOUS;
            m.u.liss = l;
            send_msg(w, m, kTeam, kId);
            sent_figure = true;
        }
        if (w.time_us() % 100000 == 0) {  // the radio's keepalive while no POSE goes out
            xb_msg_t poll = {};
            poll.code = XB_CMD_STATUS_REQUEST;
            send_msg(w, poll, kTeam, kId);
        }
        det.observe(w);
        xb::detections_t d;
        while (det.pop_ready(w.time_us(), &d)) {
            const Vec3 truth_then = robot_pose(r.model, r.state);
            const bool hide = hidden((d.frame_utime - epoch) * 1e-6, truth_then);
            if (hide) {
                d.robots.clear();
                d.num_robots = 0;
            }
            xbt::tracker_feed(tracker, d, d.utime, &problems, [&](const char *, const auto &msg) {
                if constexpr (std::is_same_v<std::decay_t<decltype(msg)>, xb::objects_t>) {
                const xb::objects_t &o = msg;
                const rc_liss_t &g = r.fw->controller().liss;
                Sample s = {(o.utime - epoch) * 1e-6, 0, 0, 0, 0, -1, !hide,
                            g.running && g.sigma >= g.sigma_max - 1e-6f};
                for (const xb::robot_state_t &rs : o.robots) {
                    if (rs.team != kTeam || rs.id != kId)
                        continue;
                    // OBJECTS are predicted to predict_utime = now here.
                    const Vec3 p = robot_pose(r.model, r.state), v = robot_velocity(r.model, r.state);
                    s.verr = std::hypot(rs.vx - v.x(), rs.vy - v.y());
                    s.perr = std::hypot(rs.x - p.x(), rs.y - p.y());
                    s.state = rs.track_state;
                    s.sigma = rs.pos_sigma;
                    if (rs.last_seen_utime == o.frame_utime) {
                        last_fix = Vec2(rs.x, rs.y);
                        // The pose correction, as control and radio make it.
                        xb_msg_t pm = {};
                        pm.code = XB_CMD_POSE;
                        pm.u.pose = {(float)rs.x, (float)rs.y, (float)rs.phi,
                                     (uint8_t)std::max<int64_t>(0, (epoch + w.time_us() - o.predict_utime + 500) / 1000)};
                        send_msg(w, pm, kTeam, kId);
                    }
                    s.dist_seen = (Vec2(rs.x, rs.y) - last_fix).norm();
                }
                out.push_back(s);
                }
            });
        }
    }
    return out;
}

xb_lissajous_params_t circle(double D, double v, int periods)
{
    const uint16_t ticks = (uint16_t)std::lround(M_PI * D / v / XB_GENERATOR_TICK_S);
    xb_lissajous_params_t l = {};
    l.amp_x = l.amp_y = (float)(D / 2);
    l.phase = (float)(M_PI / 2);
    l.dur_x = l.dur_y = ticks;
    l.periods = (uint16_t)periods;
    return l;
}

double rms(const std::vector<double> &v)
{
    double s = 0;
    for (double x : v)
        s += x * x;
    return v.empty() ? 0 : std::sqrt(s / v.size());
}

}  // namespace

START_TEST(velocity_during_the_circle)
{
    xbt::Tracker tracker(xbt::tracker_config_defaults());
    const std::vector<Sample> s = run(14.0, circle(1.0, 1.0, 3), [](double, const Vec3 &) { return false; }, &tracker);
    std::vector<double> v, p, full;
    double worst = 0, worst_t = 0;
    for (const Sample &x : s)
        if (x.t >= 0.5 && x.state >= 0) {  // from the figure's start to its end
            v.push_back(x.verr);
            p.push_back(x.perr);
            if (x.full_speed)
                full.push_back(x.verr);
            if (x.verr > worst) {
                worst = x.verr;
                worst_t = x.t;
            }
        }
    printf("tracker, circle 1 m at 1 m/s, 3 periods: velocity RMSE %.4f m/s over the figure (worst %.3f at %.2f s), "
           "%.4f m/s at full speed; position RMSE %.2f mm over %zu frames\n",
           rms(v), worst, worst_t, rms(full), rms(p) * 1e3, v.size());
    ck_assert_double_le(rms(v), 0.05);
    ck_assert_double_le(rms(full), 0.05);
    ck_assert_uint_gt(full.size(), 300);
    ck_assert_double_le(worst, 0.25);
}
END_TEST

// The circle of 2 m at 1 m/s; from 3 s to 5 s the camera does not see the robot.
START_TEST(unseen_robot_is_invisible_and_held)
{
    xbt::Config cfg = xbt::tracker_config_defaults();
    xbt::Tracker tracker(cfg);
    const double hide_from = 3.0, hide_to = 5.0;
    const std::vector<Sample> s = run(
        7.0, circle(2.0, 1.0, 2), [&](double t, const Vec3 &) { return t >= hide_from && t < hide_to; }, &tracker);
    double max_extrapolated = 0, worst_over_sigma = -1e9, max_err = 0;
    int invisible = 0, hidden = 0, back_after = -1;
    for (size_t k = 0; k < s.size(); k++) {
        const Sample &x = s[k];
        if (x.t < hide_from - 0.01 || x.state < 0)
            continue;
        if (x.t < hide_to) {
            hidden++;
            if (x.t - hide_from > cfg.robot.coast_after + 0.001)
                ck_assert_int_ne(x.state, xb::robot_state_t::TRACK_CONFIRMED);
            // Extrapolated at most coast_limit along its last velocity (about 1 m/s) ...
            max_extrapolated = std::max(max_extrapolated, x.dist_seen);
            max_err = std::max(max_err, x.perr);
            // ... and never further from the truth than it says it may be.
            worst_over_sigma = std::max(worst_over_sigma, x.perr - x.sigma);
            if (x.t - hide_from > cfg.robot.coast_limit + 0.021) {
                ck_assert_int_eq(x.state, xb::robot_state_t::TRACK_INVISIBLE);
                invisible++;
            }
        } else if (back_after < 0 && x.state == xb::robot_state_t::TRACK_CONFIRMED && x.perr < 0.01) {
            back_after = (int)std::lround((x.t - hide_to) / 0.02);
        }
    }
    printf("robot unseen for 2 s on a 2 m circle at 1 m/s: %d frames hidden, %d reported INVISIBLE, extrapolated at "
           "most %.3f m from its last detection (limit %.1f s), error up to %.2f m, never more than %.3f m beyond its "
           "pos_sigma; found again %d frames after it reappeared\n",
           hidden, invisible, max_extrapolated, cfg.robot.coast_limit, max_err, worst_over_sigma, back_after);
    ck_assert_int_ge(hidden, 95);
    ck_assert_int_ge(invisible, hidden - (int)std::ceil(cfg.robot.coast_limit / 0.02) - 2);
    ck_assert_double_le(max_extrapolated, 1.0 * cfg.robot.coast_limit + 0.02);
    ck_assert_double_le(worst_over_sigma, 0.02);
    ck_assert_int_ge(back_after, 0);
    ck_assert_int_le(back_after, cfg.robot.reinit_frames + 1);
}
END_TEST

int main(void)
{
    return run_tests_timeout("tracker_sim", 60.0, velocity_during_the_circle, unseen_robot_is_invisible_and_held);
}
