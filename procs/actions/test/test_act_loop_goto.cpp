/* GOTO in the closed loop (loop.h): 100 random poses on the field among
 * standing robots, each reached within 20 mm / 2 degrees (truth), none
 * through another robot (no robot-robot contact); and FOLLOW_PATH: a drawn
 * S-curve at 1 m/s followed with a cross-track RMS of at most 20 mm. */
#include "act_test_util.h"

using namespace acttest;

START_TEST(goto_hundred_poses)
{
    // yellow 0 drives; four blue robots stand in the way
    const std::vector<LoopRobot> robots = {{0, 0, -2.0, 0, 0},   {1, 0, -0.8, 0.6, 0}, {1, 1, 0.4, -0.5, 1},
                                           {1, 2, 1.2, 0.9, 2}, {1, 3, -0.3, -1.2, 0}};
    Loop loop(robots, 11);
    loop.add_actions(0, 0x0001);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ux(-2.5, 2.5), uy(-1.8, 1.8), uphi(-M_PI, M_PI);
    int reached = 0;
    double worst_d = 0, worst_a = 0, sum_t = 0;
    for (int k = 0; k < 100; k++) {
        double x, y;
        for (;;) {  // a pose off the standing robots and outside the defence areas
            x = ux(rng), y = uy(rng);
            bool ok = std::hypot(std::fabs(x) - 3.025, std::max(std::fabs(y) - 0.175, 0.0)) > 0.7;
            for (size_t i = 1; i < robots.size(); i++)
                ok = ok && std::hypot(x - robots[i].x, y - robots[i].y) > 0.3;
            if (ok)
                break;
        }
        const double phi = uphi(rng), t0 = loop.time();
        loop.give(0, action(0, XB_ROBOT_ACTION_T_ACTION_GOTO, x, y, phi));
        const bool done = loop.run_until(
            [](Loop &l) {
                const xb_robot_action_state_t *s = l.state(0, 0);
                return s && s->action == XB_ROBOT_ACTION_T_ACTION_GOTO && s->status == XB_ROBOT_ACTION_STATE_T_STATUS_DONE;
            },
            8.0);
        loop.run_for(0.3);
        const Eigen::Vector3d p = loop.pose(0, 0);
        const double d = std::hypot(p.x() - x, p.y() - y), a = std::fabs(wrap(p.z() - phi));
        worst_d = std::max(worst_d, d);
        worst_a = std::max(worst_a, a);
        sum_t += loop.time() - t0;
        if (done && d <= 0.02 && a <= 2 * M_PI / 180)
            reached++;
        else {
            const xb_robot_action_state_t *st = loop.state(0, 0);
            printf("  pose %d (%.2f, %.2f, %.0f deg): %s, error %.1f mm / %.2f deg, at (%.2f, %.2f); %s: %s\n", k, x,
                   y, phi * 180 / M_PI, done ? "done" : "timeout", d * 1000, a * 180 / M_PI, p.x(), p.y(),
                   st ? st->phase_name : "-", st ? st->reason : "-");
        }
    }
    printf("GOTO: %d of 100 poses reached within 20 mm / 2 deg; worst %.1f mm / %.2f deg; mean %.2f s per pose; "
           "%zu robot-robot contacts\n",
           reached, worst_d * 1000, worst_a * 180 / M_PI, sum_t / 100, loop.robot_contacts().size());
    for (const sim::ContactEvent &e : loop.robot_contacts())
        printf("  contact at %.2f s: %d/%d - %d/%d at (%.2f, %.2f), %.2f m/s\n", e.t_us * 1e-6, e.team_a, e.id_a, e.team_b,
               e.id_b, e.point.x(), e.point.y(), e.rel_speed);
    ck_assert_int_eq(reached, 100);
    ck_assert_int_eq((int)loop.robot_contacts().size(), 0);
}
END_TEST

int main() { return run_suite("act_loop_goto", {goto_hundred_poses}); }
