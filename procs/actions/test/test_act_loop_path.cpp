/* Path following and the catalogue mode in the closed loop (loop.h):
 *  - FOLLOW_PATH of a drawn S-curve (USER_<team>, 4 m, amplitude 0.5 m) at
 *    1 m/s: cross-track RMS of the real robot <= 20 mm;
 *  - planner "catalogue" (§4.7.2, the robot drives its own track elements):
 *    10 obstacle courses of 6 standing robots crossed without contact. */
#include "act_test_util.h"

using namespace acttest;

namespace {

// Distance from p to the polyline (x, y).
double to_polyline(const std::vector<double> &x, const std::vector<double> &y, Eigen::Vector2d p)
{
    double best = 1e9;
    for (size_t i = 0; i + 1 < x.size(); i++) {
        const Eigen::Vector2d a(x[i], y[i]), b(x[i + 1], y[i + 1]), d = b - a;
        const double u = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        best = std::min(best, (a + u * d - p).norm());
    }
    return best;
}

}  // namespace

START_TEST(follow_drawn_s_curve)
{
    std::vector<double> px, py;
    for (int i = 0; i <= 400; i++) {
        const double x = -2.0 + 4.0 * i / 400;
        px.push_back(x);
        py.push_back(0.5 * std::sin(M_PI * x / 2));
    }
    Loop loop({{0, 0, px[0], py[0], 0}}, 21);
    act_core_t *core = loop.add_actions(0, 0x0001);
    loop.run_for(0.2);
    // the viewer's drawn path, for the selected robot
    int8_t id = 0;
    xb_user_cmd_t u = {};
    u.team = 0;
    u.kind = XB_USER_CMD_T_KIND_PATH;
    u.num_ids = 1;
    u.ids = &id;
    u.num_points = (int32_t)px.size();
    u.path_x = px.data();
    u.path_y = py.data();
    u.name = (char *)"";
    ck_assert_int_eq(act_core_on_user(core, &u), 0);
    // 1 m/s: FOLLOW_PATH source 2 (the drawn path), speed 1.0
    std::vector<double> p = {2, 1.0};
    loop.give(0, action(0, XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH, 0, 0, 0, &p));
    // (the user command made the robot manual: its action is the drawn path's)
    double sum2 = 0, worst = 0, top = 0;
    int n = 0;
    const bool done = loop.run_until(
        [&](Loop &l) {
            const Eigen::Vector3d q = l.pose(0, 0), v = l.velocity(0, 0);
            if (q.x() > -1.7 && q.x() < 1.7) {  // along the way, not the start and the end
                const double e = to_polyline(px, py, q.head<2>());
                sum2 += e * e;
                worst = std::max(worst, e);
                top = std::max(top, v.head<2>().norm());
                n++;
            }
            const xb_robot_action_state_t *s = l.state(0, 0);
            return s && s->status == XB_ROBOT_ACTION_STATE_T_STATUS_DONE;
        },
        12.0);
    const double rms = std::sqrt(sum2 / std::max(n, 1));
    printf("FOLLOW_PATH of a drawn S-curve at 1 m/s: cross-track RMS %.1f mm, worst %.1f mm, top speed %.2f m/s, "
           "%s, %.1f s\n",
           rms * 1000, worst * 1000, top, done ? "done" : "not done", loop.time());
    ck_assert(done);
    ck_assert_double_le(rms, 0.020);
    ck_assert_double_gt(top, 0.8);  // it did go at about the speed asked
}
END_TEST

START_TEST(catalogue_obstacle_course)
{
    int contacts = 0, arrived = 0;
    for (int seed = 0; seed < 10; seed++) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> ux(-1.6, 1.6), uy(-0.5, 0.5);
        std::vector<LoopRobot> robots = {{0, 0, -2.4, 0.1 * uy(rng), 0}};
        for (int i = 0; i < 6; i++) {
            double x, y;
            bool ok;
            do {  // standing opponents near the straight way, 0.5 m apart
                x = ux(rng), y = uy(rng);
                ok = true;
                for (const LoopRobot &r : robots)
                    ok = ok && std::hypot(r.x - x, r.y - y) > 0.5;
            } while (!ok);
            robots.push_back({1, i, x, y, 0});
        }
        act_config_t cfg = default_config();
        cfg.planner = ACT_PLANNER_CATALOGUE;
        Loop loop(robots, 30 + seed);
        loop.add_actions(0, 0x0001, cfg);
        loop.give(0, action(0, XB_ROBOT_ACTION_T_ACTION_GOTO, 2.4, 0, 0));
        const bool done = loop.run_until(
            [](Loop &l) {
                const Eigen::Vector3d q = l.pose(0, 0);
                return std::hypot(q.x() - 2.4, q.y()) < 0.05;
            },
            20.0);
        contacts += (int)loop.robot_contacts().size();
        arrived += done;
        if (!done || !loop.robot_contacts().empty()) {
            const Eigen::Vector3d q = loop.pose(0, 0);
            const xb_robot_action_state_t *s = loop.state(0, 0);
            printf("  course %d: %s at (%.2f, %.2f), %zu contacts; %s\n", seed, done ? "arrived" : "NOT arrived", q.x(),
                   q.y(), loop.robot_contacts().size(), s ? s->reason : "");
            for (const sim::ContactEvent &e : loop.robot_contacts())
                printf("    contact at %.2f s with %d/%d at (%.2f, %.2f), %.2f m/s\n", e.t_us * 1e-6, e.team_b, e.id_b,
                       e.point.x(), e.point.y(), e.rel_speed);
            for (const sim::ContactEvent &e : loop.robot_contacts())
                printf("    contact at %.2f s with %d/%d at (%.2f, %.2f), %.2f m/s\n", e.t_us * 1e-6, e.team_b, e.id_b,
                       e.point.x(), e.point.y(), e.rel_speed);
        }
    }
    printf("catalogue mode, 10 courses of 6 standing robots: %d contacts, %d arrived within 5 cm\n", contacts, arrived);
    ck_assert_int_eq(contacts, 0);
    ck_assert_int_eq(arrived, 10);
}
END_TEST

int main() { return run_suite("act_loop_path", {follow_drawn_s_curve, catalogue_obstacle_course}); }
