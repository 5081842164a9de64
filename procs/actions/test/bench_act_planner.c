/* bench_act_planner: planning time per robot with 21 moving obstacles (an
 * 11 v 11 scene on the Division A field, every robot moving, the ball
 * rolling), median and p99 over many fresh scenes, beside baselines measured
 * in the same run:
 *  - act_plan alone (the planner of one robot: 10 mates and 11 opponents as
 *    braking robots, the ball as an obstacle, the zones), all scenes, and
 *    the scenes where the direct motion collides (sub-goal sampling);
 *  - baseline: checking the direct trajectory only (obstacle table + one
 *    motion), what a planner without sampling costs;
 *  - a whole actions frame for 11 robots with GOTO (act_core_on_objects:
 *    world, obstacles, actions, plans, commands), per robot;
 *  - baseline: the OBJECTS encode + decode of the same frame (what every frame
 *    costs a process anyway).
 * Fresh memory: every scene is new, its messages freshly allocated. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "act_core.h"
#include "xb_bench.h"
#include "xb_bench_objects.h"

#define SCENES 3000
#define N 11

static uint64_t rng = 88172645463325252ULL;
static int mismatches; /* plans that differ with the obstacle table computed afresh */
static double uni(double a, double b)
{
    rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
    return a + (b - a) * (double)(rng >> 11) / 9007199254740992.0;
}

/* 22 robots spread over the field (0.3 m apart at least), moving up to 2 m/s. */
static void scene(xb_robot_state_t *r, xb_ball_state_t *b, double hl, double hw)
{
    for (int i = 0; i < 2 * N; i++) {
        double x, y;
        bool ok;
        do {
            x = uni(-hl + 0.3, hl - 0.3), y = uni(-hw + 0.3, hw - 0.3);
            ok = true;
            for (int j = 0; j < i; j++)
                ok = ok && hypot(r[j].x - x, r[j].y - y) > 0.3;
        } while (!ok);
        const double sp = uni(0, 2), dir = uni(-M_PI, M_PI);
        r[i] = (xb_robot_state_t){.team = (int8_t)(i / N), .id = (int8_t)(i % N), .x = x, .y = y,
                                  .phi = uni(-M_PI, M_PI), .vx = sp * cos(dir), .vy = sp * sin(dir),
                                  .omega = uni(-2, 2), .track_state = XB_ROBOT_STATE_T_TRACK_CONFIRMED};
    }
    *b = (xb_ball_state_t){.valid = true, .visible = true, .x = uni(-hl, hl), .y = uni(-hw, hw),
                           .vx = uni(-2, 2), .vy = uni(-2, 2), .moving = true, .last_touch_team = -1,
                           .last_touch_id = -1};
}

static act_obstacle_t braking(const xb_robot_state_t *r, const act_config_t *cfg)
{
    return (act_obstacle_t){.kind = ACT_OBS_BRAKING, .team = r->team, .id = r->id, .p = {r->x, r->y},
                            .v = {r->vx, r->vy}, .radius = cfg->robot.radius, .margin = cfg->margin,
                            .grow = cfg->opponent_grow, .grow_max = cfg->opponent_grow_max,
                            .decel = cfg->opponent_decel, .react = cfg->opponent_react,
                            .speed_margin = cfg->opponent_speed_margin};
}

static act_zones_t zones_of(const act_config_t *cfg)
{
    const xb_field_params_t *f = &cfg->field;
    const double r = cfg->robot.radius;
    return (act_zones_t){.x_max = f->length / 2 + f->boundary - r - cfg->boundary_margin,
                         .y_max = f->width / 2 + f->boundary - r - cfg->boundary_margin,
                         .defence = {true, true}, .def_x = f->length / 2, .def_half = f->defense_stretch / 2,
                         .def_radius = f->defense_radius + r + cfg->defence_margin, .goal_x = f->length / 2,
                         .goal_half = f->goal_width / 2 + r};
}

/* act_plan for robot k of team 0 of the scene, and the direct-only baseline. */
static void plan_one(const act_config_t *cfg, act_checker_t *ck, const xb_robot_state_t *r, const xb_ball_state_t *b,
                     int k, double *t_plan, double *t_fresh, double *t_direct, bool *sampled, long *sum)
{
    act_obstacle_t obs[2 * N];
    int n = 0;
    for (int i = 0; i < 2 * N; i++)
        if (i != k)
            obs[n++] = braking(&r[i], cfg);
    obs[n++] = (act_obstacle_t){.kind = ACT_OBS_ROLLING, .team = -1, .id = -1, .p = {b->x, b->y},
                                .v = {b->vx, b->vy}, .radius = cfg->field.ball_radius, .margin = cfg->ball_margin,
                                .decel = cfg->ball_roll_decel};
    const act_zones_t z = zones_of(cfg);
    const act_state_t s = {r[k].x, r[k].y, r[k].phi, r[k].vx, r[k].vy, r[k].omega};
    const double gx = uni(-z.x_max, z.x_max), gy = uni(-z.y_max, z.y_max), gphi = uni(-M_PI, M_PI);
    act_plan_memory_t mem, mem_fresh;
    act_plan_memory_init(&mem, (uint64_t)k + 1);
    mem_fresh = mem;
    act_plan_t plan, fresh;
    double t0 = xb_bench_now_us();
    act_plan(&cfg->plan, ck, obs, n, &z, cfg->robot.radius, &s, 0, gx, gy, gphi, &mem, &plan);
    double t1 = xb_bench_now_us();
    /* again with every row of the obstacle table computed afresh (as for
     * the first robot of a frame), and the direct-only baseline alike */
    act_checker_forget(ck);
    act_plan(&cfg->plan, ck, obs, n, &z, cfg->robot.radius, &s, 0, gx, gy, gphi, &mem_fresh, &fresh);
    act_checker_forget(ck);
    double t2 = xb_bench_now_us();
    act_motion_t m;
    act_check_t chk;
    act_checker_prepare(ck, obs, n, &z, cfg->robot.radius, (act_xy_t){s.x, s.y}, cfg->plan.horizon);
    act_motion_direct(&m, (act_xy_t){s.x, s.y}, (act_xy_t){s.vx, s.vy}, (act_xy_t){gx, gy}, cfg->plan.vmax,
                      cfg->plan.amax);
    act_check_motion(ck, &m, cfg->plan.horizon, &chk);
    double t3 = xb_bench_now_us();
    *t_plan = t1 - t0, *t_fresh = t2 - t1, *t_direct = t3 - t2;
    *sampled = plan.candidates > 1;
    *sum += plan.result + plan.candidates + (isinf(chk.t_hit) ? 0 : 1);
    if (fresh.result != plan.result || fresh.candidates != plan.candidates || fresh.vx != plan.vx ||
        fresh.vy != plan.vy || fresh.omega != plan.omega)
        mismatches++; /* a kept row of the table changed the plan */
}

int main(void)
{
    char path[600], err[400];
    snprintf(path, sizeof path, "%s/actions.cfg", XB_SOURCE_CONFIG_DIR);
    act_config_t cfg;
    if (act_config_load(path, &cfg, err, sizeof err)) {
        fprintf(stderr, "bench_act_planner: %s\n", err);
        return 1;
    }
    snprintf(cfg.field_config, sizeof cfg.field_config, "%s/field-diva.cfg", XB_SOURCE_CONFIG_DIR);
    xb_camera_params_t cam;
    if (xb_load_field_params(cfg.field_config, &cfg.field, &cam, err, sizeof err)) {
        fprintf(stderr, "bench_act_planner: %s\n", err);
        return 1;
    }
    const double hl = cfg.field.length / 2, hw = cfg.field.width / 2;
    static act_checker_t ck;
    static double t_plan[SCENES * N], t_fresh[SCENES * N], t_sampled[SCENES * N], t_direct[SCENES * N];
    static double t_frame[SCENES], t_codec[SCENES];
    int n_plan = 0, n_sampled = 0;
    long sum = 0;
    for (int f = 0; f < SCENES; f++) {
        xb_robot_state_t *r = malloc(sizeof(xb_robot_state_t) * 2 * N); /* fresh memory each scene */
        xb_ball_state_t b;
        scene(r, &b, hl, hw);
        for (int k = 0; k < N; k += 3) { /* planner alone: 4 robots a scene */
            bool sampled;
            plan_one(&cfg, &ck, r, &b, k, &t_plan[n_plan], &t_fresh[n_plan], &t_direct[n_plan], &sampled, &sum);
            if (sampled)
                t_sampled[n_sampled++] = t_plan[n_plan];
            n_plan++;
        }
        /* the whole frame of a fresh actions core: every robot of team 0 GOTO a random pose */
        act_core_t *c = calloc(1, sizeof *c);
        act_core_init(c, &cfg, 0, (1u << N) - 1, "bench", NULL, NULL);
        xb_robot_action_t a[N];
        for (int i = 0; i < N; i++)
            a[i] = (xb_robot_action_t){.id = (int8_t)i, .action = XB_ROBOT_ACTION_T_ACTION_GOTO,
                                       .target_x = uni(-hl + 0.5, hl - 0.5), .target_y = uni(-hw + 0.5, hw - 0.5),
                                       .target_phi = uni(-M_PI, M_PI), .ref_team = -1, .ref_id = -1};
        xb_action_cmd_t am = {.utime = 1, .team = 0, .source = (char *)"bench", .num_actions = N, .actions = a};
        act_core_on_actions(c, &am);
        xb_objects_t o = {.utime = 1700000000000000LL + f * 20000LL, .num_robots = 2 * N, .robots = r, .ball = b};
        o.frame_utime = o.utime - 30000, o.predict_utime = o.utime + 40000;
        double t0 = xb_bench_now_us();
        xb_objects_t d;
        void *buf;
        xb_bench_objects_receive(&o, &d, &buf);
        double t1 = xb_bench_now_us();
        act_output_t out;
        act_core_on_objects(c, &d, o.utime, &out);
        double t2 = xb_bench_now_us();
        t_codec[f] = t1 - t0;
        t_frame[f] = (t2 - t1) / N;
        sum += out.cmd.num_commands;
        xb_bench_objects_free(&d, buf);
        act_core_free(c);
        free(c);
        free(r);
    }
    printf("bench_act_planner: 11 v 11 on the Division A field, 21 moving obstacles + the ball per robot, "
           "%d scenes (checksum %ld)\n", SCENES, sum);
    xb_bench_report("act_plan, one robot", t_plan, n_plan);
    xb_bench_report("act_plan, one robot, direct collides (sub-goals sampled)", t_sampled, n_sampled);
    xb_bench_report("act_plan, one robot, obstacle table computed afresh", t_fresh, n_plan);
    xb_bench_report("baseline: check of the direct trajectory only", t_direct, n_plan);
    xb_bench_report("actions frame, 11 robots GOTO, per robot", t_frame, SCENES);
    xb_bench_report("baseline: OBJECTS encode + decode (22 robots)", t_codec, SCENES);
    printf("goal: < 200 us per robot (median and p99 of act_plan above)\n");
    if (mismatches) {
        printf("bench_act_planner: %d plans differ with the obstacle table computed afresh\n", mismatches);
        return 1;
    }
    return 0;
}
