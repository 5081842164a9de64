/* bench_regie: the regie's time per frame for 11 robots a side (the bold team
 * file, full-team plays), median and p99 over 3000 frames of a moving scene,
 * both teams' regies per frame, against the time to encode and decode the same
 * OBJECTS message (what every frame costs a process anyway), in the same run.
 * Fresh memory: the scene is new each frame, the regies see it like OBJECTS. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "regie.h"
#include "xb_bench.h"
#include "xb_bench_objects.h"

#define FRAMES 3000
#define N 11

static void scene(xb_objects_t *o, xb_robot_state_t *r, int f)
{
    double t = f * 0.02;
    o->num_robots = 2 * N;
    for (int i = 0; i < 2 * N; i++) {
        int team = i / N, id = i % N;
        double sx = team ? 1 : -1;
        r[i] = (xb_robot_state_t){.team = (int8_t)team, .id = (int8_t)id,
                                  .x = sx * (0.5 + 0.45 * id) + 0.6 * sin(t * 0.7 + i),
                                  .y = -3.5 + 0.7 * id + 0.5 * cos(t * 0.5 + i), .phi = sin(t + i),
                                  .vx = 0.4 * cos(t * 0.7 + i), .vy = -0.25 * sin(t * 0.5 + i),
                                  .track_state = XB_ROBOT_STATE_T_TRACK_CONFIRMED};
    }
    o->robots = r;
    o->ball = (xb_ball_state_t){.valid = true, .visible = true, .x = 4.0 * sin(t * 0.2), .y = 2.5 * sin(t * 0.33),
                                .vx = 0.8 * cos(t * 0.2), .vy = 0.8 * cos(t * 0.33), .moving = true,
                                .last_touch_team = -1, .last_touch_id = -1};
    o->frame_utime = o->utime = 1700000000000000LL + (int64_t)f * 20000;
}

int main(void)
{
    char path[600], err[400];
    snprintf(path, sizeof path, "%s/teams/bold.cfg", XB_SOURCE_CONFIG_DIR);
    static team_config_t team;
    if (team_config_load(&team, path, err, sizeof err)) {
        fprintf(stderr, "bench_regie: %s\n", err);
        return 1;
    }
    xb_field_params_t field = {.length = 12, .width = 9, .goal_width = 1.8, .goal_depth = 0.18,
                               .center_circle_radius = 0.5, .defense_radius = 1.8, .defense_stretch = 3.6,
                               .ball_radius = 0.0215, .defense_rect = 1};
    regie_t *g[2] = {calloc(1, sizeof(regie_t)), calloc(1, sizeof(regie_t))};
    for (int k = 0; k < 2; k++)
        regie_init(g[k], &team, &field, 0.09, k);
    xb_referee_t ref = {.stage = XB_REFEREE_T_STAGE_NORMAL_FIRST_HALF, .stage_time_left = 300000000,
                        .command = XB_REFEREE_T_COMMAND_FORCE_START, .blue_on_positive_half = true,
                        .yellow = {.name = (char *)""}, .blue = {.name = (char *)""}, .reason = (char *)""};
    static double t_regie[FRAMES], t_codec[FRAMES];
    long checksum = 0;
    for (int f = 0; f < FRAMES; f++) {
        xb_robot_state_t *r = malloc(sizeof(xb_robot_state_t) * 2 * N); /* fresh memory each frame */
        xb_objects_t o = {0};
        scene(&o, r, f);
        double t0 = xb_bench_now_us();
        xb_objects_t d;
        void *buf;
        xb_bench_objects_receive(&o, &d, &buf);
        double t1 = xb_bench_now_us();
        for (int k = 0; k < 2; k++) {
            regie_referee(g[k], &ref);
            regie_frame(g[k], &d);
        }
        double t2 = xb_bench_now_us();
        t_codec[f] = t1 - t0;
        t_regie[f] = (t2 - t1) / 2;
        for (int k = 0; k < 2; k++)
            checksum += g[k]->num_actions + g[k]->actions[0].action;
        xb_bench_objects_free(&d, buf);
        free(r);
    }
    printf("bench_regie: 11 v 11, play %s / %s, %d frames (checksum %ld)\n",
           g[0]->play >= 0 ? team.book.plays[g[0]->play].name : "none",
           g[1]->play >= 0 ? team.book.plays[g[1]->play].name : "none", FRAMES, checksum);
    xb_bench_report("regie frame, one team (11 robots)", t_regie, FRAMES);
    xb_bench_report("baseline: OBJECTS encode + decode", t_codec, FRAMES);
    free(g[0]);
    free(g[1]);
    team_config_free(&team);
    return 0;
}
