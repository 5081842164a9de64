/* A block of 5 in the closed loop (simulator with firmware, tracker, radio
 * logic, the actions core with its formations): the virtual object drives
 * 3 m and turns 90 degrees; every member's truth (SIM_TRUTH) is compared
 * with its mask at the same instant: RMS <= 30 mm while moving, <= 10 mm
 * at rest; the shape's inner distances (truth) within 20 mm of the
 * template's; no robot-robot contact. Three seeds of camera noise. */
#include "formation_loop_util.h"

using namespace acttest;
using namespace fmtest;

static void block_run(uint64_t seed, double *out_move, double *out_rest, double *out_inner, double *out_top)
{
    const int ids[5] = {0, 1, 2, 3, 4};
    fm_formation_t tmpl;
    char why[160];
    const std::vector<LoopRobot> robots = on_template(FM_TEMPLATE_GRID, 5, 0.45, -1.5, 0.2, &tmpl);
    Loop loop(robots, seed);
    fm_set_t fs;
    act_core_t *core = with_formations(loop, 0x001F, &fs);
    ck_assert_int_eq(fm_set_group(&fs, core, "block5", FM_BLOCK, FM_TEMPLATE_GRID, 5, ids, 0.45, why, sizeof why), 0);
    fm_entry_t *e = &fs.e[0];
    Recorder rec;
    loop.run_for(1.5, [&](Loop &) { rec.add(loop, core, e); });
    act_action_t go = {};
    go.code = XB_ROBOT_ACTION_T_ACTION_GOTO;
    go.tx = e->m.virt.x + 3.0, go.ty = e->m.virt.y, go.tphi = M_PI / 2;
    ck_assert_int_eq(fm_set_move(&fs, core, 16, &go, nullptr, why, sizeof why), 0);
    std::vector<double> inner;
    double top = 0;
    auto measure = [&](Loop &l) {
        rec.add(loop, core, e);
        Eigen::Vector2d p[5];
        for (int i = 0; i < 5; i++) {
            p[i] = l.pose(0, i).head<2>();
            top = std::max(top, l.velocity(0, i).head<2>().norm());
        }
        for (int i = 0; i < 5; i++)
            for (int j = i + 1; j < 5; j++)
                inner.push_back((p[i] - p[j]).norm() - std::hypot(tmpl.base[i].x - tmpl.base[j].x,
                                                                  tmpl.base[i].y - tmpl.base[j].y));
    };
    const double t_go = loop.time();
    const bool arrived = loop.run_until(
        [&](Loop &l) {
            measure(l);
            return e->move == FM_MOVE_NONE;
        },
        15.0);
    const double t_stop = loop.time();
    loop.run_for(1.5, [&](Loop &) { rec.add(loop, core, e); });  // settle
    const double t_rest = loop.time();
    loop.run_for(1.0, [&](Loop &l) { measure(l); });
    const std::vector<double> err_move = rec.errors(5, t_go, t_stop), err_rest = rec.errors(5, t_rest, 1e9);
    const Eigen::Vector3d q = loop.pose(0, 0);
    Eigen::Vector2d centroid(0, 0);
    for (int i = 0; i < 5; i++)
        centroid += loop.pose(0, i).head<2>() / 5;
    const double to_goal = (centroid - Eigen::Vector2d(go.tx, go.ty)).norm();
    printf("block seed %llu: %s in %.1f s; member-to-mask RMS moving %.1f mm (worst %.1f), at rest %.1f mm "
           "(worst %.1f); inner distances worst %.1f mm; top member speed %.2f m/s; heading of 0 %.1f deg; centroid %.1f mm "
           "from the goal; %zu contacts\n",
           (unsigned long long)seed, arrived ? "arrived" : "NOT arrived", loop.time(), rms(err_move) * 1000,
           maxabs(err_move) * 1000, rms(err_rest) * 1000, maxabs(err_rest) * 1000, maxabs(inner) * 1000, top,
           q.z() * 180 / M_PI, to_goal * 1000, loop.robot_contacts().size());
    print_contacts(loop);
    ck_assert(arrived);
    ck_assert_double_le(to_goal, 0.01);  // it did go the 3 m
    ck_assert_int_eq((int)loop.robot_contacts().size(), 0);
    ck_assert_double_lt(std::fabs(wrap(q.z() - M_PI / 2)), 3 * M_PI / 180);
    *out_move = rms(err_move), *out_rest = rms(err_rest), *out_inner = maxabs(inner), *out_top = top;
}

START_TEST(block_translate_and_turn)
{
    double worst_move = 0, worst_rest = 0, worst_inner = 0;
    for (uint64_t seed : {3, 4, 5}) {
        double mv, rs, in, top;
        block_run(seed, &mv, &rs, &in, &top);
        worst_move = std::max(worst_move, mv), worst_rest = std::max(worst_rest, rs);
        worst_inner = std::max(worst_inner, in);
        ck_assert_double_gt(top, 0.7);   // it did move at about the speed asked
        ck_assert_double_le(top, 1.15);  // ... and the members stayed near 1 m/s
    }
    printf("BLOCK of 5, 3 m + 90 deg, 3 seeds: mask error RMS moving %.1f mm (<= 30), at rest %.1f mm (<= 10); "
           "inner distances within %.1f mm (<= 20)\n",
           worst_move * 1000, worst_rest * 1000, worst_inner * 1000);
    ck_assert_double_le(worst_move, 0.030);
    ck_assert_double_le(worst_rest, 0.010);
    ck_assert_double_le(worst_inner, 0.020);
}
END_TEST

// Nesting (Abb. 4.13): two blocks of two robots are the members of a third
// block; its virtual object drives 1.5 m and turns 90 degrees, and the four
// robots keep their masks and the whole shape.
START_TEST(formation_of_formations)
{
    const std::vector<LoopRobot> robots = {
        {0, 0, -1.5 + 0.225, 0.5, 0}, {0, 1, -1.5 - 0.225, 0.5, 0}, {0, 2, -1.5 + 0.225, -0.5, 0}, {0, 3, -1.5 - 0.225, -0.5, 0}};
    Loop loop(robots, 8);
    fm_set_t fs;
    act_core_t *core = with_formations(loop, 0x000F, &fs);
    char why[160];
    const int ids_a[2] = {0, 1}, ids_b[2] = {2, 3}, ids_ab[2] = {16, 17};
    ck_assert_int_eq(fm_set_group(&fs, core, "A", FM_BLOCK, FM_TEMPLATE_LINE, 2, ids_a, 0.45, why, sizeof why), 0);
    ck_assert_int_eq(fm_set_group(&fs, core, "B", FM_BLOCK, FM_TEMPLATE_LINE, 2, ids_b, 0.45, why, sizeof why), 0);
    ck_assert_int_eq(fm_set_group(&fs, core, "AB", FM_BLOCK, -1, 2, ids_ab, 0, why, sizeof why), 0);
    fm_entry_t *a = fm_set_find(&fs, 16), *b = fm_set_find(&fs, 17), *ab = fm_set_find(&fs, 18);
    ck_assert_ptr_nonnull(ab);
    ck_assert_int_eq(a->parent, 18);
    act_action_t go = {};
    go.code = XB_ROBOT_ACTION_T_ACTION_GOTO;
    ck_assert_int_eq(fm_set_move(&fs, core, 16, &go, nullptr, why, sizeof why), -1);  // A moves with AB
    ck_assert_ptr_nonnull(strstr(why, "moves with formation 18"));
    Recorder ra, rb;
    loop.run_for(1.0, [&](Loop &) { ra.add(loop, core, a), rb.add(loop, core, b); });
    go.tx = ab->m.virt.x + 1.5, go.ty = ab->m.virt.y, go.tphi = M_PI / 2;
    ck_assert_int_eq(fm_set_move(&fs, core, 18, &go, nullptr, why, sizeof why), 0);
    Eigen::Vector2d p0[4];
    for (int i = 0; i < 4; i++)
        p0[i] = loop.pose(0, i).head<2>();
    std::vector<double> inner;
    const double t_go = loop.time();
    const bool arrived = loop.run_until(
        [&](Loop &l) {
            ra.add(l, core, a), rb.add(l, core, b);
            for (int i = 0; i < 4; i++)
                for (int j = i + 1; j < 4; j++)
                    inner.push_back((l.pose(0, i) - l.pose(0, j)).head<2>().norm() - (p0[i] - p0[j]).norm());
            return ab->move == FM_MOVE_NONE;
        },
        10.0);
    const double t_stop = loop.time();
    loop.run_for(1.5, [&](Loop &l) { ra.add(l, core, a), rb.add(l, core, b); });
    std::vector<double> moving = ra.errors(2, t_go, t_stop), m2 = rb.errors(2, t_go, t_stop);
    moving.insert(moving.end(), m2.begin(), m2.end());
    std::vector<double> rest = ra.errors(2, t_stop + 1.0, 1e9), r2 = rb.errors(2, t_stop + 1.0, 1e9);
    rest.insert(rest.end(), r2.begin(), r2.end());
    xb_formation_t msg;
    ck_assert(fm_set_message(&fs, (int)(a - fs.e), 0, true, &msg));
    printf("NESTED block of 2 blocks of 2, 1.5 m + 90 deg: %s; member-to-mask RMS moving %.1f mm (worst %.1f), at "
           "rest %.1f mm; inner distances of the 4 within %.1f mm; A's parent_id %d; %zu contacts\n",
           arrived ? "arrived" : "NOT arrived", rms(moving) * 1000, maxabs(moving) * 1000, rms(rest) * 1000,
           maxabs(inner) * 1000, msg.parent_id, loop.robot_contacts().size());
    print_contacts(loop);
    ck_assert(arrived);
    ck_assert_int_eq(msg.parent_id, 18);
    ck_assert_double_le(rms(moving), 0.030);
    ck_assert_double_le(rms(rest), 0.010);
    ck_assert_double_le(maxabs(inner), 0.020);
    ck_assert_double_lt(std::fabs(wrap(loop.pose(0, 0).z() - M_PI / 2)), 3 * M_PI / 180);
    ck_assert_int_eq((int)loop.robot_contacts().size(), 0);
}
END_TEST

int main() { return run_suite("formation_loop_block", {block_translate_and_turn, formation_of_formations}); }
