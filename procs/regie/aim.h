/* The open goal seen from a point: which part of the opponent's goal a ball
 * kicked from (x, y) can reach past the robots in the way.  Every robot is a
 * circle whose shadow (the angles from the point it covers) is cut out of the
 * angle between the posts; the largest interval left is the aim.  Opponents
 * are grown by how far they move while the ball travels to them, so an
 * interval that stays open is one the keeper cannot close in time.  Own
 * frame: the goal line is x = goal_x, the goal spans |y| <= half_w. */
#ifndef REGIE_AIM_H
#define REGIE_AIM_H

typedef struct {
    double x, y, r; /* a circle the ball (centre) cannot pass through */
} aim_blocker_t;

typedef struct {
    double y;     /* goal-line y of the largest open interval's middle */
    double angle; /* its width seen from the point, rad; 0 = the goal is closed */
} aim_open_t;

/* How opponents are grown: they react after `react` s, then accelerate at
 * `accel` up to `vmax`, while a shot rolls at `ball_speed`. */
typedef struct {
    double ball_speed, react, accel, vmax;
} aim_model_t;

extern const aim_model_t aim_default_model;

/* Distance a robot covers in t seconds under the model. */
double aim_reach(const aim_model_t *m, double t);

/* The largest open interval of the goal from (px, py); blockers farther from
 * the goal line than the point are ignored (they are behind the shot).  An
 * interval containing the angle toward prefer_y counts 1.25 times its width
 * in the choice (last frame's aim: no flicker between two equal gaps); pass
 * NAN for no preference.  A closed goal gives angle 0 and y 0. */
aim_open_t aim_open_goal(double px, double py, double goal_x, double half_w, const aim_blocker_t *b, int n,
                         double prefer_y);
#endif
