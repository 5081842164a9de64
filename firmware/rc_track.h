/* Track catalogue, §3.5.7 / Tab. 3.4: path-guided positioning by elements
 * that are given in the frame of their start pose (+x forward, +y left):
 * the end point lies at `length` in `direction`, the heading turns by
 * `end_phi` uniformly along the way.  Shapes (chord frame: x along the chord):
 *   STRAIGHT, DRIBBLE, SHOT  the chord ("Drehstrecke")
 *   ARC           circle segment with sagitta `width` (0: from the start
 *                 tangent start_phi, h = L/2 tan(start_phi/2))
 *   ELLIPSE       half ellipse, semi-axes L/2 along and `width` across
 *   AVOID_EARLY   Lissajous segment x = L(1 - cos(pi u/2)), y = w sin(pi u):
 *                 the bulge peaks at 29 % of the chord
 *   AVOID_LATE    x = L sin(pi u/2), y = w sin(pi u): peak at 71 %
 *   AVOID_LONG    segment sequence (0,0) (L/4,w) (3L/4,w) (L,0)
 * The generator moves along the path at the 20 ms cycle with a speed
 * profile over the arc-length table: at most the cruise `speed` (or
 * max_speed when 0), accelerating and braking at max_accel / 2, from rest
 * to rest; with rc_track_limits the speed at each table point is also held
 * to what the curvature there allows (the normal acceleration v^2 kappa
 * within RC_PATH_SHARE of the robot's reach in that direction, the robot
 * turned as it is there: track fidelity first, §3.5.5).  The last set-point
 * is the end pose exactly.  Chained elements start where the
 * previous one's set-points ended, so a chain composes exactly.  DRIBBLE
 * ends early when the ball breaks the light barrier; SHOT arms the kicker
 * for the barrier (done by the aux automatics). */
#ifndef RC_TRACK_H
#define RC_TRACK_H
#include <stdbool.h>
#include <stdint.h>

#include "rc_params.h"
#include "rc_pose.h"
#include "xb_protocol.h"

#define RC_TRACK_QUEUE 8
#define RC_TRACK_TABLE 32 /* arc-length table resolution per element */

typedef struct {
    xb_track_params_t q[RC_TRACK_QUEUE]; /* chained elements waiting */
    uint8_t head, len;
    bool running;
    xb_track_params_t cur;
    rc_pose_t origin;         /* start pose of the running element, odometry frame */
    float s_table[RC_TRACK_TABLE + 1]; /* arc length at u = i / RC_TRACK_TABLE */
    float v_table[RC_TRACK_TABLE + 1]; /* speed profile at those points */
    float v, a;               /* profile: cruise speed, acceleration */
    float s, speed;           /* generator: distance along the path, speed there */
    const rc_params_t *limits; /* robot for the curvature limits, or none */
    rc_pose_t sp;             /* current set-point, odometry frame */
    uint32_t done;            /* elements completed */
    uint32_t started;         /* elements begun */
} rc_track_t;

void rc_track_reset(rc_track_t *t, rc_pose_t at);
/* Curvature limits from this robot's reach (kept as a pointer; NULL: none). */
void rc_track_limits(rc_track_t *t, const rc_params_t *p);
/* Point of the element's path at u in [0,1], element start frame. */
rc_pose_t rc_track_point(const xb_track_params_t *e, float u);
/* A new element: chain -> queue behind the running one (false if full);
 * otherwise replace queue and running element, starting at `from`. */
bool rc_track_add(rc_track_t *t, const xb_track_params_t *e, rc_pose_t from, float max_speed, float max_accel);
/* One generator tick of dt: advances the set-point; true while an element runs. */
bool rc_track_tick(rc_track_t *t, float dt, float max_speed, float max_accel);
/* End the running element where its set-point is now (ball caught). */
void rc_track_finish_here(rc_track_t *t, float max_speed, float max_accel);
#endif
