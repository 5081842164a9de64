/* A planned motion of one robot: a bang-bang trajectory to a sub-goal that
 * is left at t_switch for a second bang-bang trajectory to the goal (the
 * direct motion has no sub-goal: t_switch = 0 and only `to_goal` is used).
 * act_motion_state() evaluates it at any t >= 0. */
#ifndef ACT_MOTION_H
#define ACT_MOTION_H
#include <stdbool.h>

#include "act_bangbang.h"

typedef struct {
    bool via;             /* true: to_sub until t_switch, then to_goal */
    act_bb2_t to_sub;
    double t_switch;
    act_bb2_t to_goal;    /* starts at t_switch */
    act_xy_t sub;         /* the sub-goal (via) */
    double T;             /* arrival at the goal */
} act_motion_t;

/* The direct motion from (p0, v0) to goal. */
void act_motion_direct(act_motion_t *m, act_xy_t p0, act_xy_t v0, act_xy_t goal, double vmax, double amax);
/* Via sub: toward sub until t_switch (at most the arrival there), then to goal. */
void act_motion_via(act_motion_t *m, act_xy_t p0, act_xy_t v0, act_xy_t sub, double t_switch, act_xy_t goal,
                    double vmax, double amax);
/* The same with the first part already planned (to_sub: act_bb2_plan from p0, v0 to sub). */
void act_motion_via_from(act_motion_t *m, const act_bb2_t *to_sub, act_xy_t sub, double t_switch, act_xy_t goal,
                         double vmax, double amax);
void act_motion_state(const act_motion_t *m, double t, act_xy_t *p, act_xy_t *v);
#endif
