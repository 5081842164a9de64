/* Local position control (§3.5.5): polar controller with a square-root
 * characteristic.  The distance to the set-point is turned into one speed
 * v = k sqrt(d) (the braking curve of constant deceleration k^2/2, the
 * shortest positioning time), pointing at the set-point; the heading error
 * is handled the same way.  Near zero the root is replaced by its secant so
 * the gain stays finite.  A set-point velocity (from the path generators) is
 * fed forward.  Output: body velocity in the robot frame.
 *
 * Path set-points arrive every generator period T (20 ms).  The target runs
 * one period behind them on a Catmull-Rom spline through the set-points, so
 * its velocity is continuous: with a piecewise-linear target the fed-forward
 * velocity stepped every 20 ms, the dynamics controller answered each step
 * with a burst of full force, and the wheels slipped in pulses that the
 * odometry's slip model (and the wheels' own inertia) could not follow. */
#ifndef RC_POSITION_H
#define RC_POSITION_H
#include <stdbool.h>

#include "rc_params.h"
#include "rc_pose.h"

typedef struct {
    rc_pose_t target;   /* odometry frame */
    float ff[3];        /* set-point velocity, odometry frame: vx, vy, omega */
    rc_pose_t knot[4];  /* the last four path set-points; the target runs from knot[1] to knot[2] */
    float tau, period;  /* time into that segment, generator period (s) */
    bool path;          /* following set-points (else holding target) */
    bool waiting;       /* path started, first set-point not yet pushed */
} rc_position_t;

void rc_position_hold(rc_position_t *c, rc_pose_t target);
/* A path starts at `from` (where the target is now). */
void rc_position_start(rc_position_t *c, rc_pose_t from, float period);
/* The next path set-point, one generator period after the previous one. */
void rc_position_push(rc_position_t *c, rc_pose_t next);
/* The path has ended at its last set-point: repeats it so the target comes
 * to rest there; true once it has (then it holds). */
bool rc_position_settle(rc_position_t *c);
/* Move the target along the path for dt. */
void rc_position_advance(rc_position_t *c, float dt);
/* Body velocity (robot frame vx, vy, omega) that drives pose to the target. */
void rc_position_step(const rc_position_t *c, const rc_params_t *p, rc_pose_t pose, float body[3]);
/* Within 5 mm and 1 degree of the target (the BUSY flag of LOCAL_POSITION). */
bool rc_position_reached(const rc_position_t *c, rc_pose_t pose);
/* The characteristic alone: speed for distance d (>= 0) with gain k. */
float rc_sqrt_characteristic(float d, float k, float d_lin);
#endif
