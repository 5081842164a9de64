/* The thesis's own collision avoidance (§4.7.2, Abb. 4.9, 4.10), kept as
 * the planner mode "catalogue": the robot drives its own track elements
 * (firmware track catalogue, Tab. 3.4) and the master only chooses them.
 *
 *  - The target is approached by straight moves of at most `reach` (about
 *    1 m): a farther goal gives an intermediate target on the way.
 *  - An obstacle on the straight line is passed by replacing the straight
 *    element with an avoidance arc that keeps the target: early avoidance
 *    (bulge at 29 % of the chord) for an obstacle in the first 40 %, late
 *    avoidance (71 %) for one in the last 40 %, long avoidance (a plateau
 *    from 25 % to 75 %) between; the side away from the obstacle, the
 *    width so that the bulge clears it by both radii plus `margin`.
 *  - An obstacle in the arc drops the target: the action plans anew with
 *    intermediate targets turned aside (±15° .. ±120°, shorter); if none is
 *    free the result is BLOCKED (the robot holds).
 * The shapes are the firmware's own (rc_track_point), so what is checked
 * is what the robot drives.  Obstacles count where they are now and where
 * their forecast puts them when the robot passes. */
#ifndef ACT_CATALOGUE_H
#define ACT_CATALOGUE_H
#include "act_config.h"
#include "act_obstacles.h"
#include "xb_track_element_t.h"

enum { ACT_CAT_ARRIVED = 0, ACT_CAT_STRAIGHT, ACT_CAT_AVOID, ACT_CAT_BLOCKED };

typedef struct {
    int result;                 /* ACT_CAT_* */
    xb_track_element_t el;      /* relative to the robot pose (chain = false) */
    act_xy_t target, end;       /* the (intermediate) target = the element's end, field frame */
    bool intermediate;          /* target != goal */
    double T;                   /* expected duration of the firmware's profile, s */
    act_xy_t obstacle;          /* the obstacle avoided (AVOID) */
} act_cat_plan_t;

/* accel: the robot's max_accel (the firmware profiles at half of it). */
void act_catalogue_plan(const act_catalogue_params_t *cp, double accel, const act_obstacle_t *obs, int n,
                        const act_zones_t *z, double robot_radius, double x, double y, double phi, double gx,
                        double gy, double gphi, act_cat_plan_t *out);

/* A point of an element's path at u in [0, 1], field frame, from the start pose (x, y, phi). */
act_xy_t act_catalogue_point(const xb_track_element_t *el, double x, double y, double phi, double u);
#endif
