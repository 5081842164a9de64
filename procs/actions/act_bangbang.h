/* Time-optimal ("bang-bang") trajectories under speed and acceleration
 * limits, the motion primitive of the planner (as in the SSL planners of
 * TIGERs and Thunderbots).
 *
 * act_bb1: one axis from (x0, v0) to rest at xt, |v| <= vmax, |a| <= amax:
 * brake first if the robot moves away or would overshoot, then accelerate,
 * cruise at vmax if the distance allows, decelerate.  At most four parts of
 * constant acceleration.  A start faster than vmax is first slowed to vmax.
 * act_bb2: two axes that arrive together: the limits are split between the
 * axes by an angle alpha (x gets cos alpha, y sin alpha of vmax and amax, so
 * the vector stays within the limits), found by bisection so that both axes
 * take the same time.
 * Pure functions, no allocation; times in seconds from the start. */
#ifndef ACT_BANGBANG_H
#define ACT_BANGBANG_H

#define ACT_BB_PARTS 4

typedef struct {
    int n;                        /* parts */
    double t_end[ACT_BB_PARTS];   /* end time of each part, from the start */
    double acc[ACT_BB_PARTS];     /* acceleration during the part */
    double x[ACT_BB_PARTS];       /* position at the part's start */
    double v[ACT_BB_PARTS];       /* velocity at the part's start */
    double x_end;                 /* final position (the target) */
} act_bb1_t;

typedef struct {
    act_bb1_t x, y;
    double T; /* arrival time: the later axis */
} act_bb2_t;

typedef struct {
    double x, y;
} act_xy_t;

void act_bb1_plan(act_bb1_t *b, double x0, double v0, double xt, double vmax, double amax);
double act_bb1_duration(const act_bb1_t *b);
/* Position and velocity at t (t < 0: the start; beyond the end: the target, at rest). */
void act_bb1_state(const act_bb1_t *b, double t, double *x, double *v);

void act_bb2_plan(act_bb2_t *b, act_xy_t p0, act_xy_t v0, act_xy_t pt, double vmax, double amax);
void act_bb2_state(const act_bb2_t *b, double t, act_xy_t *p, act_xy_t *v);
#endif
