/* Local position control (§3.5.5): polar controller with a square-root
 * characteristic.  The distance to the set-point is turned into one speed
 * v = k sqrt(d) (the braking curve of constant deceleration k^2/2, the
 * shortest positioning time), pointing at the set-point; the heading error
 * is handled the same way.  Near zero the root is replaced by its secant so
 * the gain stays finite.  A set-point velocity (from the path generators) is
 * fed forward.  Output: body velocity in the robot frame. */
#ifndef RC_POSITION_H
#define RC_POSITION_H
#include <stdbool.h>

#include "rc_params.h"
#include "rc_pose.h"

typedef struct {
    rc_pose_t target;   /* odometry frame */
    float ff[3];        /* set-point velocity, odometry frame: vx, vy, omega */
} rc_position_t;

void rc_position_hold(rc_position_t *c, rc_pose_t target);
/* A new path set-point `next` one generator period T ahead: the target
 * restarts at `from` and moves toward `next` at the fed-forward velocity. */
void rc_position_follow(rc_position_t *c, rc_pose_t from, rc_pose_t next, float T);
/* Move the target along the fed-forward velocity for dt. */
void rc_position_advance(rc_position_t *c, float dt);
/* Body velocity (robot frame vx, vy, omega) that drives pose to the target. */
void rc_position_step(const rc_position_t *c, const rc_params_t *p, rc_pose_t pose, float body[3]);
/* Within 5 mm and 1 degree of the target (the BUSY flag of LOCAL_POSITION). */
bool rc_position_reached(const rc_position_t *c, rc_pose_t pose);
/* The characteristic alone: speed for distance d (>= 0) with gain k. */
float rc_sqrt_characteristic(float d, float k, float d_lin);
#endif
