/* Plays as data (config/plays/NAME.cfg, docs/regie.md): when a play applies
 * (game states, stances, team size, a condition, a priority), when it ends,
 * its roles in the order they are filled, and per role the rules that give
 * its robot an action (the first rule whose condition holds, like the
 * cascade of Tab. 4.6).  Every number may be an expression (expr.h). */
#ifndef REGIE_PLAY_H
#define REGIE_PLAY_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "expr.h"

#define PLAY_MAX_ROLES 12
#define ROLE_MAX_RULES 12
#define REGIE_MAX_PLAYS 48

/* Game states a play is for (from REFEREE; "running" without a referee). */
typedef enum {
    GAME_HALT, GAME_STOP, GAME_TIMEOUT, GAME_KICKOFF_OURS, GAME_KICKOFF_THEIRS, GAME_PENALTY_OURS,
    GAME_PENALTY_THEIRS, GAME_FREE_OURS, GAME_FREE_THEIRS, GAME_PLACEMENT_OURS, GAME_PLACEMENT_THEIRS,
    GAME_RUNNING, GAME_COUNT
} game_state_t;
extern const char *const game_state_names[GAME_COUNT];

typedef enum { REF_NONE, REF_BALL, REF_ROLE, REF_OPP1, REF_OPP2, REF_OPP3, REF_THEIR_GOALIE } rule_ref_t;

typedef struct {
    expr_t when;                 /* "if": empty = always */
    int action;                  /* robot_action_t.ACTION_* */
    bool has_target, has_phi, has_line;
    expr_t target[2], phi, line[4];
    expr_t speed, distance, tolerance, width;
    bool redirect, bring, receive_point, ball_obstacle;
    rule_ref_t ref;
    char ref_role[24];           /* REF_ROLE: the role whose robot is referenced */
} play_rule_t;

typedef struct {
    char name[24];
    int count;                   /* copies of the role (k = 0..count-1) */
    bool keeper;                 /* the referee's goalkeeper takes it; may enter the defence area */
    bool has_position;
    expr_t position[2];          /* where the role wants its robot: the assignment cost is the distance */
    expr_t cost;                 /* or this cost expression */
    play_rule_t rules[ROLE_MAX_RULES];
    int num_rules;
} play_role_t;

typedef struct {
    char name[32];
    char file[160];
    uint32_t games;              /* bit per game_state_t */
    uint8_t stances;             /* bit per stance (0 defensive, 1 moderate, 2 attacking) */
    int min_robots, max_robots;
    expr_t applies, ends;
    char applies_text[120];      /* for "why" */
    double priority, max_time;   /* max_time 0 = none */
    play_role_t roles[PLAY_MAX_ROLES];
    int num_roles;
} play_t;

typedef struct {
    play_t plays[REGIE_MAX_PLAYS];
    int count;
} playbook_t;

/* Adds the plays of one file (a "plays = ( ... );" list); 0, or -1 with the
 * reason naming file, play, role and key in err. */
int playbook_load_file(playbook_t *b, const char *path, char *err, size_t errlen);
void playbook_free(playbook_t *b);
int playbook_find(const playbook_t *b, const char *name);
int action_code(const char *name);   /* "GOTO" -> ACTION_GOTO, -1 unknown */
const char *action_name(int code);
int stance_code(const char *name);    /* "defensive" 0, "moderate" 1, "attacking" 2, -1 */
extern const char *const stance_names[3];
#endif
