/* A rout of 5 through an obstacle field in the closed loop (Abb. 4.15):
 * 6 standing robots and 2 moving ones (the other team's actions driving
 * GOTO back and forth across the way) between the start and the goal 4.0 m
 * on.  From SIM_TRUTH: no robot-robot contact; after the last member is
 * clear of the obstacles the constellation is back (every member within
 * 50 mm of a place of the stored shape) within 2 s; at the end no member is
 * stuck (each mask within its distance limit, each robot at its mask).
 * Two layouts of the standing robots. */
#include "formation_loop_util.h"

using namespace acttest;
using namespace fmtest;

static void rout_run(int layout, double *restore_s, double *worst_end)
{
    const int ids[5] = {0, 1, 2, 3, 4};
    fm_formation_t tmpl;
    char why[160];
    std::vector<LoopRobot> robots = on_template(FM_TEMPLATE_WEDGE, 5, 0.5, -2.3, 0, &tmpl);
    // six standing obstacles (blue 0..5) in the way, two moving ones (blue 6, 7)
    const double layouts[2][6][2] = {{{-1.0, 0.05}, {-0.6, -0.55}, {-0.3, 0.6}, {0.3, -0.1}, {0.7, 0.45}, {1.0, -0.6}},
                                     {{-1.1, -0.3}, {-0.8, 0.4}, {-0.1, 0.0}, {0.4, 0.7}, {0.5, -0.5}, {1.1, 0.15}}};
    for (int k = 0; k < 6; k++)
        robots.push_back({1, k, layouts[layout][k][0] - 0.3, layouts[layout][k][1], 0});
    robots.push_back({1, 6, -0.6, -1.6, M_PI / 2});
    robots.push_back({1, 7, 0.5, 1.6, -M_PI / 2});
    Loop loop(robots, 41 + layout);
    loop.add_actions(1, 0x00C0);
    fm_set_t fs;
    act_core_t *core = with_formations(loop, 0x001F, &fs);
    ck_assert_int_eq(fm_set_group(&fs, core, "rout5", FM_ROUT, FM_TEMPLATE_WEDGE, 5, ids, 0.5, why, sizeof why), 0);
    fm_entry_t *e = &fs.e[0];
    e->f.speed = 0.8;  // translation at 0.48 m/s
    loop.run_for(1.0);
    act_action_t go = {};
    go.code = XB_ROBOT_ACTION_T_ACTION_GOTO;
    go.tx = e->m.virt.x + 4.0, go.ty = e->m.virt.y, go.tphi = 0;
    ck_assert_int_eq(fm_set_move(&fs, core, 16, &go, nullptr, why, sizeof why), 0);
    // the moving obstacles cross the way at 0.6 m/s, back and forth
    int leg[2] = {0, 0};
    auto cross = [&](Loop &l, int k) {
        const int id = 6 + k;
        const double y = l.pose(1, id).y(), x = k ? 0.5 : -0.6;
        const double ty = (leg[k] % 2 == 0) == (k == 0) ? 1.6 : -1.6;
        if (std::fabs(y - ty) < 0.05 || leg[k] == 0) {
            leg[k]++;
            std::vector<double> p = {0.6, 0.05, 0.1};
            l.give(1, action(id, XB_ROBOT_ACTION_T_ACTION_GOTO, x, (leg[k] % 2 == 0) == (k == 0) ? 1.6 : -1.6,
                             (k ? -1 : 1) * M_PI / 2, &p));
        }
    };
    double t_clear = -1, t_back = -1;
    bool was_near = true;
    auto near_obstacle = [&](Loop &l) {
        for (int i = 0; i < 5; i++)
            for (int k = 0; k < 8; k++)
                if ((l.pose(0, i).head<2>() - l.pose(1, k).head<2>()).norm() < 0.45)
                    return true;
        return false;
    };
    // constellation back: each robot within 50 mm of some place of the shape (the rout may swap places)
    auto in_shape = [&](Loop &l) {
        for (int i = 0; i < 5; i++) {
            double best = 1e9;
            for (int k = 0; k < 5; k++) {
                const fm_state_t p = fm_place(&e->f, &e->m.virt, k);
                best = std::min(best, (l.pose(0, i).head<2>() - Eigen::Vector2d(p.x, p.y)).norm());
            }
            if (best > 0.05)
                return false;
        }
        return true;
    };
    int swaps = 0, prev_place[5] = {0, 1, 2, 3, 4};
    double deformed = 0, closest = 1e9;  // the masks' greatest distance from their places; members to obstacles
    const bool arrived = loop.run_until(
        [&](Loop &l) {
            cross(l, 0), cross(l, 1);
            for (int i = 0; i < 5; i++) {
                swaps += e->m.place[i] != prev_place[i];
                prev_place[i] = e->m.place[i];
            }
            for (int i = 0; i < 5; i++) {
                const fm_state_t p = fm_place(&e->f, &e->m.virt, e->m.place[i]);
                deformed = std::max(deformed, std::hypot(e->m.mask[i].x - p.x, e->m.mask[i].y - p.y));
                for (int k = 0; k < 8; k++)
                    closest = std::min(closest, (l.pose(0, i).head<2>() - l.pose(1, k).head<2>()).norm());
            }
            const bool near = near_obstacle(l);
            if (near)
                t_clear = -1, t_back = -1;
            else if (was_near)
                t_clear = l.time();
            was_near = near;
            if (!near && t_clear > 0 && t_back < 0 && in_shape(l))
                t_back = l.time();
            return e->move == FM_MOVE_NONE && t_back > 0 && e->m.virt.x > 1.5;
        },
        25.0);
    loop.run_for(1.0, [&](Loop &l) { cross(l, 0), cross(l, 1); });
    double worst_mask = 0, worst_robot = 0;
    for (int i = 0; i < 5; i++) {
        const fm_state_t p = fm_place(&e->f, &e->m.virt, e->m.place[i]);
        worst_mask = std::max(worst_mask, std::hypot(e->m.mask[i].x - p.x, e->m.mask[i].y - p.y));
        worst_robot = std::max(worst_robot, (loop.pose(0, e->f.id[i]).head<2>() -
                                             Eigen::Vector2d(e->m.mask[i].x, e->m.mask[i].y)).norm());
    }
    *restore_s = t_back - t_clear;
    *worst_end = worst_robot;
    printf("rout layout %d: %s at %.1f s; clear of the obstacles at %.1f s, constellation back %.2f s later; "
           "%d place changes; masks deformed up to %.0f mm; closest member-obstacle %.0f mm; at the end masks within %.0f mm of their places (limit %.0f), robots within %.1f mm of "
           "their masks; %zu contacts\n",
           layout, arrived ? "arrived" : "NOT arrived", loop.time(), t_clear, t_back - t_clear, swaps / 2,
           deformed * 1000, closest * 1000, worst_mask * 1000, e->f.limit * 1000, worst_robot * 1000, loop.robot_contacts().size());
    print_contacts(loop);
    ck_assert(arrived);
    ck_assert_double_gt(deformed, 0.15);  // the obstacles were in the way: the rout gave way
    ck_assert_int_eq((int)loop.robot_contacts().size(), 0);
    ck_assert_double_le(t_back - t_clear, 2.0);
    ck_assert_double_le(worst_mask, e->f.limit);
    ck_assert_double_le(worst_robot, 0.03);
}

START_TEST(rout_through_obstacles)
{
    double worst_restore = 0, worst_end = 0;
    for (int layout = 0; layout < 2; layout++) {
        double r, w;
        rout_run(layout, &r, &w);
        worst_restore = std::max(worst_restore, r), worst_end = std::max(worst_end, w);
    }
    printf("ROUT of 5 through 6 standing + 2 moving robots, 2 layouts: 0 contacts; constellation back within "
           "%.2f s of the last obstacle (<= 2); end error %.1f mm\n",
           worst_restore, worst_end * 1000);
}
END_TEST

int main() { return run_suite("formation_loop_rout", {rout_through_obstacles}); }
