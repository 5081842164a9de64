/* The moves without the ball in the closed loop (loop.h), against the
 * simulator's truth:
 *  - STOP of a robot driving at 1.2-2 m/s: standing (< 0.05 m/s) within
 *    the braking time at the planner's acceleration plus the latency of
 *    camera, tracker and radio, after at most the braking distance plus
 *    that latency's travel;
 *  - FOLLOW_OBJECT of an opponent swinging to and fro at up to 0.4-0.8 m/s: the
 *    robot keeps the asked distance (RMS <= 20 mm) on the line from the
 *    object to the defended point (RMS <= 50 mm off it), and never touches it;
 *  - FIND_SPACE with opponents standing between a scan line and the target:
 *    the robot stops on the scan line where the line to the target is free
 *    (no robot within a robot radius plus the ball's of it). */
#include "act_test_util.h"

using namespace acttest;

namespace {

double speed(Loop &l, int team, int id) { return l.velocity(team, id).head<2>().norm(); }

// Drives the opponent (team 1, id) to and fro along y at x: y = amp sin(w t),
// top speed amp w (a robot that turns back smoothly, as players do).
struct Shuttle {
    int id;
    double x, amp, top, phase;
    void drive(Loop &l)
    {
        const Eigen::Vector3d q = l.pose(1, id);
        const double w = top / amp, t = l.time() + 0.02;
        const double y = amp * std::sin(w * t + phase), vy0 = top * std::cos(w * t + phase);
        const double vy = vy0 + 2.0 * (y - q.y()), vx = 2.0 * (x - q.x());
        xb_robot_command_t c = {};
        c.id = (int8_t)id;
        c.level = XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY;
        c.vx = std::cos(q.z()) * vx + std::sin(q.z()) * vy;
        c.vy = -std::sin(q.z()) * vx + std::cos(q.z()) * vy;
        l.command(1, {c});
    }
};

}  // namespace

START_TEST(stop_from_full_speed)
{
    const act_config_t cfg = default_config();
    const double latency = 0.15;  // camera 30 ms + a frame + tracker, actions and radio cycles (< 0.15 s)
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> ua(-M_PI, M_PI), uv(1.2, 2.0);
    int ok = 0;
    double worst_t = 0, worst_over = -1;
    for (int k = 0; k < 20; k++) {
        const double dir = ua(rng), v = std::min(uv(rng), cfg.plan.vmax);
        const double x0 = -1.6 * std::cos(dir), y0 = -1.2 * std::sin(dir);
        Loop loop({{0, 0, x0, y0, ua(rng)}}, 800 + k);
        loop.add_actions(0, 0x0001);
        std::vector<double> p = {v};
        loop.give(0, action(0, XB_ROBOT_ACTION_T_ACTION_GOTO, x0 + 3.2 * std::cos(dir), y0 + 2.4 * std::sin(dir),
                            0, &p));
        loop.run_until([v](Loop &l) { return speed(l, 0, 0) > 0.95 * v; }, 4.0);
        const double v_stop = speed(loop, 0, 0);
        const Eigen::Vector3d at = loop.pose(0, 0);
        const double t0 = loop.time();
        loop.give(0, action(0, XB_ROBOT_ACTION_T_ACTION_STOP));
        const bool still = loop.run_until([](Loop &l) { return speed(l, 0, 0) < 0.05; }, 3.0);
        const double t = loop.time() - t0;
        const double travel = (loop.pose(0, 0) - at).head<2>().norm();
        const double t_max = v_stop / cfg.plan.amax + latency + 0.1;
        const double d_max = v_stop * v_stop / (2 * cfg.plan.amax) + v_stop * latency + 0.05;
        const xb_robot_action_state_t *s = loop.state(0, 0);
        const bool good = still && t <= t_max && travel <= d_max;
        ok += good;
        worst_t = std::max(worst_t, t / t_max);
        worst_over = std::max(worst_over, travel - d_max);
        if (!good)
            printf("  stop %d from %.2f m/s: %s after %.2f s (bound %.2f), %.2f m (bound %.2f), %s\n", k, v_stop,
                   still ? "standing" : "NOT standing", t, t_max, travel, d_max, s ? s->phase_name : "-");
    }
    printf("STOP from 1.2-2 m/s, 20 runs: %d within the braking bounds, slowest at %.0f %% of its time bound, "
           "longest way %.2f m inside its bound\n", ok, 100 * worst_t, -worst_over);
    ck_assert_int_eq(ok, 20);
}
END_TEST

START_TEST(follow_object_keeps_distance)
{
    std::mt19937 rng(22);
    std::uniform_real_distribution<double> u(-1, 1), us(0.4, 0.8);
    double sum2 = 0, worst = 0, lat2 = 0;
    int n = 0, contacts = 0;
    for (int k = 0; k < 10; k++) {
        const double dist = 0.4 + 0.1 * u(rng);
        Shuttle sh = {0, 0.5 + 0.3 * u(rng), 1.0, us(rng), M_PI * u(rng)};
        Loop loop({{0, 0, -1.0, 0.5 * u(rng), 0}, {1, 0, sh.x, std::sin(sh.phase), M_PI}}, 900 + k);
        loop.add_actions(0, 0x0001);
        const Eigen::Vector2d defended(-3.0, 0.0);
        std::vector<double> p = {dist};
        loop.give(0, action(0, XB_ROBOT_ACTION_T_ACTION_FOLLOW_OBJECT, defended.x(), defended.y(), 0, &p, 1, 0));
        const double t0 = loop.time();
        while (loop.time() - t0 < 8.0) {
            sh.drive(loop);
            loop.frame();
            if (loop.time() - t0 < 2.0)  // closing in first
                continue;
            const Eigen::Vector2d me = loop.pose(0, 0).head<2>(), obj = loop.pose(1, 0).head<2>();
            const Eigen::Vector2d toward = (defended - obj).normalized();
            const double e = std::fabs((me - obj).norm() - dist);  // the distance kept
            const Eigen::Vector2d r = me - obj;
            const double lateral = r.x() * toward.y() - r.y() * toward.x();  // off the line object -> point
            sum2 += e * e;
            lat2 += lateral * lateral;
            worst = std::max(worst, e);
            n++;
        }
        contacts += (int)loop.robot_contacts().size();
    }
    const double rms = std::sqrt(sum2 / n), lat = std::sqrt(lat2 / n);
    printf("FOLLOW_OBJECT of an opponent swinging at up to 0.4-0.8 m/s, 10 runs: distance error RMS %.0f mm (worst %.0f mm), "
           "off the defence line RMS %.0f mm, %d contacts\n", rms * 1000, worst * 1000, lat * 1000, contacts);
    ck_assert_double_le(rms, 0.02);
    ck_assert_double_le(lat, 0.05);
    ck_assert_int_eq(contacts, 0);
}
END_TEST

START_TEST(find_space_free_line)
{
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(-1, 1);
    const double half = 0.09 + 0.0215;  // robot radius + ball radius: the ball passes
    int ok = 0;
    double t_sum = 0;
    for (int k = 0; k < 20; k++) {
        // the scan line x = 1.2, |y| <= 1.5; the target (a passer) at (-1.5, y_t);
        // three opponents stand between them, shadowing parts of the line
        const double yt = 0.5 * u(rng);
        std::vector<LoopRobot> robots = {{0, 0, 2.0, 1.2 * u(rng), M_PI}};
        for (int i = 0; i < 3; i++)
            robots.push_back({1, i, -0.2 + 0.6 * u(rng), yt + 0.4 * (i - 1) + 0.15 * u(rng), 0});
        Loop loop(robots, 1000 + k);
        loop.add_actions(0, 0x0001);
        std::vector<double> p = {1.2, -1.5, 1.2, 1.5};
        loop.give(0, action(0, XB_ROBOT_ACTION_T_ACTION_FIND_SPACE, -1.5, yt, 0, &p));
        const double t0 = loop.time();
        const bool done = loop.run_until(
            [](Loop &l) {
                const xb_robot_action_state_t *s = l.state(0, 0);
                return s && s->status == XB_ROBOT_ACTION_STATE_T_STATUS_DONE && speed(l, 0, 0) < 0.05;
            },
            5.0);
        t_sum += loop.time() - t0;
        const Eigen::Vector2d me = loop.pose(0, 0).head<2>(), t(-1.5, yt);
        double clear = 1e9;
        for (int i = 0; i < 3; i++) {  // distance of each opponent (truth) from the segment me -> target
            const Eigen::Vector2d o = loop.pose(1, i).head<2>(), d = t - me;
            const double s = std::clamp((o - me).dot(d) / d.squaredNorm(), 0.0, 1.0);
            clear = std::min(clear, (o - me - s * d).norm());
        }
        const bool good = done && std::fabs(me.x() - 1.2) < 0.05 && clear >= half;
        ok += good;
        if (!good)
            printf("  space %d: %s at (%.2f, %.2f), line clearance %.3f m\n", k, done ? "done" : "NOT done", me.x(),
                   me.y(), clear);
    }
    printf("FIND_SPACE behind 3 standing opponents, 20 runs: %d on the scan line with a free line to the target, "
           "mean %.1f s\n", ok, t_sum / 20);
    ck_assert_int_ge(ok, 19);
}
END_TEST

int main()
{
    return run_suite("act_loop_moves", {stop_from_full_speed, follow_object_keeps_distance, find_space_free_line});
}
