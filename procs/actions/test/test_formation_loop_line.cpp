/* A line of 5 in the closed loop: the head drives FOLLOW_PATH along an
 * S-curve (3.2 m long, +-0.46 m, tangent to the line at both ends) at 0.8 m/s; the four others follow its
 * trace.  From SIM_TRUTH: every member's distance from the head's real path
 * (RMS <= 30 mm), the spacing of neighbours (within 30 mm of the 0.4 m
 * bond distance), no contact.  Then the line is switched to a block (a
 * stored formation after the other, §4.7.6): the masks move to the block's
 * places and the robots reach them. */
#include "formation_loop_util.h"

using namespace acttest;
using namespace fmtest;

namespace {

double to_polyline(const std::vector<Eigen::Vector2d> &p, Eigen::Vector2d q)
{
    double best = 1e9;
    for (size_t i = 0; i + 1 < p.size(); i++) {
        const Eigen::Vector2d d = p[i + 1] - p[i];
        if (d.squaredNorm() < 1e-12)
            continue;
        const double u = std::clamp((q - p[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
        best = std::min(best, (p[i] + u * d - q).norm());
    }
    return best;
}

}  // namespace

START_TEST(line_follows_s_curve_then_block)
{
    const int ids[5] = {0, 1, 2, 3, 4};
    const double sp = 0.4, xh = -1.2, y0 = -1.0;  // clear of the defence areas
    std::vector<LoopRobot> robots;
    for (int i = 0; i < 5; i++)
        robots.push_back({0, i, xh - i * sp, y0, 0});
    Loop loop(robots, 31);
    fm_set_t fs;
    act_core_t *core = with_formations(loop, 0x001F, &fs);
    char why[160];
    ck_assert_int_eq(fm_set_group(&fs, core, "line5", FM_LINE, FM_TEMPLATE_LINE, 5, ids, sp, why, sizeof why), 0);
    fm_entry_t *e = &fs.e[0];
    ck_assert_int_eq(e->f.structure, FM_LINE);
    loop.run_for(0.5);
    // the S-curve from the head's place
    std::vector<double> px, py;
    for (int i = 0; i <= 400; i++) {
        const double x = xh + 3.2 * i / 400;
        px.push_back(x);
        const double u = (x - xh) / 3.2;  // an S that leaves and ends along the line's axis
        py.push_back(y0 + 0.6 * std::sin(2 * M_PI * u) * std::sin(M_PI * u));
    }
    act_path_t path = {};
    act_path_set(&path, px.data(), py.data(), (int)px.size(), 0);
    act_action_t a = {};
    a.code = XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH;
    a.n_params = 2;
    a.p[0] = 0, a.p[1] = 0.8;
    ck_assert_int_eq(fm_set_move(&fs, core, e->f.virtual_id, &a, &path, why, sizeof why), 0);
    act_path_free(&path);
    std::vector<Eigen::Vector2d> head;
    std::vector<double> lateral, spacing;
    double top = 0;
    const bool done = loop.run_until(
        [&](Loop &l) {
            const Eigen::Vector2d h = l.pose(0, 0).head<2>();
            if (head.empty() || (h - head.back()).norm() > 0.005)
                head.push_back(h);
            top = std::max(top, l.velocity(0, 0).head<2>().norm());
            for (int i = 1; i < 5; i++) {
                const Eigen::Vector2d q = l.pose(0, i).head<2>(), pre = l.pose(0, i - 1).head<2>();
                if (q.x() > xh + 0.1) {  // on the head's S-curve, not on the straight start
                    lateral.push_back(to_polyline(head, q));
                    spacing.push_back((q - pre).norm() - sp);
                }
            }
            const xb_robot_action_state_t *s = l.state(0, 0);
            return s && s->action == XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH &&
                   s->status == XB_ROBOT_ACTION_STATE_T_STATUS_DONE && l.velocity(0, 4).head<2>().norm() < 0.05;
        },
        15.0);
    printf("LINE of 5 on an S-curve at 0.8 m/s: lateral deviation from the head's path RMS %.1f mm (worst %.1f, "
           "<= 30 RMS); spacing error RMS %.1f mm, worst %.1f mm (bond 0.4 m, <= 30); head top speed %.2f m/s; %s; "
           "%zu contacts\n",
           rms(lateral) * 1000, maxabs(lateral) * 1000, rms(spacing) * 1000, maxabs(spacing) * 1000, top,
           done ? "done" : "NOT done", loop.robot_contacts().size());
    print_contacts(loop);
    ck_assert(done);
    ck_assert_int_gt((int)lateral.size(), 400);
    ck_assert_double_le(rms(lateral), 0.030);
    ck_assert_double_le(maxabs(spacing), 0.030);
    ck_assert_double_gt(top, 0.6);
    ck_assert_int_eq((int)loop.robot_contacts().size(), 0);

    // switching: the same robots as a block from a wedge template (the next stored formation)
    ck_assert_int_eq(fm_set_dissolve(&fs, core, e->f.virtual_id), 0);
    ck_assert_int_eq(fm_set_group(&fs, core, "wedge5", FM_BLOCK, FM_TEMPLATE_WEDGE, 5, ids, 0.5, why, sizeof why), 0);
    fm_entry_t *b = fm_set_find_name(&fs, "wedge5");
    ck_assert_ptr_nonnull(b);
    loop.run_for(5.0);
    double worst = 0;
    for (int i = 0; i < 5; i++) {
        const Eigen::Vector2d q = loop.pose(0, b->f.id[i]).head<2>();  // the places go to the nearest robots
        worst = std::max(worst, (q - Eigen::Vector2d(b->m.mask[i].x, b->m.mask[i].y)).norm());
    }
    printf("switch line -> wedge block: worst member-to-mask %.1f mm after 5 s; %zu contacts\n", worst * 1000,
           loop.robot_contacts().size());
    ck_assert_double_le(worst, 0.03);
    ck_assert_int_eq((int)loop.robot_contacts().size(), 0);
}
END_TEST

int main() { return run_suite("formation_loop_line", {line_follows_s_curve_then_block}); }
