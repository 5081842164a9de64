/* The planner's parts: bang-bang profiles keep their limits and end at rest
 * on the target from any start; the two axes arrive together; obstacles move
 * as modelled; the checker finds a crossing and allows leaving an overlap;
 * the planner goes around a wall of robots, arrives as fast as the direct
 * motion when nothing is in the way, moves goals out of zones and robots,
 * and brakes when everything is blocked; rows of the obstacle table kept
 * between prepares are exact, and the plans with them the same. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "act_planner.h"
#include "xb_check.h"

static double urand(unsigned *s) { return rand_r(s) / (double)RAND_MAX; }

START_TEST(bb1_limits_and_end)
{
    unsigned seed = 7;
    for (int i = 0; i < 1000; i++) {
        const double x0 = 6 * urand(&seed) - 3, v0 = 6 * urand(&seed) - 3, xt = 6 * urand(&seed) - 3;
        const double vmax = 0.3 + 2 * urand(&seed), amax = 0.5 + 4 * urand(&seed);
        act_bb1_t b;
        act_bb1_plan(&b, x0, v0, xt, vmax, amax);
        const double T = act_bb1_duration(&b);
        double x, v, px = x0, pv = v0;
        for (double t = 0.002; t <= T + 0.01; t += 0.002) {
            act_bb1_state(&b, t, &x, &v);
            /* |v| never above max(vmax, |v0|), acceleration within amax */
            ck_assert_double_le(fabs(v), fmax(vmax, fabs(v0)) + 1e-9);
            ck_assert_double_le(fabs(v - pv), amax * 0.002 + 1e-9);
            ck_assert_double_le(fabs(x - px), fmax(vmax, fabs(v0)) * 0.002 + 1e-9);
            px = x, pv = v;
        }
        /* the parts are continuous and end on the target at rest */
        act_bb1_state(&b, T - 1e-9, &x, &v);
        ck_assert_double_lt(fabs(x - xt), 1e-6);
        ck_assert_double_lt(fabs(v), 1e-6);
        act_bb1_state(&b, T + 1, &x, &v);
        ck_assert_double_eq(x, xt);
        ck_assert_double_eq(v, 0);
    }
}
END_TEST

START_TEST(bb1_time_optimal_cases)
{
    act_bb1_t b;
    /* from rest, 2 m at 2 m/s and 4 m/s^2: 0.5 s up, 0.5 m; 0.5 s cruise... T = 1.5 s */
    act_bb1_plan(&b, 0, 0, 2, 2, 4);
    ck_assert_double_lt(fabs(act_bb1_duration(&b) - 1.5), 1e-9);
    /* triangle: 0.25 m, peak 1 m/s, T = 0.5 s */
    act_bb1_plan(&b, 0, 0, 0.25, 2, 4);
    ck_assert_double_lt(fabs(act_bb1_duration(&b) - 0.5), 1e-9);
    /* moving away at 1 m/s: brake 0.25 s (0.125 m), then 1.125 m back (triangle, peak < 3 m/s) */
    act_bb1_plan(&b, 0, -1, 1, 3, 4);
    ck_assert_int_eq(b.acc[0] > 0, 1);
    const double back = 1.125, peak = sqrt(4 * back);
    ck_assert_double_lt(fabs(act_bb1_duration(&b) - (0.25 + 2 * peak / 4)), 1e-9);
    /* at rest on the target: no motion */
    act_bb1_plan(&b, 1, 0, 1, 2, 4);
    ck_assert_int_eq(b.n, 0);
}
END_TEST

START_TEST(bb2_axes_together)
{
    unsigned seed = 3;
    int ok = 0;
    for (int i = 0; i < 1000; i++) {
        const act_xy_t p0 = {4 * urand(&seed) - 2, 4 * urand(&seed) - 2}, v0 = {2 * urand(&seed) - 1, 2 * urand(&seed) - 1};
        const act_xy_t pt = {4 * urand(&seed) - 2, 4 * urand(&seed) - 2};
        act_bb2_t b;
        act_bb2_plan(&b, p0, v0, pt, 2, 3);
        const double tx = act_bb1_duration(&b.x), ty = act_bb1_duration(&b.y);
        ok += fabs(tx - ty) < 0.01;
        act_xy_t p, v, pp = p0, pv = v0;
        for (double t = 0.002; t < b.T; t += 0.002) {
            act_bb2_state(&b, t, &p, &v);
            /* an axis braking from a start above its share can exceed the vector limit a little */
            ck_assert_double_le(hypot(v.x, v.y), fmax(2, hypot(v0.x, v0.y)) * 1.05);
            ck_assert_double_le(hypot(v.x - pv.x, v.y - pv.y), 3 * 0.002 * 1.05);
            pp = p, pv = v;
        }
        act_bb2_state(&b, b.T + 0.1, &p, &v);
        ck_assert_double_lt(hypot(p.x - pt.x, p.y - pt.y), 1e-9);
        (void)pp;
    }
    printf("bb2: axes arrive within 10 ms of each other in %d of 1000 random starts\n", ok);
    ck_assert_int_ge(ok, 950);
}
END_TEST

static act_zones_t open_zones(void)
{
    act_zones_t z = {.x_max = 3.5, .y_max = 2.5, .def_x = 3.025, .def_half = 0.175, .def_radius = 0.6,
                     .goal_x = 2.93, .goal_half = 0.47};
    return z;
}

START_TEST(obstacle_models)
{
    act_obstacle_t o = {.kind = ACT_OBS_BRAKING, .p = {0, 0}, .v = {2, 0}, .decel = 4};
    act_xy_t p;
    act_obstacle_at(&o, 0.25, &p);
    ck_assert_double_lt(fabs(p.x - (0.5 - 0.125)), 1e-12);
    act_obstacle_at(&o, 3, &p); /* stands after 0.5 s at 0.5 m */
    ck_assert_double_lt(fabs(p.x - 0.5), 1e-12);
    act_motion_t m;
    act_motion_direct(&m, (act_xy_t){1, 1}, (act_xy_t){0, 0}, (act_xy_t){2, 1}, 2, 4);
    act_obstacle_t mate = {.kind = ACT_OBS_MOTION, .motion = &m, .motion_t0 = 0.1};
    act_obstacle_at(&mate, m.T, &p);
    ck_assert_double_lt(fabs(p.x - 2), 1e-9);
    act_obstacle_at(&mate, 0, &p); /* 0.1 s into its motion: 0.02 m along */
    ck_assert_double_lt(fabs(p.x - 1.02), 1e-6);
}
END_TEST

START_TEST(zones_and_projection)
{
    act_zones_t z = open_zones();
    z.defence[1] = true;
    ck_assert_double_gt(act_zone_clearance(&z, (act_xy_t){0, 0}), 2);
    ck_assert_double_lt(act_zone_clearance(&z, (act_xy_t){2.8, 0}), 0);   /* in the D */
    ck_assert_double_gt(act_zone_clearance(&z, (act_xy_t){-2.8, 0.6}), 0); /* other side allowed */
    ck_assert_double_lt(act_zone_clearance(&z, (act_xy_t){-3.0, 0.0}), 0); /* the goal itself */
    ck_assert_double_lt(act_zone_clearance(&z, (act_xy_t){0, 2.6}), 0);
    const act_xy_t q = act_zone_project(&z, (act_xy_t){2.9, 0.1}, 0.01);
    ck_assert_double_ge(act_zone_clearance(&z, q), 0.009);
    ck_assert_double_lt(hypot(q.x - 2.9, q.y - 0.1), 0.65);
}
END_TEST

START_TEST(checker_crossing_and_leaving)
{
    static act_checker_t ck;
    const act_zones_t z = open_zones();
    /* an opponent crossing our way at 1 m/s from the side */
    act_obstacle_t o = {.kind = ACT_OBS_BRAKING, .p = {1, -1}, .v = {0, 1}, .radius = 0.09, .margin = 0.02,
                        .decel = 0.05};
    act_checker_prepare(&ck, &o, 1, &z, 0.09, (act_xy_t){0, 0}, 3);
    act_motion_t m;
    act_motion_direct(&m, (act_xy_t){0, 0}, (act_xy_t){0, 0}, (act_xy_t){2, 0}, 2, 3);
    act_check_t r;
    act_check_motion(&ck, &m, 3, &r);
    ck_assert_int_eq(r.what, 0);
    ck_assert_double_gt(r.t_hit, 0.4);
    ck_assert_double_lt(r.t_hit, 1.4);
    /* standing on the robot at the start: leaving is allowed, going through is not */
    act_obstacle_t s = {.kind = ACT_OBS_STATIC, .p = {0.1, 0}, .radius = 0.09, .margin = 0.02};
    act_checker_prepare(&ck, &s, 1, &z, 0.09, (act_xy_t){0, 0}, 3);
    act_motion_direct(&m, (act_xy_t){0, 0}, (act_xy_t){0, 0}, (act_xy_t){-1, 0}, 2, 3);
    act_check_motion(&ck, &m, 3, &r);
    ck_assert(isinf(r.t_hit));
    act_motion_direct(&m, (act_xy_t){0, 0}, (act_xy_t){0, 0}, (act_xy_t){1, 0}, 2, 3);
    act_check_motion(&ck, &m, 3, &r);
    ck_assert_int_eq(r.what, 0);
}
END_TEST

static act_planner_params_t params(void)
{
    act_planner_params_t p = {.vmax = 2, .amax = 3, .wmax = 6, .alpha_max = 15, .lookahead = 0.02, .horizon = 4,
                              .random_samples = 12, .emergency = 1.6};
    return p;
}

/* Distance of the motion from a point over its whole duration. */
static double closest(const act_motion_t *m, act_xy_t o)
{
    double best = 1e9;
    for (double t = 0; t <= m->T + 1e-9; t += 0.005) {
        act_xy_t p, v;
        act_motion_state(m, t, &p, &v);
        best = fmin(best, hypot(p.x - o.x, p.y - o.y));
    }
    return best;
}

START_TEST(planner_goes_around_a_wall)
{
    static act_checker_t ck;
    const act_planner_params_t pp = params();
    const act_zones_t z = open_zones();
    act_obstacle_t wall[5];
    for (int i = 0; i < 5; i++)
        wall[i] = (act_obstacle_t){.kind = ACT_OBS_STATIC, .p = {0, -0.4 + 0.2 * i}, .radius = 0.09, .margin = 0.03};
    act_plan_memory_t mem;
    act_plan_memory_init(&mem, 1);
    const act_state_t s = {.x = -1, .y = 0};
    act_plan_t plan;
    act_plan(&pp, &ck, wall, 5, &z, 0.09, &s, 0, 1, 0, 0, &mem, &plan);
    ck_assert_int_eq(plan.result, ACT_PLAN_VIA);
    ck_assert(isinf(plan.check.t_hit));
    for (int i = 0; i < 5; i++)
        ck_assert_double_ge(closest(&plan.motion, wall[i].p), 0.18 + 0.03 - 0.01);
    act_xy_t p, v;
    act_motion_state(&plan.motion, plan.motion.T + 1, &p, &v);
    ck_assert_double_lt(hypot(p.x - 1, p.y), 1e-9);
    /* the command starts the robot moving */
    ck_assert_double_gt(hypot(plan.vx, plan.vy), 0.03);
    act_bb2_t direct;
    act_bb2_plan(&direct, (act_xy_t){-1, 0}, (act_xy_t){0, 0}, (act_xy_t){1, 0}, 2, 3);
    printf("around a wall of 5: %d candidates, arrival %.2f s (direct, through the wall: %.2f s)\n", plan.candidates,
           plan.motion.T, direct.T);
    ck_assert_double_lt(plan.motion.T, 2 * direct.T);
}
END_TEST

START_TEST(planner_direct_when_free)
{
    static act_checker_t ck;
    const act_planner_params_t pp = params();
    const act_zones_t z = open_zones();
    act_obstacle_t far = {.kind = ACT_OBS_STATIC, .p = {0, 1.5}, .radius = 0.09, .margin = 0.03};
    act_plan_memory_t mem;
    act_plan_memory_init(&mem, 1);
    const act_state_t s = {.x = -1, .y = 0, .phi = 0};
    act_plan_t plan;
    act_plan(&pp, &ck, &far, 1, &z, 0.09, &s, 0, 1, 0, 1.0, &mem, &plan);
    ck_assert_int_eq(plan.result, ACT_PLAN_DIRECT);
    ck_assert_int_eq(plan.candidates, 1);
    act_bb2_t direct;
    act_bb2_plan(&direct, (act_xy_t){-1, 0}, (act_xy_t){0, 0}, (act_xy_t){1, 0}, 2, 3);
    ck_assert_double_eq(plan.motion.T, direct.T);
    ck_assert_double_gt(plan.omega, 0); /* turning toward 1 rad */
}
END_TEST

START_TEST(planner_moves_goal_out_of_zone_and_robot)
{
    static act_checker_t ck;
    const act_planner_params_t pp = params();
    act_zones_t z = open_zones();
    z.defence[0] = true;
    act_plan_memory_t mem;
    act_plan_memory_init(&mem, 1);
    const act_state_t s = {.x = -1.5, .y = 0};
    act_plan_t plan;
    act_plan(&pp, &ck, NULL, 0, &z, 0.09, &s, 0, -2.9, 0, 0, &mem, &plan);
    ck_assert_double_ge(act_zone_clearance(&z, plan.goal), 0);
    act_obstacle_t standing = {.kind = ACT_OBS_STATIC, .p = {0, 0}, .radius = 0.09, .margin = 0.03};
    act_plan(&pp, &ck, &standing, 1, &z, 0.09, &s, 0, 0.05, 0, 0, &mem, &plan);
    ck_assert_double_ge(hypot(plan.goal.x, plan.goal.y), 0.21 - 1e-9);
    ck_assert(isinf(plan.check.t_hit));
    /* a standing robot whose clearance grows with the forecast (a mate, as
     * actions builds it): the goal moved out of it is reachable, no braking */
    standing.kind = ACT_OBS_BRAKING, standing.margin = 0.05, standing.grow = 0.05, standing.grow_max = 0.03;
    act_plan(&pp, &ck, &standing, 1, &z, 0.09, &s, 0, 0.05, 0.1, 0, &mem, &plan);
    ck_assert_double_ge(hypot(plan.goal.x, plan.goal.y), 0.26 - 1e-9);
    ck_assert_int_le(plan.result, ACT_PLAN_VIA);
    ck_assert(isinf(plan.check.t_hit));
}
END_TEST

START_TEST(planner_brakes_when_boxed_in)
{
    static act_checker_t ck;
    const act_planner_params_t pp = params();
    const act_zones_t z = open_zones();
    /* moving at 1.5 m/s into a closing ring of robots: nothing is free */
    act_obstacle_t ring[12];
    for (int i = 0; i < 12; i++) {
        const double a = i * 2 * M_PI / 12;
        ring[i] = (act_obstacle_t){.kind = ACT_OBS_BRAKING, .p = {0.5 * cos(a), 0.5 * sin(a)},
                                   .v = {-1.0 * cos(a), -1.0 * sin(a)}, .radius = 0.09, .margin = 0.02, .decel = 0.5};
    }
    act_plan_memory_t mem;
    act_plan_memory_init(&mem, 1);
    const act_state_t s = {.x = 0, .y = 0, .vx = 1.5};
    act_plan_t plan;
    act_plan(&pp, &ck, ring, 12, &z, 0.09, &s, 0, 2, 0, 0, &mem, &plan);
    ck_assert(plan.result == ACT_PLAN_BEST_EFFORT || plan.result == ACT_PLAN_BRAKE);
    ck_assert(!isinf(plan.check.t_hit));
    ck_assert_int_gt(plan.candidates, 20);
}
END_TEST

/* The tables of two checkers agree on every entry the check reads. */
static void same_tables(const act_checker_t *a, const act_checker_t *b)
{
    ck_assert_int_eq(a->n_obs, b->n_obs);
    ck_assert_int_eq(a->n_t, b->n_t);
    for (int j = 0; j < a->n_obs; j++) {
        ck_assert(a->start_gap[j] == b->start_gap[j]);
        for (int k = 0; k < a->n_t; k++)
            ck_assert(a->ox[k][j] == b->ox[k][j] && a->oy[k][j] == b->oy[k][j] && a->rr[k][j] == b->rr[k][j]);
    }
}

/* Rows kept from an earlier prepare (the opponents for every robot of a
 * frame) give the table a fresh checker computes, whatever changed in
 * between: a mate's plan in place (the same pointer), an opponent's speed,
 * the robot's radius, more samples than before. */
START_TEST(checker_kept_rows_are_exact)
{
    static act_checker_t kept, fresh;
    const act_zones_t z = open_zones();
    act_motion_t mate;
    act_motion_direct(&mate, (act_xy_t){1, 1}, (act_xy_t){0.5, 0}, (act_xy_t){2, 0}, 2, 3);
    act_obstacle_t o[4] = {
        {.kind = ACT_OBS_BRAKING, .p = {1, -1}, .v = {0, 1}, .a = {0.5, 0}, .radius = 0.09, .margin = 0.02,
         .grow = 0.1, .grow_max = 0.05, .decel = 2, .react = 0.5, .speed_margin = 0.05},
        {.kind = ACT_OBS_MOTION, .radius = 0.09, .margin = 0.04, .motion = &mate, .motion_t0 = 0.02},
        {.kind = ACT_OBS_ROLLING, .p = {-1, 0}, .v = {1, 1}, .radius = 0.0215, .margin = 0.05, .decel = 0.3},
        {.kind = ACT_OBS_STATIC, .p = {0, 2}, .radius = 0.09, .margin = 0.02}};
    act_checker_prepare(&kept, o, 4, &z, 0.09, (act_xy_t){0, 0}, 1.0); /* velocity_safe's short table */
    for (int step = 0; step < 8; step++) {
        if (step == 1)
            act_motion_direct(&mate, (act_xy_t){1, 1}, (act_xy_t){0.5, 0}, (act_xy_t){2, 0.5}, 2, 3);
        if (step == 2)
            act_motion_via(&mate, (act_xy_t){1, 1}, (act_xy_t){0, 0}, (act_xy_t){1.5, 1.5}, 0.3, (act_xy_t){2, 0}, 2, 3);
        if (step == 3)
            act_motion_via(&mate, (act_xy_t){1, 1}, (act_xy_t){0, 0}, (act_xy_t){1.5, 1.0}, 0.3, (act_xy_t){2, 0}, 2, 3);
        if (step == 4)
            o[0].v.x = 0.25;
        if (step == 5)
            o[2].margin = 0.2, o[1].motion_t0 = 0;
        if (step == 7) /* only the first part differs (a white-box change: its end is the same) */
            mate.to_sub.x.v[0] += 0.1;
        const double radius = step == 6 ? 0.1 : 0.09;
        act_checker_prepare(&kept, o, 4, &z, radius, (act_xy_t){0.1, 0}, 3.0);
        act_checker_forget(&fresh);
        act_checker_prepare(&fresh, o, 4, &z, radius, (act_xy_t){0.1, 0}, 3.0);
        same_tables(&kept, &fresh);
    }
}
END_TEST

/* A plan with the rows kept from the robot planned before equals the plan
 * with every row fresh (the pruned candidates could not have won). */
START_TEST(planner_same_plan_with_kept_rows)
{
    static act_checker_t kept, fresh;
    const act_planner_params_t pp = params();
    const act_zones_t z = open_zones();
    unsigned seed = 11;
    for (int scene = 0; scene < 200; scene++) {
        act_obstacle_t o[12];
        for (int j = 0; j < 12; j++)
            o[j] = (act_obstacle_t){.kind = ACT_OBS_BRAKING, .p = {4 * urand(&seed) - 2, 3 * urand(&seed) - 1.5},
                                    .v = {2 * urand(&seed) - 1, 2 * urand(&seed) - 1}, .radius = 0.09,
                                    .margin = 0.03, .decel = 2, .react = 0.5, .speed_margin = 0.05};
        for (int robot = 0; robot < 2; robot++) { /* two robots of one frame share the opponents' rows */
            const act_state_t s = {.x = 4 * urand(&seed) - 2, .y = 3 * urand(&seed) - 1.5, .vx = urand(&seed)};
            const double gx = 4 * urand(&seed) - 2, gy = 3 * urand(&seed) - 1.5;
            act_plan_memory_t m1, m2;
            act_plan_memory_init(&m1, 5);
            m2 = m1;
            act_plan_t a, b;
            act_plan(&pp, &kept, o, 12, &z, 0.09, &s, 0, gx, gy, 0, &m1, &a);
            act_checker_forget(&fresh);
            act_plan(&pp, &fresh, o, 12, &z, 0.09, &s, 0, gx, gy, 0, &m2, &b);
            ck_assert_int_eq(a.result, b.result);
            ck_assert_int_eq(a.candidates, b.candidates);
            ck_assert(a.vx == b.vx && a.vy == b.vy && a.omega == b.omega && a.motion.T == b.motion.T);
        }
    }
}
END_TEST

int main(void)
{
    Suite *s = suite_create("act_planner");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 30);
    tcase_add_test(tc, bb1_limits_and_end);
    tcase_add_test(tc, bb1_time_optimal_cases);
    tcase_add_test(tc, bb2_axes_together);
    tcase_add_test(tc, obstacle_models);
    tcase_add_test(tc, zones_and_projection);
    tcase_add_test(tc, checker_crossing_and_leaving);
    tcase_add_test(tc, checker_kept_rows_are_exact);
    tcase_add_test(tc, planner_same_plan_with_kept_rows);
    tcase_add_test(tc, planner_goes_around_a_wall);
    tcase_add_test(tc, planner_direct_when_free);
    tcase_add_test(tc, planner_moves_goal_out_of_zone_and_robot);
    tcase_add_test(tc, planner_brakes_when_boxed_in);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
