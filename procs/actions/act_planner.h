/* The default planner ("bangbang"): a time-parameterised trajectory to the
 * goal under the robot's limits, checked against moving obstacles and the
 * zones (act_obstacles.h); when the direct one collides, sub-goals are
 * sampled (a ring around the robot, points beside the obstacle hit, random
 * points around the way, and last frame's choice) and the motion "toward the
 * sub-goal, then to the goal" that arrives first without collision wins.
 * If nothing is free, the sub-goals are tried again at the robot's
 * emergency acceleration; failing that, the candidate that digs least into
 * the clearances wins, and braking to a stop (normal and hard) competes; a
 * robot that stands with nothing free goes to a free point nearer the goal
 * or out of a clearance it stands in instead (PARTIAL).  Re-planned every frame from the tracked state;
 * the command is the chosen motion's velocity `lookahead` seconds ahead (the
 * firmware's dynamics controller ramps to it), and the heading follows its
 * own bang-bang profile.  The goal is first moved out of the zones and out
 * of robots that stand on it.  Pure: the memory between frames and the
 * random generator's state are in act_plan_memory_t. */
#ifndef ACT_PLANNER_H
#define ACT_PLANNER_H
#include <stdbool.h>
#include <stdint.h>

#include "act_obstacles.h"

typedef struct {
    double vmax, amax;        /* m/s, m/s^2 */
    double wmax, alpha_max;   /* rad/s, rad/s^2 */
    double lookahead;         /* s */
    double horizon;           /* s checked at most */
    int random_samples;       /* random sub-goals per plan */
    double emergency;         /* nothing free: try again with amax times this (1 = never) */
} act_planner_params_t;

typedef struct {
    bool have_sub;
    act_xy_t sub;
    double switch_at;    /* when the chosen motion leaves the sub-goal for the goal (the caller's clock, s) */
    uint64_t rng;
    bool partial;        /* last frame's result was PARTIAL: it goes on while the robot moves */
} act_plan_memory_t;

/* PARTIAL: nothing to the goal was free and the robot stood: a free motion to a better point */
enum { ACT_PLAN_DIRECT = 0, ACT_PLAN_VIA = 1, ACT_PLAN_BEST_EFFORT = 2, ACT_PLAN_BRAKE = 3, ACT_PLAN_PARTIAL = 4 };

typedef struct {
    double x, y, phi, vx, vy, omega; /* field frame */
} act_state_t;

typedef struct {
    act_motion_t motion;
    act_bb1_t rot;
    act_xy_t goal;          /* the goal planned to (after moving it out of zones and robots) */
    double vx, vy, omega;   /* command, field frame */
    int result;             /* ACT_PLAN_* */
    act_check_t check;      /* of the chosen motion */
    int candidates;         /* motions considered (one that cannot beat the best free one is not checked) */
} act_plan_t;

void act_plan_memory_init(act_plan_memory_t *m, uint64_t seed);

/* Plans from s at time now (s, any monotone clock) to the goal pose.
 * checker is scratch space (large).  Last frame's choice is kept with its
 * switch time, so a sub-goal is left when planned, not ever later. */
void act_plan(const act_planner_params_t *pp, act_checker_t *checker, const act_obstacle_t *obs, int n_obs,
              const act_zones_t *zones, double robot_radius, const act_state_t *s, double now, double goal_x,
              double goal_y, double goal_phi, act_plan_memory_t *mem, act_plan_t *out);

/* The motion's path as points every dt seconds (for PATHS), at most max; returns the count. */
int act_plan_points(const act_plan_t *p, double dt, int max, double *x, double *y, double *t);
#endif
