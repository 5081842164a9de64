/* The team level (thesis §4.7.1, §4.7.8): per OBJECTS frame the regie reads
 * the game state from REFEREE, lets the strategy agent choose a stance (at
 * its slower rate), keeps or chooses a play, assigns the play's roles to the
 * team's robots by minimum total cost (Hungarian, with hysteresis), and gives
 * each robot the action of the first rule of its role that holds.  A pure
 * library: messages in, the ACTIONS_<team> and REGIE_STATE_<team> content out. */
#ifndef REGIE_H
#define REGIE_H
#include <stdbool.h>
#include <stdint.h>

#include "play.h"
#include "regie_vars.h"
#include "team.h"
#include "xb_action_cmd_t.h"
#include "xb_objects_t.h"
#include "xb_params.h"
#include "xb_referee_t.h"
#include "xb_regie_state_t.h"
#include "xb_user_cmd_t.h"

#define REGIE_MAX_ROBOTS 16
#define REGIE_MAX_PARAMS 8

typedef struct {
    int team, id;
    double x, y, phi;      /* own frame */
} regie_robot_t;

/* The scalar content of a REFEREE message the regie uses. */
typedef struct {
    int command, counter, stage, next_command, score[2], keeper[2];
    int64_t stage_left_us;
    bool designated_valid, blue_on_positive;
    double dx, dy;
} regie_ref_msg_t;

typedef struct {
    const team_config_t *cfg;
    xb_field_params_t field;
    double robot_radius;
    int team;              /* 0 yellow, 1 blue */
    /* the referee's latest word, applied at the start of the next frame (in
     * lockstep a REFEREE answering frame N always precedes frame N + 1, so the
     * decisions do not depend on which of REFEREE and OBJECTS came first) */
    bool ref_pending;
    regie_ref_msg_t pending;
    bool have_ref;
    int command, prev_command, stage, counter, next_command;
    int64_t stage_left_us;
    bool designated_valid;
    double dx, dy;         /* field frame */
    bool blue_on_positive;
    int score[2], keeper[2];
    /* the ball since the last command */
    bool in_play, cmd_ball_set;
    double cmd_bx, cmd_by;
    int game;              /* game_state_t */
    /* the world of this frame, own frame */
    int64_t now;
    double s;              /* +1: we attack +x; field = s * own */
    regie_robot_t ours[REGIE_MAX_ROBOTS], theirs[REGIE_MAX_ROBOTS];
    int n_ours, n_theirs;
    int opp_by_ball[REGIE_MAX_ROBOTS]; /* indices of theirs, nearest to the ball first */
    int their_goalie;      /* index into theirs, -1 */
    double last_open_y;    /* last frame's open_y (own frame), NAN none: the aim keeps its gap */
    /* me_open_y / me_open_angle of each of ours, computed at its first
     * regie_set_me of the frame (the cost matrix asks every robot once per
     * slot: 11 x 11 open-goal scans a frame otherwise) */
    bool me_open_known[REGIE_MAX_ROBOTS];
    double me_open_y[REGIE_MAX_ROBOTS], me_open_angle[REGIE_MAX_ROBOTS];
    double vals[V_COUNT];
    /* decisions */
    strategy_t strategy;
    int play;              /* index into the playbook, -1 none */
    int64_t play_start;
    bool pinned;
    char why[160];
    char held_role[REGIE_MAX_ROBOTS][24]; /* per robot id: the role (and copy) held last frame */
    int held_k[REGIE_MAX_ROBOTS];
    int held_action[REGIE_MAX_ROBOTS];    /* per robot id: its action last frame (me_action), -1 none */
    /* output of the last frame */
    int num_actions;
    xb_robot_action_t actions[REGIE_MAX_ROBOTS];
    double params[REGIE_MAX_ROBOTS][REGIE_MAX_PARAMS];
    int num_roles;
    xb_regie_role_t roles[REGIE_MAX_ROBOTS];
    char role_names[REGIE_MAX_ROBOTS][28];
    int64_t frame_utime;
    bool state_changed;    /* play, stance or a role's robot changed this frame */
} regie_t;

void regie_init(regie_t *g, const team_config_t *cfg, const xb_field_params_t *field, double robot_radius, int team);
/* A REFEREE message: takes effect at the next regie_frame. */
void regie_referee(regie_t *g, const xb_referee_t *m);
/* USER_<team> KIND_REGIE: name = a play to pin, "" or "auto" to release; 0, or -1 with err. */
int regie_user(regie_t *g, const xb_user_cmd_t *m, char *err, size_t errlen);
/* One world frame: decisions into g's output; returns robots / ball ignored as malformed. */
int regie_frame(regie_t *g, const xb_objects_t *o);
/* The outputs as messages (utime, seq, source left to the caller; arrays point into g). */
void regie_action_msg(regie_t *g, xb_action_cmd_t *m);
void regie_state_msg(regie_t *g, xb_regie_state_t *m);
/* Whether two action lists differ beyond 2 cm / 0.05 rad in targets (on-change publishing). */
bool regie_actions_differ(const xb_robot_action_t *a, int na, const xb_robot_action_t *b, int nb);

/* internal: regie_world.c */
int regie_world(regie_t *g, const xb_objects_t *o);
void regie_set_me(regie_t *g, const regie_robot_t *r, int k, int kn);
#endif
