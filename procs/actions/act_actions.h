/* The actions of Tab. 4.5 and §4.7.2-4.7.7, one function each, called once
 * per frame for one robot (inside actions, not a public API).  An action
 * resolves its parameters (docs/actions.md), plans the target pose from the
 * field situation, chooses kicker, dribbler and light barrier, and says what
 * the robot should do in an act_out_t: a goal pose for the planner, a
 * velocity (checked by the core against robots before it goes out), a track
 * element, or brake.  It keeps its phase and status in the slot. */
#ifndef ACT_ACTIONS_H
#define ACT_ACTIONS_H
#include "act_core.h"

typedef struct {
    const act_config_t *cfg;
    const act_world_t *w;
    act_core_t *core;
    int team, id;
    const act_body_t *me;
    const act_obstacle_t *obs; /* robots (not the ball), as the planner sees them */
    int n_obs;
    const act_zones_t *zones;
} act_ctx_t;

typedef void (*act_fn)(const act_ctx_t *c, act_slot_t *s, act_out_t *o);

/* Phase bookkeeping: a change of phase restarts its clock. */
void act_phase(act_slot_t *s, int64_t t, int phase, const char *name, int status);
/* params[i] if given and not 0, else def (docs/actions.md). */
double act_param(const act_action_t *a, int i, double def);
unsigned act_flags(const act_action_t *a);

enum {
    ACT_FLAG_BALL_OBSTACLE = 1, ACT_FLAG_DEFENCE = 2, ACT_FLAG_BALL_FAR = 4, ACT_FLAG_SLOW = 8, ACT_FLAG_NO_KICK = 16
};

void act_run_stop(const act_ctx_t *c, act_slot_t *s, act_out_t *o);
void act_run_goto(const act_ctx_t *c, act_slot_t *s, act_out_t *o);
void act_run_follow_object(const act_ctx_t *c, act_slot_t *s, act_out_t *o);
void act_run_find_space(const act_ctx_t *c, act_slot_t *s, act_out_t *o);
void act_run_follow_path(const act_ctx_t *c, act_slot_t *s, act_out_t *o);
void act_run_shoot(const act_ctx_t *c, act_slot_t *s, act_out_t *o);
void act_run_pass(const act_ctx_t *c, act_slot_t *s, act_out_t *o);
void act_run_receive_pass(const act_ctx_t *c, act_slot_t *s, act_out_t *o);
void act_run_line_defence(const act_ctx_t *c, act_slot_t *s, act_out_t *o);
void act_run_fetch_ball(const act_ctx_t *c, act_slot_t *s, act_out_t *o);
void act_run_formation_member(const act_ctx_t *c, act_slot_t *s, act_out_t *o);

/* Shared geometry helpers. */
static inline act_xy_t act_sub(act_xy_t a, act_xy_t b) { return (act_xy_t){a.x - b.x, a.y - b.y}; }
static inline act_xy_t act_add(act_xy_t a, act_xy_t b) { return (act_xy_t){a.x + b.x, a.y + b.y}; }
static inline act_xy_t act_scale(act_xy_t a, double k) { return (act_xy_t){a.x * k, a.y * k}; }
static inline double act_dot(act_xy_t a, act_xy_t b) { return a.x * b.x + a.y * b.y; }
static inline double act_cross(act_xy_t a, act_xy_t b) { return a.x * b.y - a.y * b.x; }
double act_norm(act_xy_t a);
act_xy_t act_unit(act_xy_t a, act_xy_t fallback);
/* Time the planner's direct motion needs from the robot to p (ignoring obstacles). */
double act_time_to(const act_ctx_t *c, act_xy_t p);
#endif
