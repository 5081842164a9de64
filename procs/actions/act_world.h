/* The field situation one frame of actions works on: every robot and the
 * ball from OBJECTS (checked: a non-finite value or an id out of range
 * drops that entry and is reported), the field's geometry, and the ball's
 * motion model (rolling with constant deceleration: the tracker's velocity
 * is the rolling speed; a fresh kick slides first). */
#ifndef ACT_WORLD_H
#define ACT_WORLD_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "act_bangbang.h"
#include "xb_objects_t.h"
#include "xb_params.h"

#define ACT_TEAMS 2
#define ACT_IDS 16

typedef struct {
    bool valid;
    double x, y, phi, vx, vy, omega;
    double ax, ay; /* field frame, m/s^2 (the tracker's low-passed estimate) */
    bool measured; /* confirmed and seen in this frame (not coasted): a pose fix for the firmware */
} act_body_t;

typedef struct {
    bool valid, moving, held;
    double x, y, vx, vy;
    int8_t touch_team, touch_id;
    int64_t kick_utime;
} act_ball_t;

typedef struct {
    int64_t t;           /* the time the states hold for (OBJECTS predict_utime), us */
    int64_t frame_utime; /* capture time of the frame */
    act_body_t robot[ACT_TEAMS][ACT_IDS];
    act_ball_t ball;
} act_world_t;

/* Fills w from m; returns the entries dropped (each described in why, the last one). */
int act_world_from_objects(act_world_t *w, const xb_objects_t *m, char *why, size_t whylen);

/* Ball prediction: position and speed t seconds ahead (rolling, decel). */
void act_ball_predict(const act_ball_t *b, double decel, double t, act_xy_t *p, act_xy_t *v);
/* Where the ball comes to rest. */
act_xy_t act_ball_rest(const act_ball_t *b, double decel);
/* Kick speed (m/s) that makes a kicked ball arrive at distance d with speed v_end
 * (slides at slide_decel to 5/7 of its speed, then rolls at roll_decel). */
double act_kick_speed_for(double d, double v_end, double slide_decel, double roll_decel);
/* Speed of a ball kicked with v0 after d metres (0 if it stopped before). */
double act_ball_speed_after(double v0, double d, double slide_decel, double roll_decel);

/* Field: the goal centre of a side (0 = -x, 1 = +x). */
act_xy_t act_goal_centre(const xb_field_params_t *f, int side);
#endif
