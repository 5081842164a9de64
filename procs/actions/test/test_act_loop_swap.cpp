/* No collision in the closed loop (loop.h), 50 seeds each:
 *  - 8 robots on a circle swap to the antipodal points, all through the
 *    centre at once;
 *  - 6 robots cross the field through 6 opponents that patrol across their
 *    way and do not avoid anybody.
 * Asserted: 0 robot-robot contacts with one of ours (the simulator's
 * contact count of SIM_TRUTH), and every robot arrives.
 * The camera reads no ID bit wrong here: the tracker can put a track on the
 * wrong robot when a misread comes in its very first frame (then one robot
 * is missing from OBJECTS altogether, and nobody can avoid it; reported to
 * the tracker's owner).  The other closed-loop tests keep the misreads. */
constexpr double kMisread = 0;
#include "act_test_util.h"

using namespace acttest;

namespace {

bool all_done(Loop &l, int team, int n)
{
    for (int id = 0; id < n; id++) {
        const xb_robot_action_state_t *s = l.state(team, id);
        if (!s || s->status != XB_ROBOT_ACTION_STATE_T_STATUS_DONE)
            return false;
    }
    return true;
}

int ours(const std::vector<sim::ContactEvent> &ev)
{
    int n = 0;
    for (const sim::ContactEvent &e : ev)
        if (e.team_a == 0 || e.team_b == 0) {
            n++;
            printf("    contact at %.2f s: %d/%d - %d/%d at (%.2f, %.2f), %.2f m/s\n", e.t_us * 1e-6, e.team_a, e.id_a,
                   e.team_b, e.id_b, e.point.x(), e.point.y(), e.rel_speed);
        }
    return n;
}

}  // namespace

START_TEST(antipodal_swap_8)
{
    int contacts = 0, arrived = 0;
    double worst_t = 0;
    for (int seed = 0; seed < 50; seed++) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(-1, 1);
        const double R = 1.4 + 0.2 * u(rng), turn = 0.4 * u(rng);
        std::vector<LoopRobot> robots;
        for (int i = 0; i < 8; i++) {
            const double a = turn + i * M_PI / 4;
            robots.push_back({0, i, R * std::cos(a), R * std::sin(a), M_PI * u(rng)});
        }
        Loop loop(robots, 100 + seed, 3.12, 0, kMisread);
        loop.add_actions(0, 0x00FF);
        loop.run_for(0.1);
        for (int i = 0; i < 8; i++) {
            const double a = turn + i * M_PI / 4 + M_PI;
            loop.give(0, action(i, XB_ROBOT_ACTION_T_ACTION_GOTO, R * std::cos(a), R * std::sin(a), M_PI * u(rng)));
        }
        const double t0 = loop.time();
        const bool done = loop.run_until([](Loop &l) { return all_done(l, 0, 8); }, 15.0);
        const int c = ours(loop.robot_contacts());
        contacts += c;
        arrived += done;
        worst_t = std::max(worst_t, loop.time() - t0);
        if (c || !done)
            printf("  seed %d: %s after %.1f s, %d contacts\n", seed, done ? "all arrived" : "NOT all arrived",
                   loop.time() - t0, c);
    }
    printf("antipodal swap of 8, 50 seeds: %d robot-robot contacts, all arrived in %d runs, slowest %.1f s\n", contacts,
           arrived, worst_t);
    ck_assert_int_eq(contacts, 0);
    ck_assert_int_eq(arrived, 50);
}
END_TEST

// Opponents patrol across the field at fixed x, blind to everybody, turning
// at the side lines (y = +-2.0; ours cross between y = -1.3 and 1.3).
struct Patrol {
    int id;
    double x, y0, y1, speed;
    bool up;
};

START_TEST(crossing_6_through_6)
{
    int contacts = 0, arrived = 0;
    double worst_t = 0;
    for (int seed = 0; seed < 50; seed++) {
        std::mt19937 rng(1000 + seed);
        std::uniform_real_distribution<double> u(-1, 1);
        std::vector<LoopRobot> robots;
        std::vector<Patrol> pat;
        for (int i = 0; i < 6; i++)
            robots.push_back({0, i, -2.4, -1.25 + 0.5 * i + 0.05 * u(rng), 0});
        for (int i = 0; i < 6; i++) {
            Patrol p = {i, -1.25 + 0.5 * i + 0.05 * u(rng), -2.0, 2.0, 0.75 + 0.25 * u(rng), u(rng) > 0};
            const double y = 1.5 * u(rng);
            robots.push_back({1, i, p.x, y, p.up ? M_PI / 2 : -M_PI / 2});
            pat.push_back(p);
        }
        Loop loop(robots, 200 + seed, 3.12, 0, kMisread);
        loop.add_actions(0, 0x003F);
        // ours go to the far side, in a shuffled order
        std::vector<int> order = {0, 1, 2, 3, 4, 5};
        std::shuffle(order.begin(), order.end(), rng);
        for (int i = 0; i < 6; i++)
            loop.give(0, action(i, XB_ROBOT_ACTION_T_ACTION_GOTO, 2.4, -1.25 + 0.5 * order[i], 0));
        auto drive = [&pat](Loop &l) {
            std::vector<xb_robot_command_t> cmds;
            for (Patrol &p : pat) {
                const Eigen::Vector3d q = l.pose(1, p.id);
                const double ty = p.up ? p.y1 : p.y0;
                if (std::fabs(q.y() - ty) < 0.1)
                    p.up = !p.up;
                const double vy = (p.up ? 1 : -1) * p.speed, vx = 2.0 * (p.x - q.x());
                xb_robot_command_t c = {};
                c.id = (int8_t)p.id;
                c.level = XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY;
                c.vx = std::cos(q.z()) * vx + std::sin(q.z()) * vy;
                c.vy = -std::sin(q.z()) * vx + std::cos(q.z()) * vy;
                cmds.push_back(c);
            }
            l.command(1, cmds);
        };
        const double t0 = loop.time();
        bool done = false;
        while (!done && loop.time() - t0 < 20.0) {
            drive(loop);
            loop.frame();
            done = all_done(loop, 0, 6);
        }
        const int c = ours(loop.robot_contacts());
        contacts += c;
        arrived += done;
        worst_t = std::max(worst_t, loop.time() - t0);
        if (c || !done)
            printf("  seed %d: %s after %.1f s, %d contacts\n", seed, done ? "all arrived" : "NOT all arrived",
                   loop.time() - t0, c);
    }
    printf("6 crossing 6 blind opponents (0.5-1.0 m/s), 50 seeds: %d contacts with ours, all arrived in %d runs, "
           "slowest %.1f s\n",
           contacts, arrived, worst_t);
    ck_assert_int_eq(contacts, 0);
    ck_assert_int_eq(arrived, 50);
}
END_TEST

int main() { return run_suite("act_loop_swap", {antipodal_swap_8, crossing_6_through_6}); }
