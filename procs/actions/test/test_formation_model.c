/* The formation model with numbers: templates and pivots (eq. 4.3), polar
 * bonds (fixed and free parameters, references to the virtual object, a
 * member and a member's mask), rigid mask velocities, validation (cycle,
 * missing member, two ids), the line's trace (masks on the head's path at
 * the bond distance) and the rout (obstacle left by the shortest way, drift
 * back, distance limit, place swap). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "formation_model.h"
#include "formation_structures.h"
#include "xb_check.h"

#define EPS 1e-9

static const int ids5[5] = {0, 1, 2, 3, 4};

START_TEST(templates_and_pivots)
{
    fm_formation_t f;
    char why[160];
    fm_init(&f, "t", FM_BLOCK, 16);
    ck_assert_int_eq(fm_base_from_template(&f, FM_TEMPLATE_LINE, 5, ids5, 0.4, why, sizeof why), 0);
    const double want[5] = {0.8, 0.4, 0, -0.4, -0.8}; /* centred on the centroid */
    for (int i = 0; i < 5; i++) {
        ck_assert_double_eq_tol(f.base[i].x, want[i], EPS);
        ck_assert_double_eq_tol(f.base[i].y, 0, EPS);
    }
    ck_assert_int_eq(fm_base_from_template(&f, FM_TEMPLATE_CIRCLE, 6, (int[]){0, 1, 2, 3, 4, 5}, 0.5, why, sizeof why),
                     0);
    for (int i = 0; i < 6; i++) /* hexagon: radius = side */
        ck_assert_double_eq_tol(hypot(f.base[i].x, f.base[i].y), 0.5, 1e-9);
    ck_assert_int_eq(fm_base_from_template(&f, FM_TEMPLATE_WEDGE, 3, ids5, 0.5, why, sizeof why), 0);
    ck_assert_double_eq_tol(hypot(f.base[1].x - f.base[0].x, f.base[1].y - f.base[0].y), 0.5, 1e-9);
    ck_assert_int_eq(fm_base_from_template(&f, FM_TEMPLATE_GRID, 4, ids5, 0.5, why, sizeof why), 0);
    ck_assert_double_eq_tol(hypot(f.base[3].x - f.base[0].x, f.base[3].y - f.base[0].y), 0.5 * M_SQRT2, 1e-9);
    ck_assert_int_eq(fm_base_from_template(&f, FM_TEMPLATE_LINE, 5, ids5, 0.1, why, sizeof why), -1);

    /* three robots at x = 0, 1, 4: centroid 5/3, box centre 2, member 2 at 4 */
    fm_robots_t r = {0};
    const double xs[3] = {0, 1, 4};
    for (int i = 0; i < 3; i++)
        r.valid[i] = true, r.pose[i] = (fm_state_t){xs[i], 1, 0, 0, 0, 0};
    f.n = 3;
    double px, py;
    f.pivot = FM_PIVOT_CENTROID;
    ck_assert(fm_pivot(&f, &r, &px, &py));
    ck_assert_double_eq_tol(px, 5.0 / 3, EPS);
    ck_assert_double_eq_tol(py, 1, EPS);
    f.pivot = FM_PIVOT_BBOX;
    fm_pivot(&f, &r, &px, &py);
    ck_assert_double_eq_tol(px, 2, EPS);
    f.pivot = FM_PIVOT_MEMBER, f.pivot_member = 2;
    fm_pivot(&f, &r, &px, &py);
    ck_assert_double_eq_tol(px, 4, EPS);
    r.valid[0] = false; /* a robot not seen is left out: centroid of 1 and 4 */
    f.pivot = FM_PIVOT_CENTROID;
    fm_pivot(&f, &r, &px, &py);
    ck_assert_double_eq_tol(px, 2.5, EPS);
}
END_TEST

START_TEST(places_to_the_nearest_robots)
{
    /* a line template of 3 (places x = +0.5, 0, -0.5) for robots standing at x = -0.5, 0, +0.5:
     * the assignment reverses them rather than cross */
    fm_formation_t f;
    char why[160];
    fm_init(&f, "a", FM_BLOCK, 16);
    ck_assert_int_eq(fm_base_from_template(&f, FM_TEMPLATE_LINE, 3, ids5, 0.5, why, sizeof why), 0);
    fm_bonds_for_structure(&f);
    fm_robots_t r = {0};
    for (int i = 0; i < 3; i++)
        r.valid[i] = true, r.pose[i] = (fm_state_t){-0.5 + 0.5 * i, 0.1, 0, 0, 0, 0};
    const fm_pose_t v = {0, 0, 0};
    fm_assign_places(&f, &v, &r);
    ck_assert_int_eq(f.id[0], 2);
    ck_assert_int_eq(f.id[1], 1);
    ck_assert_int_eq(f.id[2], 0);
    /* a line keeps its order (its chain) */
    fm_formation_t l;
    fm_init(&l, "l", FM_LINE, 17);
    fm_base_from_template(&l, FM_TEMPLATE_LINE, 3, ids5, 0.5, why, sizeof why);
    fm_bonds_for_structure(&l);
    fm_assign_places(&l, &v, &r);
    ck_assert_int_eq(l.id[0], 0);
}
END_TEST

START_TEST(block_bonds_and_masks)
{
    fm_formation_t f;
    char why[160];
    fm_init(&f, "b", FM_BLOCK, 16);
    fm_base_from_template(&f, FM_TEMPLATE_LINE, 5, ids5, 0.4, why, sizeof why);
    fm_bonds_for_structure(&f);
    ck_assert_int_eq(fm_validate(&f, why, sizeof why), 0);
    ck_assert_double_eq_tol(f.bond[0].distance, 0.8, EPS);
    ck_assert_double_eq_tol(f.bond[0].angle, 0, EPS);
    ck_assert_double_eq_tol(fabs(f.bond[4].angle), M_PI, EPS);
    ck_assert_int_eq(f.bond[0].free, 0);
    /* the virtual object at (1, 2), heading 90 deg, turning at 1 rad/s, moving 0.5 m/s in x */
    fm_state_t v = {1, 2, M_PI / 2, 0.5, 0, 1}, mask[FM_MAX_MEMBERS];
    fm_robots_t r = {0};
    fm_masks_from_bonds(&f, &v, &r, mask);
    ck_assert_double_eq_tol(mask[0].x, 1, 1e-9);
    ck_assert_double_eq_tol(mask[0].y, 2.8, 1e-9);
    ck_assert_double_eq_tol(mask[0].phi, M_PI / 2, 1e-9);
    ck_assert_double_eq_tol(mask[4].y, 1.2, 1e-9);
    ck_assert_double_eq_tol(mask[0].vx, 0.5 - 0.8, 1e-9); /* v + omega x r: r = (0, 0.8) */
    ck_assert_double_eq_tol(mask[0].vy, 0, 1e-9);
    /* inner distances of the block are kept under any pose */
    for (int i = 1; i < 5; i++)
        ck_assert_double_eq_tol(hypot(mask[i].x - mask[i - 1].x, mask[i].y - mask[i - 1].y), 0.4, 1e-9);

    /* from current poses: the masks at the virtual pose are the poses */
    const fm_pose_t poses[3] = {{0.3, -0.2, 0.1}, {1.1, 0.4, -0.5}, {-0.6, 0.9, 2.0}};
    fm_pose_t vp;
    ck_assert_int_eq(fm_base_from_poses(&f, 3, ids5, poses, 0.7, &vp, why, sizeof why), 0);
    fm_bonds_for_structure(&f);
    ck_assert_double_eq_tol(vp.x, 0.8 / 3, 1e-9);
    fm_state_t v2 = {vp.x, vp.y, vp.phi, 0, 0, 0};
    fm_masks_from_bonds(&f, &v2, &r, mask);
    for (int i = 0; i < 3; i++) {
        ck_assert_double_eq_tol(mask[i].x, poses[i].x, 1e-9);
        ck_assert_double_eq_tol(mask[i].y, poses[i].y, 1e-9);
        ck_assert_double_eq_tol(fm_wrap(mask[i].phi - poses[i].phi), 0, 1e-9);
    }
}
END_TEST

START_TEST(chains_trees_and_free_parameters)
{
    fm_formation_t f;
    char why[160];
    fm_init(&f, "tree", FM_BLOCK, 17);
    f.n = 3;
    f.id[0] = 5, f.id[1] = 6, f.id[2] = 7;
    /* 5 on the virtual object, 6 on 5's mask, 7 on robot 6 itself */
    f.bond[0] = (fm_bond_t){FM_REF_VIRTUAL, -1, 0, 1.0, 0, 0};
    f.bond[1] = (fm_bond_t){FM_REF_MASK, 5, M_PI / 2, 0.5, M_PI / 2, 0};
    f.bond[2] = (fm_bond_t){FM_REF_MEMBER, 6, 0, 0.3, 0, FM_FREE_ANGLE};
    ck_assert_int_eq(fm_validate(&f, why, sizeof why), 0);
    fm_state_t v = {0, 0, 0, 0, 0, 0}, mask[FM_MAX_MEMBERS];
    fm_robots_t r = {0};
    r.valid[6] = r.valid[7] = true;
    r.pose[6] = (fm_state_t){2, 0, 0, 0, 0, 0};
    r.pose[7] = (fm_state_t){2, -1, 0, 0, 0, 0}; /* 7 below 6: free angle -> bearing -90 deg kept */
    fm_masks_from_bonds(&f, &v, &r, mask);
    ck_assert_double_eq_tol(mask[0].x, 1.0, 1e-9);
    ck_assert_double_eq_tol(mask[1].x, 1.0, 1e-9);
    ck_assert_double_eq_tol(mask[1].y, 0.5, 1e-9);
    ck_assert_double_eq_tol(mask[1].phi, M_PI / 2, 1e-9);
    ck_assert_double_eq_tol(mask[2].x, 2.0, 1e-9); /* from the robot 6, not its mask */
    ck_assert_double_eq_tol(mask[2].y, -0.3, 1e-9);
    r.valid[6] = false; /* robot 6 gone: its mask stands in */
    fm_masks_from_bonds(&f, &v, &r, mask);
    ck_assert_double_eq_tol(hypot(mask[2].x - 1.0, mask[2].y - 0.5), 0.3, 1e-9);

    /* bad bonds */
    fm_formation_t g = f;
    g.bond[0] = (fm_bond_t){FM_REF_MASK, 7, 0, 1, 0, 0}; /* 5 -> 7 -> 6 -> 5 */
    ck_assert_int_eq(fm_validate(&g, why, sizeof why), -1);
    ck_assert_ptr_nonnull(strstr(why, "cycle"));
    g = f;
    g.bond[2].ref_id = 9;
    ck_assert_int_eq(fm_validate(&g, why, sizeof why), -1);
    ck_assert_ptr_nonnull(strstr(why, "not a member"));
    g = f;
    g.id[2] = 5;
    ck_assert_int_eq(fm_validate(&g, why, sizeof why), -1);
    g = f;
    g.bond[1].distance = NAN;
    ck_assert_int_eq(fm_validate(&g, why, sizeof why), -1);
    g = f;
    g.virtual_id = 3;
    ck_assert_int_eq(fm_validate(&g, why, sizeof why), -1);
    g = f;
    g.n = 1;
    ck_assert_int_eq(fm_validate(&g, why, sizeof why), -1);
}
END_TEST

START_TEST(line_masks_on_the_trace)
{
    fm_formation_t f;
    char why[160];
    fm_init(&f, "l", FM_LINE, 16);
    fm_base_from_template(&f, FM_TEMPLATE_LINE, 5, ids5, 0.4, why, sizeof why);
    fm_bonds_for_structure(&f);
    ck_assert_int_eq(fm_validate(&f, why, sizeof why), 0);
    ck_assert_int_eq(f.pivot, FM_PIVOT_MEMBER);
    ck_assert_int_eq(f.bond[2].ref_kind, FM_REF_MASK);
    ck_assert_double_eq_tol(f.bond[2].distance, 0.4, 1e-9);
    ck_assert_uint_eq(f.bond[2].free, FM_FREE_ANGLE | FM_FREE_ORIENTATION);
    static fm_masks_t m;
    const fm_pose_t head = {0, 0, 0};
    fm_line_start(&f, &head, &m);
    ck_assert_double_eq_tol(m.mask[4].x, -1.6, 1e-9);
    /* the head drives a quarter circle of radius 1 m (left turn), 10 mm per step */
    double worst_off = 0, worst_spacing = 0;
    for (int k = 1; k <= 157 + 100; k++) {
        const double a = fmin(k * 0.01, M_PI / 2);
        const double ex = k * 0.01 > M_PI / 2 ? k * 0.01 - M_PI / 2 : 0;
        m.virt = (fm_state_t){sin(a), 1 - cos(a) + ex, a, 0, 0, 0};
        fm_line_masks(&f, &m, 0.01);
        for (int i = 1; i < 5; i++) {
            const double sp = hypot(m.mask[i].x - m.mask[i - 1].x, m.mask[i].y - m.mask[i - 1].y);
            worst_spacing = fmax(worst_spacing, fabs(sp - 0.4));
            /* distance of the mask from the head's path: the x axis behind 0, the arc, the line x = 1 */
            const double x = m.mask[i].x, y = m.mask[i].y;
            const double off = x <= 0 ? fabs(y) : y <= 1 && x <= 1 ? fabs(hypot(x, y - 1) - 1) : fabs(x - 1);
            worst_off = fmax(worst_off, off);
        }
    }
    printf("line: masks off the head's path at most %.2f mm, spacing error at most %.2f mm\n", worst_off * 1000,
           worst_spacing * 1000);
    ck_assert_double_le(worst_spacing, 0.001);
    ck_assert_double_le(worst_off, 0.002); /* chords of the 20 mm trace */
    ck_assert_double_gt(m.mask[4].y, 0.0); /* the tail is round the bend */
}
END_TEST

START_TEST(rout_obstacle_drift_limit_swap)
{
    fm_formation_t f;
    char why[160];
    fm_init(&f, "r", FM_ROUT, 16);
    fm_base_from_template(&f, FM_TEMPLATE_GRID, 4, ids5, 0.5, why, sizeof why);
    fm_bonds_for_structure(&f);
    ck_assert_int_eq(fm_validate(&f, why, sizeof why), 0);
    static fm_masks_t m;
    m.virt = (fm_state_t){0, 0, 0, 0, 0, 0};
    fm_rout_start(&f, &m);
    fm_robots_t r = {0};
    const fm_state_t p0 = fm_place(&f, &m.virt, 0);
    /* an obstacle on member 0's place, a little toward +y: the mask leaves it on the -y side */
    fm_obstacle_t o = {p0.x, p0.y + 0.05, 0, 0, 0.09};
    for (int k = 0; k < 50; k++)
        fm_rout_step(&f, &m, &r, &o, 1, 0.09, 0.02);
    const double R = 0.09 + 0.09 + f.clearance;
    const double d = hypot(m.mask[0].x - o.x, m.mask[0].y - o.y);
    ck_assert_double_ge(d, R - 1e-9);
    ck_assert_double_le(d, R + 0.015); /* as near as allowed (one drift step along the rim): the shortest way */
    ck_assert_double_lt(m.mask[0].y, o.y);
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++)
            ck_assert_double_ge(hypot(m.mask[i].x - m.mask[j].x, m.mask[i].y - m.mask[j].y), 0.18);
    /* the obstacle leaves: back on the place at drift_speed */
    const double away = hypot(m.mask[0].x - p0.x, m.mask[0].y - p0.y);
    int steps = 0;
    while (hypot(m.mask[0].x - p0.x, m.mask[0].y - p0.y) > 1e-6 && steps < 1000) {
        fm_rout_step(&f, &m, &r, NULL, 0, 0.09, 0.02);
        steps++;
    }
    printf("rout: mask pushed %.0f mm off its place, back in %.2f s at %.1f m/s\n", away * 1000, steps * 0.02,
           f.drift_speed);
    ck_assert_int_le(steps, (int)ceil(away / (f.drift_speed * 0.02)) + 1);
    /* the limit: the virtual object jumps 2 m, the masks stay within 0.8 m of their places */
    m.virt.x = 2;
    fm_rout_step(&f, &m, &r, NULL, 0, 0.09, 0.02);
    for (int i = 0; i < 4; i++) {
        const fm_state_t p = fm_place(&f, &m.virt, m.place[i]);
        ck_assert_double_le(hypot(m.mask[i].x - p.x, m.mask[i].y - p.y), f.limit + 1e-9);
    }
    /* robots 0 and 3 stand on each other's places: they swap places */
    m.virt.x = 0;
    fm_rout_start(&f, &m);
    const fm_state_t p3 = fm_place(&f, &m.virt, 3);
    r.valid[0] = r.valid[3] = true;
    r.pose[0] = (fm_state_t){p3.x, p3.y, 0, 0, 0, 0};
    r.pose[3] = (fm_state_t){p0.x, p0.y, 0, 0, 0, 0};
    fm_rout_step(&f, &m, &r, NULL, 0, 0.09, 0.02);
    ck_assert_int_eq(m.place[0], 3);
    ck_assert_int_eq(m.place[3], 0);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("formation_model");
    TCase *tc = tcase_create("model");
    tcase_add_test(tc, templates_and_pivots);
    tcase_add_test(tc, places_to_the_nearest_robots);
    tcase_add_test(tc, block_bonds_and_masks);
    tcase_add_test(tc, chains_trees_and_free_parameters);
    tcase_add_test(tc, line_masks_on_the_trace);
    tcase_add_test(tc, rout_obstacle_drift_limit_swap);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
