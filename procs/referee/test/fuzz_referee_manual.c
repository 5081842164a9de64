/* libFuzzer target: any text as a person's referee command (USER_REFEREE name),
 * then a few frames of a world with the ball in play: the referee's state must
 * stay consistent (command in range, scores and fouls non-negative). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "referee.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static referee_t r;
    referee_config_t cfg;
    xb_field_params_t f = {.length = 6.05, .width = 4.05, .goal_width = 0.7, .goal_depth = 0.18,
                           .center_circle_radius = 0.5, .defense_radius = 0.5, .defense_stretch = 0.35,
                           .ball_radius = 0.0215};
    referee_config_default(&cfg, &f);
    referee_init(&r, &cfg);
    char text[200], err[240];
    /* several commands separated by newlines */
    size_t i = 0;
    xb_robot_state_t robots[2] = {{.team = 0, .id = 0, .x = -1}, {.team = 1, .id = 0, .x = 1}};
    xb_objects_t o = {.num_robots = 2, .robots = robots, .ball = {.valid = true, .x = 0.3, .y = 0.2}};
    int64_t t = 1000000;
    while (i < size) {
        size_t n = 0;
        while (i < size && data[i] != '\n' && n < sizeof text - 1)
            text[n++] = (char)data[i++];
        text[n] = 0;
        i++;
        referee_manual(&r, text, err, sizeof err);
        for (int k = 0; k < 5; k++) {
            t += 20000;
            o.frame_utime = t;
            o.ball.x += 0.01;
            referee_frame(&r, &o);
        }
        if (r.command < 0 || r.command > 17 || r.score[0] < 0 || r.score[1] < 0 || r.fouls[0] < 0 || r.fouls[1] < 0)
            abort();
    }
    return 0;
}
