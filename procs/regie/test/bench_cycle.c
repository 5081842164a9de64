/* bench_cycle: the regie + actions cycle of one team per frame, 11 v 11 on
 * the Division A field (issue #16): per frame and team, regie decides
 * (team file bold for YELLOW, cautious for BLUE, as `make run`), its
 * ACTIONS go to that team's actions core, which answers OBJECTS with the
 * commands of 11 robots.  The robots then move as commanded (body velocity
 * turned into the field frame, a first-order response of 0.1 s; a track
 * element or STOP brakes), the ball rolls a fixed figure, so consecutive
 * frames are a moving game as the processes see it, not fresh scenes.
 * Median and p99 per frame and team, regie and actions apart, against the
 * OBJECTS encode + decode of the same frame (what every frame costs a
 * process anyway), in the same run. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "act_core.h"
#include "regie.h"
#include "xb_bench.h"
#include "xb_bench_objects.h"

#define FRAMES 3000
#define N 11
#define DT 0.02

typedef struct {
    xb_robot_state_t r[2 * N];
    double t;
} world_t;

static void world_init(world_t *w, double hl)
{
    for (int i = 0; i < 2 * N; i++) {
        const int team = i / N, id = i % N;
        const double side = team ? 1 : -1;
        w->r[i] = (xb_robot_state_t){.team = (int8_t)team, .id = (int8_t)id, .x = side * (0.3 + (hl - 1) * (id % 4) / 4),
                                     .y = -3.5 + 0.7 * id, .phi = team ? M_PI : 0,
                                     .track_state = XB_ROBOT_STATE_T_TRACK_CONFIRMED};
    }
    w->t = 0;
}

static void objects_of(const world_t *w, int f, xb_objects_t *o)
{
    const double t = w->t;
    memset(o, 0, sizeof *o);
    o->num_robots = 2 * N;
    o->robots = (xb_robot_state_t *)w->r;
    o->ball = (xb_ball_state_t){.valid = true, .visible = true, .x = 4.0 * sin(t * 0.2), .y = 2.5 * sin(t * 0.33),
                                .vx = 0.8 * cos(t * 0.2), .vy = 2.5 * 0.33 * cos(t * 0.33),
                                .moving = true, .last_touch_team = -1, .last_touch_id = -1};
    o->utime = 1700000000000000LL + (int64_t)f * 20000;
    o->frame_utime = o->utime - 30000;
    o->predict_utime = o->utime + 40000;
}

/* The commands of one team move its robots for one frame. */
static void move(world_t *w, int team, const xb_robot_cmd_t *cmd, double hl, double hw)
{
    double want[N][3] = {{0}};
    for (int k = 0; k < cmd->num_commands; k++) {
        const xb_robot_command_t *c = &cmd->commands[k];
        if (c->id < 0 || c->id >= N || c->level != XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY)
            continue;
        const double ph = w->r[team * N + c->id].phi;
        want[c->id][0] = cos(ph) * c->vx - sin(ph) * c->vy;
        want[c->id][1] = sin(ph) * c->vx + cos(ph) * c->vy;
        want[c->id][2] = c->omega;
    }
    const double k = DT / 0.1;
    for (int id = 0; id < N; id++) {
        xb_robot_state_t *r = &w->r[team * N + id];
        r->vx += k * (want[id][0] - r->vx), r->vy += k * (want[id][1] - r->vy);
        r->omega += k * (want[id][2] - r->omega);
        r->x = fmin(fmax(r->x + r->vx * DT, -hl), hl), r->y = fmin(fmax(r->y + r->vy * DT, -hw), hw);
        r->phi = remainder(r->phi + r->omega * DT, 2 * M_PI);
    }
}

/* FNV-1a over the commands' bytes: the same number means the same commands, bit for bit. */
static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
    for (size_t i = 0; i < n; i++)
        h = (h ^ ((const unsigned char *)p)[i]) * 1099511628211ull;
    return h;
}

static int load(act_config_t *cfg, team_config_t team[2])
{
    char path[600], err[400];
    snprintf(path, sizeof path, "%s/actions.cfg", XB_SOURCE_CONFIG_DIR);
    if (act_config_load(path, cfg, err, sizeof err))
        goto fail;
    snprintf(cfg->field_config, sizeof cfg->field_config, "%s/field-diva.cfg", XB_SOURCE_CONFIG_DIR);
    xb_camera_params_t cam;
    if (xb_load_field_params(cfg->field_config, &cfg->field, &cam, err, sizeof err))
        goto fail;
    static const char *names[2] = {"bold", "cautious"};
    for (int k = 0; k < 2; k++) {
        snprintf(path, sizeof path, "%s/teams/%s.cfg", XB_SOURCE_CONFIG_DIR, names[k]);
        if (team_config_load(&team[k], path, err, sizeof err))
            goto fail;
    }
    return 0;
fail:
    fprintf(stderr, "bench_cycle: %s\n", err);
    return -1;
}

int main(void)
{
    static act_config_t cfg;
    static team_config_t team[2];
    if (load(&cfg, team))
        return 1;
    const double hl = cfg.field.length / 2, hw = cfg.field.width / 2;
    static regie_t g[2];
    static act_core_t core[2];
    for (int k = 0; k < 2; k++) {
        regie_init(&g[k], &team[k], &cfg.field, cfg.robot.radius, k);
        act_core_init(&core[k], &cfg, k, (1u << N) - 1, "bench", NULL, NULL);
    }
    const xb_referee_t ref = {.stage = XB_REFEREE_T_STAGE_NORMAL_FIRST_HALF, .stage_time_left = 300000000,
                              .command = XB_REFEREE_T_COMMAND_FORCE_START, .blue_on_positive_half = true,
                              .yellow = {.name = (char *)""}, .blue = {.name = (char *)""}, .reason = (char *)""};
    static world_t w;
    world_init(&w, hl);
    static double t_cycle[2 * FRAMES], t_regie[2 * FRAMES], t_act[2 * FRAMES], t_codec[FRAMES];
    long commands = 0, moving = 0;
    uint64_t hash = 14695981039346656037ull;
    for (int f = 0; f < FRAMES; f++) {
        xb_objects_t o;
        objects_of(&w, f, &o);
        double t0 = xb_bench_now_us();
        xb_objects_t d;
        void *buf;
        xb_bench_objects_receive(&o, &d, &buf);
        t_codec[f] = xb_bench_now_us() - t0;
        act_output_t out[2];
        for (int k = 0; k < 2; k++) {
            t0 = xb_bench_now_us();
            regie_referee(&g[k], &ref);
            regie_frame(&g[k], &d);
            xb_action_cmd_t am;
            regie_action_msg(&g[k], &am);
            am.utime = d.utime, am.source = (char *)"bench";
            const double t1 = xb_bench_now_us();
            act_core_on_actions(&core[k], &am);
            act_core_on_objects(&core[k], &d, d.utime, &out[k]);
            const double t2 = xb_bench_now_us();
            t_regie[2 * f + k] = t1 - t0, t_act[2 * f + k] = t2 - t1, t_cycle[2 * f + k] = t2 - t0;
            commands += out[k].cmd.num_commands;
            for (int i = 0; i < out[k].cmd.num_commands; i++)
                hash = fnv(hash, &out[k].cmd.commands[i], offsetof(xb_robot_command_t, track));
        }
        for (int k = 0; k < 2; k++)
            move(&w, k, &out[k].cmd, hl, hw);
        for (int i = 0; i < 2 * N; i++)
            moving += hypot(w.r[i].vx, w.r[i].vy) > 0.1;
        w.t += DT;
        xb_bench_objects_free(&d, buf);
    }
    printf("bench_cycle: regie + actions, 11 v 11 on the Division A field (bold vs cautious), %d frames: "
           "%ld commands (hash %016llx), robots moving > 0.1 m/s in %.0f %% of the frames\n",
           FRAMES, commands, (unsigned long long)hash, 100.0 * moving / (2.0 * N * FRAMES));
    xb_bench_report("regie + actions cycle, one team (11 robots)", t_cycle, 2 * FRAMES);
    xb_bench_report("... regie", t_regie, 2 * FRAMES);
    xb_bench_report("... actions (11 robots)", t_act, 2 * FRAMES);
    xb_bench_report("baseline: OBJECTS encode + decode", t_codec, FRAMES);
    for (int k = 0; k < 2; k++) {
        act_core_free(&core[k]);
        team_config_free(&team[k]);
    }
    return 0;
}
