/* The catalogue avoidance of §4.7.2 (Abb. 4.9, 4.10): a free line gives a
 * straight element; an obstacle on it is passed by an avoidance arc that
 * keeps the target (early / late / long by where the obstacle lies), on the
 * side away from it, clearing it by the radii and the margin along the
 * firmware's own shape; an obstacle in that arc makes it try the other side,
 * then new targets; a goal beyond 1 m gives an intermediate target. */
#include <math.h>
#include <stdio.h>

#include "act_catalogue.h"
#include "xb_check.h"

static const act_catalogue_params_t cp = {.reach = 1.0, .speed = 1.2, .margin = 0.08, .replan_dist = 0.1};
static const act_zones_t zones = {.x_max = 3.3, .y_max = 2.3, .def_x = 3.025, .def_half = 0.175, .def_radius = 0.64,
                                  .goal_x = 2.935, .goal_half = 0.46};

static act_obstacle_t robot_at(double x, double y)
{
    return (act_obstacle_t){.kind = ACT_OBS_STATIC, .p = {x, y}, .radius = 0.09, .margin = 0.03};
}

/* Smallest distance of the element's path (sampled finely) from p. */
static double clearance(const xb_track_element_t *el, act_xy_t p)
{
    double best = 1e9;
    for (int i = 0; i <= 400; i++) {
        const act_xy_t q = act_catalogue_point(el, 0, 0, 0, i / 400.0);
        best = fmin(best, hypot(q.x - p.x, q.y - p.y));
    }
    return best;
}

START_TEST(free_line_is_straight)
{
    act_cat_plan_t p;
    act_obstacle_t far = robot_at(0.5, 0.6);
    act_catalogue_plan(&cp, 4.0, &far, 1, &zones, 0.09, 0, 0, 0, 0.8, 0, 0.5, &p);
    ck_assert_int_eq(p.result, ACT_CAT_STRAIGHT);
    ck_assert_int_eq(p.el.kind, XB_TRACK_ELEMENT_T_KIND_STRAIGHT);
    ck_assert_double_lt(fabs(p.el.length - 0.8), 1e-9);
    ck_assert_double_lt(fabs(p.el.end_phi - 0.5), 1e-9);
    ck_assert(!p.intermediate);
}
END_TEST

START_TEST(arcs_by_obstacle_position)
{
    /* Abb. 4.9: obstacle early, in the middle, late on a 1 m line */
    const struct {
        double at;
        int kind;
    } cases[] = {{0.25, XB_TRACK_ELEMENT_T_KIND_AVOID_EARLY},
                 {0.5, XB_TRACK_ELEMENT_T_KIND_AVOID_LONG},
                 {0.75, XB_TRACK_ELEMENT_T_KIND_AVOID_LATE}};
    for (int i = 0; i < 3; i++)
        for (int side = -1; side <= 1; side += 2) {
            act_obstacle_t o = robot_at(cases[i].at, side * 0.03);
            act_cat_plan_t p;
            act_catalogue_plan(&cp, 4.0, &o, 1, &zones, 0.09, 0, 0, 0, 1.0, 0, 0, &p);
            ck_assert_int_eq(p.result, ACT_CAT_AVOID);
            ck_assert_int_eq(p.el.kind, cases[i].kind);
            /* the target is kept: the element ends on it */
            const act_xy_t end = act_catalogue_point(&p.el, 0, 0, 0, 1);
            ck_assert_double_lt(hypot(end.x - 1.0, end.y), 1e-5);
            /* away from the obstacle, clearing it by both radii and the margin */
            ck_assert(p.el.width * side < 0);
            const double c = clearance(&p.el, o.p);
            printf("obstacle at %.2f (%+.2f): kind %d width %+.3f, clearance %.3f m\n", cases[i].at, side * 0.03,
                   p.el.kind, p.el.width, c);
            ck_assert_double_ge(c, 0.09 + 0.09 + 0.03 + 0.08 * 0.5 - 0.005);
        }
}
END_TEST

START_TEST(obstacle_in_the_arc)
{
    /* one on the line, one where the first choice of arc would bulge */
    act_obstacle_t o[2] = {robot_at(0.5, -0.02), robot_at(0.5, -0.35)};
    act_cat_plan_t p;
    act_catalogue_plan(&cp, 4.0, o, 2, &zones, 0.09, 0, 0, 0, 1.0, 0, 0, &p);
    ck_assert_int_eq(p.result, ACT_CAT_AVOID);
    ck_assert_double_gt(p.el.width, 0); /* the first choice (right) was blocked: left */
    ck_assert_double_ge(clearance(&p.el, o[0].p), 0.2);
    ck_assert_double_ge(clearance(&p.el, o[1].p), 0.2);
    /* both sides closed: a new target aside, or blocked, never through */
    act_obstacle_t wall[3] = {robot_at(0.5, 0), robot_at(0.5, 0.33), robot_at(0.5, -0.33)};
    act_catalogue_plan(&cp, 4.0, wall, 3, &zones, 0.09, 0, 0, 0, 1.0, 0, 0, &p);
    if (p.result != ACT_CAT_BLOCKED) {
        ck_assert(p.intermediate);
        for (int j = 0; j < 3; j++)
            ck_assert_double_ge(clearance(&p.el, wall[j].p), 0.2);
    }
}
END_TEST

START_TEST(far_goal_gives_intermediate_target)
{
    act_cat_plan_t p;
    act_catalogue_plan(&cp, 4.0, NULL, 0, &zones, 0.09, -2, 0, 0, 1.5, 0.5, 1.0, &p);
    ck_assert_int_eq(p.result, ACT_CAT_STRAIGHT);
    ck_assert(p.intermediate);
    ck_assert_double_lt(fabs(p.el.length - 1.0), 1e-9);
    ck_assert_double_lt(fabs(p.el.end_phi - 1.0 * 1.0 / hypot(3.5, 0.5)), 1e-9);
    ck_assert_double_gt(p.T, 1.0 / 1.2);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("act_catalogue");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, free_line_is_straight);
    tcase_add_test(tc, arcs_by_obstacle_position);
    tcase_add_test(tc, obstacle_in_the_arc);
    tcase_add_test(tc, far_goal_gives_intermediate_target);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
