/* The actions with the ball in the closed loop (loop.h), against the
 * simulator's truth:
 *  - SHOOT at the empty +x goal from 30 random spots: >= 90 % goals;
 *    of a ball rolling at 0.5-1.5 m/s: >= 70 %;
 *  - RECEIVE_PASS of passes at 2 m/s from 2 m: >= 80 % held by the dribbler;
 *  - LINE_DEFENCE (the keeper on its goal line): >= 90 % of straight shots at
 *    3 m/s kept out of the goal;
 *  - FETCH_BALL of a ball lying at a wall or in a corner: held by the dribbler
 *    within 5 s in >= 90 %;
 *  - PASS to a team mate 2-3 m away (in RECEIVE_PASS), asked to arrive at
 *    1 m/s: >= 80 % held by the mate, having come within 0.2 m of its
 *    centre at 0.5-1.5 m/s. */
#include "act_test_util.h"

using namespace acttest;

namespace {

const double kGoalX = 3.025, kGoalHalf = 0.35;

bool in_goal(const sim::World &w, int side)
{
    const Eigen::Vector2d b = w.ball().pos;
    return (side > 0 ? b.x() > kGoalX : b.x() < -kGoalX) && std::fabs(b.y()) < kGoalHalf;
}

// The ball held by the dribbler of robot (team, id).
bool held_by(Loop &l, int team, int id)
{
    const sim::World &w = l.world();
    if (!w.ball().held)
        return false;
    const Eigen::Vector3d p = l.pose(team, id);
    return (w.ball().pos - p.head<2>()).norm() < 0.12;
}

}  // namespace

START_TEST(shoot_from_spots)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(-0.8, 2.3), uy(-1.6, 1.6), ua(-M_PI, M_PI);
    int goals = 0;
    double t_sum = 0;
    for (int k = 0; k < 30; k++) {
        double bx, by;
        do {
            bx = ux(rng), by = uy(rng);
        } while (std::hypot(kGoalX - bx, by) < 1.2 || std::hypot(kGoalX - bx, by) > 3.8);
        const double a = ua(rng);
        Loop loop({{0, 0, bx + 0.8 * std::cos(a), by + 0.8 * std::sin(a), ua(rng)}}, 300 + k, bx, by);
        loop.add_actions(0, 0x0001);
        loop.run_for(0.2);
        loop.give(0, action(0, XB_ROBOT_ACTION_T_ACTION_SHOOT, kGoalX, 0, 0));
        const bool ok = loop.run_until([](Loop &l) { return in_goal(l.world(), 1); }, 10.0);
        goals += ok;
        t_sum += loop.time();
        if (!ok) {
            const xb_robot_action_state_t *s = loop.state(0, 0);
            printf("  spot %d (%.2f, %.2f): no goal, ball at (%.2f, %.2f), %s %s\n", k, bx, by, loop.world().ball().pos.x(),
                   loop.world().ball().pos.y(), s ? s->phase_name : "-", s ? s->reason : "");
        }
    }
    printf("SHOOT at a ball at rest, 30 spots 1.2-3.8 m from the goal: %d goals (%.0f %%), mean %.1f s\n", goals,
           100.0 * goals / 30, t_sum / 30);
    ck_assert_int_ge(goals, 27);
}
END_TEST

START_TEST(shoot_moving_ball)
{
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> ux(-0.5, 1.5), uy(-1.2, 1.2), ua(-M_PI, M_PI), us(0.5, 1.5);
    int goals = 0;
    for (int k = 0; k < 30; k++) {
        const double bx = ux(rng), by = uy(rng), dir = ua(rng), sp = us(rng), a = ua(rng);
        Loop loop({{0, 0, bx + 0.8 * std::cos(a), by + 0.8 * std::sin(a), ua(rng)}}, 400 + k, bx, by);
        loop.add_actions(0, 0x0001);
        loop.run_for(0.2);
        loop.place_ball(bx, by, sp * std::cos(dir), sp * std::sin(dir));
        loop.run_for(0.1);
        loop.give(0, action(0, XB_ROBOT_ACTION_T_ACTION_SHOOT, kGoalX, 0, 0));
        const bool ok = loop.run_until([](Loop &l) { return in_goal(l.world(), 1); }, 10.0);
        goals += ok;
        if (!ok)
            printf("  roll %d from (%.2f, %.2f) at %.2f m/s, %.0f deg: no goal, ball at (%.2f, %.2f)\n", k, bx, by, sp,
                   dir * 180 / M_PI, loop.world().ball().pos.x(), loop.world().ball().pos.y());
    }
    printf("SHOOT at a ball rolling at 0.5-1.5 m/s, 30 runs: %d goals (%.0f %%)\n", goals, 100.0 * goals / 30);
    ck_assert_int_ge(goals, 21);
}
END_TEST

START_TEST(receive_passes)
{
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> ua(-M_PI, M_PI), uo(-0.1, 0.1);
    int held = 0;
    for (int k = 0; k < 30; k++) {
        const double rx = 0.5 * uo(rng) * 10, ry = 0.5 * uo(rng) * 10, from = ua(rng);
        // the ball comes from 2 m at 2 m/s, aimed within 0.1 m of the receiver
        const double bx = rx + 2 * std::cos(from), by = ry + 2 * std::sin(from);
        const double ax = rx + uo(rng), ay = ry + uo(rng), d = std::hypot(ax - bx, ay - by);
        Loop loop({{0, 0, rx, ry, ua(rng)}}, 500 + k, bx, by);
        loop.add_actions(0, 0x0001);
        loop.give(0, action(0, XB_ROBOT_ACTION_T_ACTION_RECEIVE_PASS));
        loop.run_for(0.5);
        loop.place_ball(bx, by, 2.0 * (ax - bx) / d, 2.0 * (ay - by) / d);
        const bool ok = loop.run_until([](Loop &l) { return held_by(l, 0, 0); }, 2.5);
        held += ok;
        if (!ok)
            printf("  pass %d from %.0f deg: not controlled, ball at (%.2f, %.2f) moving %.2f m/s\n", k,
                   from * 180 / M_PI, loop.world().ball().pos.x(), loop.world().ball().pos.y(),
                   loop.world().ball().vel.norm());
    }
    printf("RECEIVE_PASS of passes at 2 m/s from 2 m, 30 runs: %d held by the dribbler (%.0f %%)\n", held,
           100.0 * held / 30);
    ck_assert_int_ge(held, 24);
}
END_TEST

START_TEST(line_defence_keeper)
{
    std::mt19937 rng(10);
    std::uniform_real_distribution<double> ud(2.0, 3.5), ua(-0.9, 0.9), uy(-0.3, 0.3);
    int stopped = 0;
    for (int k = 0; k < 30; k++) {
        // shots at the -x goal from 2-3.5 m, at a random point of the goal mouth
        const double d = ud(rng), a = ua(rng), aim = uy(rng);
        const double bx = -kGoalX + d * std::cos(a), by = d * std::sin(a);
        Loop loop({{0, 0, -2.9, 0, 0}}, 600 + k, bx, by);
        loop.add_actions(0, 0x0001);
        std::vector<double> p = {-2.92, -0.3, -2.92, 0.3, 2};  // the line, flags: may enter the defence area
        loop.give(0, action(0, XB_ROBOT_ACTION_T_ACTION_LINE_DEFENCE, 0, 0, 0, &p));
        loop.run_for(1.0);
        const double dx = -kGoalX - bx, dy = aim - by, n = std::hypot(dx, dy);
        loop.place_ball(bx, by, 3.0 * dx / n, 3.0 * dy / n);
        bool goal = false;
        loop.run_until(
            [&goal](Loop &l) {
                goal = goal || in_goal(l.world(), -1);
                return goal;
            },
            3.0);
        stopped += !goal;
        if (goal)
            printf("  shot %d from (%.2f, %.2f) at y %.2f: goal\n", k, bx, by, aim);
    }
    printf("LINE_DEFENCE, 30 straight shots at 3 m/s from 2-3.5 m: %d kept out (%.0f %%)\n", stopped, 100.0 * stopped / 30);
    ck_assert_int_ge(stopped, 27);
}
END_TEST

START_TEST(fetch_from_walls_and_corners)
{
    const double X = 3.025 + 0.675 - 0.0215, Y = 2.025 + 0.675 - 0.0215;  // the ball touching the walls
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1), ua(-M_PI, M_PI);
    int held = 0;
    double t_sum = 0;
    for (int k = 0; k < 30; k++) {
        double bx, by;
        const int kind = k % 3;
        if (kind == 0) {  // a corner
            bx = (u(rng) > 0 ? 1 : -1) * X, by = (u(rng) > 0 ? 1 : -1) * Y;
        } else if (kind == 1) {  // a long wall
            bx = 2.5 * u(rng), by = (u(rng) > 0 ? 1 : -1) * Y;
        } else {  // a short wall, beside the goal
            bx = (u(rng) > 0 ? 1 : -1) * X, by = (u(rng) > 0 ? 1 : -1) * (0.8 + 1.6 * std::fabs(u(rng)));
        }
        const double rx = bx * 0.6, ry = by * 0.6;
        Loop loop({{0, 0, rx, ry, ua(rng)}}, 700 + k, bx, by);
        loop.add_actions(0, 0x0001);
        loop.run_for(0.2);
        const double t0 = loop.time();
        loop.give(0, action(0, XB_ROBOT_ACTION_T_ACTION_FETCH_BALL));
        const bool ok = loop.run_until([](Loop &l) { return held_by(l, 0, 0); }, 5.0);
        held += ok;
        t_sum += loop.time() - t0;
        if (!ok) {
            const xb_robot_action_state_t *s = loop.state(0, 0);
            printf("  fetch %d (%s) ball at (%.2f, %.2f): not held, %s %s\n", k,
                   kind == 0 ? "corner" : "wall", bx, by, s ? s->phase_name : "-", s ? s->reason : "");
        }
    }
    printf("FETCH_BALL at walls and corners, 30 runs: %d held within 5 s (%.0f %%), mean %.1f s\n", held,
           100.0 * held / 30, t_sum / 30);
    ck_assert_int_ge(held, 27);
}
END_TEST

START_TEST(pass_arrives_at_speed)
{
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u(-1, 1), ud(2.0, 3.0), ua(-M_PI, M_PI);
    const double want = 1.0;
    int arrived = 0;
    double e2 = 0;
    for (int k = 0; k < 20; k++) {
        // the ball in front of the passer, the mate 2-3 m away in any direction that stays on the field
        const double bx = 0.8 * u(rng), by = 0.6 * u(rng);
        double mx, my;
        do {
            const double a = ua(rng), d = ud(rng);
            mx = bx + d * std::cos(a), my = by + d * std::sin(a);
        } while (std::fabs(mx) > 2.4 || std::fabs(my) > 1.6);
        const double a = ua(rng);
        Loop loop({{0, 0, bx + 0.6 * std::cos(a), by + 0.6 * std::sin(a), ua(rng)},
                   {0, 1, mx, my, std::atan2(by - my, bx - mx)}},
                  1100 + k, bx, by);
        loop.add_actions(0, 0x0003);
        loop.run_for(0.2);
        std::vector<double> p = {want};
        loop.give(0, action(0, XB_ROBOT_ACTION_T_ACTION_PASS, 0, 0, 0, &p, 0, 1));
        loop.give(0, action(1, XB_ROBOT_ACTION_T_ACTION_RECEIVE_PASS, 0, 0, 0, nullptr, 0, 0));
        double v_at = -1;  // the ball's speed as it comes within 0.2 m of the mate's centre
        const bool held = loop.run_until(
            [&v_at](Loop &l) {
                const sim::World &w = l.world();
                const Eigen::Vector2d m = l.pose(0, 1).head<2>();
                if (v_at < 0 && (w.ball().pos - m).norm() < 0.2 && w.ball().vel.norm() > 0.05)
                    v_at = w.ball().vel.norm();
                return held_by(l, 0, 1);
            },
            8.0);
        const bool ok = held && v_at >= 0 && std::fabs(v_at - want) <= 0.5;
        arrived += ok;
        if (v_at >= 0)
            e2 += (v_at - want) * (v_at - want);
        if (!ok) {
            const xb_robot_action_state_t *s = loop.state(0, 0);
            printf("  pass %d over %.2f m: %s, arrived at %.2f m/s, ball at (%.2f, %.2f), %s %s\n", k,
                   std::hypot(mx - bx, my - by), held ? "held" : "NOT held", v_at, loop.world().ball().pos.x(),
                   loop.world().ball().pos.y(), s ? s->phase_name : "-", s ? s->reason : "");
        }
    }
    printf("PASS over 2-3 m to a mate in RECEIVE_PASS, to arrive at %.1f m/s, 20 runs: %d held by the mate, having "
           "arrived at %.1f +- 0.5 m/s (speed error RMS %.2f m/s)\n", want, arrived, want, std::sqrt(e2 / std::max(arrived, 1)));
    ck_assert_int_ge(arrived, 16);
}
END_TEST

int main()
{
    return run_suite("act_loop_ball",
                     {shoot_from_spots, shoot_moving_ball, receive_passes, line_defence_keeper, fetch_from_walls_and_corners,
                      pass_arrives_at_speed});
}
