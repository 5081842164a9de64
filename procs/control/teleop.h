/* Keyboard teleoperation: keys change a body-velocity set-point.
 *   w/s forward/back   a/d left/right   q/e turn left/right
 *   space stop   k kick   f dribbler on/off   x quit
 * Each press adds one step (0.25 m/s, 1 rad/s) up to the limits. Pure. */
#ifndef TELEOP_H
#define TELEOP_H
#include <stdbool.h>

#include "xb_robot_command_t.h"

typedef struct {
    double vx, vy, omega;
    double v_step, w_step, v_max, w_max;
    bool kick, dribbler, quit;
} teleop_t;

void teleop_init(teleop_t *t);
/* Returns false for a key that means nothing. */
bool teleop_key(teleop_t *t, int key);
/* The command to send now; a kick is sent once. */
void teleop_command(teleop_t *t, xb_robot_command_t *out);
#endif
