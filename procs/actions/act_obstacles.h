/* What a robot must not touch, and the check of a planned motion against it.
 *
 * Obstacles move: a team mate along its own planned motion (MOTION), an
 * opponent as a braking robot (BRAKING: for a reaction time `react` it goes
 * on as it does now, with its present acceleration, then it slows at `decel`
 * until it stands: we cannot know its plan, and a robot that does not see
 * us keeps going at first), the ball as a rolling ball (ROLLING), or they stand
 * (STATIC).  Each has a body radius, a clearance margin, and a growth of
 * that margin per second of prediction (uncertainty of the forecast).
 * Zones are where the robot's centre may not go: outside the field
 * boundary, into a defence area (a capsule around the goal's front, the
 * SSL 2008 "D"), into a goal.
 *
 * act_checker_prepare() tabulates every obstacle's position at the sample
 * times once (a row whose obstacle is unchanged since the last prepare on
 * the same checker is kept: the opponents for every robot of a frame);
 * act_check_motion() then tests any number of candidate motions
 * against the table: the first sample where the robot comes closer to an
 * obstacle than the radii plus margins, or leaves the allowed zone.  A robot
 * that already overlaps something at t = 0 (noise, a robot standing on the
 * target) may move out of it: that obstacle counts only once the overlap
 * gets deeper.  Pure, no allocation. */
#ifndef ACT_OBSTACLES_H
#define ACT_OBSTACLES_H
#include <stdbool.h>
#include <stdint.h>

#include "act_motion.h"

#define ACT_MAX_OBSTACLES 40
#define ACT_CHECK_SAMPLES 112

enum { ACT_OBS_STATIC = 0, ACT_OBS_BRAKING = 1, ACT_OBS_MOTION = 2, ACT_OBS_ROLLING = 3 };

typedef struct {
    int kind;
    int8_t team, id;            /* the robot, or -1/-1 for the ball */
    act_xy_t p, v;              /* at t = 0 */
    act_xy_t a;                 /* BRAKING: acceleration kept during the reaction time */
    double vcap;                /* BRAKING: ... up to this speed (0: 2 m/s) */
    double radius;              /* body radius, m */
    double margin;              /* clearance wanted beyond both radii, m */
    double grow;                /* extra clearance per second of prediction, m/s ... */
    double grow_max;            /* ... up to this, m */
    double decel;               /* BRAKING, ROLLING, m/s^2 */
    double react;               /* BRAKING: s at constant velocity before it brakes */
    double speed_margin;        /* s: more clearance the faster we pass (m per m/s of our speed) */
    const act_motion_t *motion; /* MOTION: the mate's plan ... */
    double motion_t0;           /* ... whose time at our t = 0 is this */
} act_obstacle_t;

typedef struct {
    double x_max, y_max;        /* centre inside |x| <= x_max, |y| <= y_max */
    bool defence[2];            /* keep out of the defence area at -x [0], +x [1] */
    double def_x, def_half;     /* capsule axis: the segment x = +-def_x, |y| <= def_half */
    double def_radius;          /* capsule radius for the centre (area radius + robot radius + margin) */
    double goal_x, goal_half;   /* goal boxes for the centre: |x| > goal_x and |y| < goal_half */
} act_zones_t;

/* What row j of the table was computed from (act_checker_prepare keeps a
 * row's positions while its obstacle stays the same). */
typedef struct {
    int n_pos, n_rr;        /* samples of ox/oy, of rr valid (0: none) */
    act_obstacle_t o;       /* the obstacle (its motion pointer is not compared: ...) */
    act_motion_t motion;    /* ... MOTION: the motion's content */
    double robot_radius;    /* rr's */
} act_row_key_t;

/* Zeroed before its first use (static, calloc, memset): the row keys start empty. */
typedef struct {
    int n_obs, n_t;
    double t[ACT_CHECK_SAMPLES];
    float ox[ACT_CHECK_SAMPLES][ACT_MAX_OBSTACLES];
    float oy[ACT_CHECK_SAMPLES][ACT_MAX_OBSTACLES];
    float rr[ACT_CHECK_SAMPLES][ACT_MAX_OBSTACLES]; /* squared clearance radius */
    double start_gap[ACT_MAX_OBSTACLES];             /* gap at t = 0 (negative: overlapping) */
    double speed_margin[ACT_MAX_OBSTACLES];
    double start_zone;                               /* zone clearance at t = 0 */
    act_zones_t zones;
    double robot_radius;
    act_row_key_t key[ACT_MAX_OBSTACLES];
} act_checker_t;

typedef struct {
    double t_hit;     /* first collision, s (INFINITY: none within the horizon) */
    int what;         /* obstacle index, ACT_HIT_ZONE, or ACT_HIT_NONE */
    double min_gap;   /* smallest gap (beyond the margins) up to 1 s after the first collision, m */
} act_check_t;

#define ACT_HIT_NONE (-1)
#define ACT_HIT_ZONE (-2)

void act_obstacle_at(const act_obstacle_t *o, double t, act_xy_t *p);
/* Clearance of a centre position from the forbidden zones (> 0 inside the allowed area). */
double act_zone_clearance(const act_zones_t *z, act_xy_t p);
/* The allowed point nearest to p (p itself if allowed), with extra clearance. */
act_xy_t act_zone_project(const act_zones_t *z, act_xy_t p, double extra);

/* Samples: every 20 ms up to 1 s, then every 50 ms up to horizon (at most 4.05 s). */
void act_checker_prepare(act_checker_t *c, const act_obstacle_t *obs, int n, const act_zones_t *zones,
                         double robot_radius, act_xy_t start, double horizon);
/* Drops the kept rows: the next prepare computes every row afresh. */
void act_checker_forget(act_checker_t *c);
/* Checks m from t = 0 to until (s). */
void act_check_motion(const act_checker_t *c, const act_motion_t *m, double until, act_check_t *out);
/* The same, but it stops at the first collision (min_gap then covers only
 * the samples up to it): for a motion that only matters when free. */
void act_check_motion_free(const act_checker_t *c, const act_motion_t *m, double until, act_check_t *out);
#endif
