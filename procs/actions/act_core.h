/* The actions process as a pure library (thesis §4.7.1, Abb. 4.8): per
 * robot of its team (or of its group, `ids`) the action regie assigned
 * (ACTIONS_<team>) or a person gave (USER_<team>), and per OBJECTS frame
 * the commands that carry them out (COMMANDS_<team>), each robot's action
 * state (ACTION_STATE_<team>) and the planned paths (PATHS).
 *
 * Each frame, each robot's action runs the thesis's scheme: (1) resolve
 * its parameters, (2) plan the target pose from the field situation,
 * (3) switch kicker, dribbler and light barrier, (4) correct the robot by a
 * command.  Robots are planned in id order: a later robot avoids the plans
 * an earlier one made this frame, an earlier one the later ones' plans of
 * the previous frame; opponents are braking robots (act_obstacles.h).
 *
 * Bad input (an action for the other team, an unknown code, a non-finite
 * value, a path of 0 or too many points, an id out of range) is refused
 * entry by entry, counted and reported through the report function; the
 * robot keeps its last valid action (or stays idle).  Idle robots get no
 * command (the radio's timeout stops them).  No LCM, no clock: times come
 * from the messages. */
#ifndef ACT_CORE_H
#define ACT_CORE_H
#include <stdbool.h>
#include <stdint.h>

#include "act_config.h"
#include "act_obstacles.h"
#include "act_planner.h"
#include "act_world.h"
#include "xb_action_cmd_t.h"
#include "xb_action_state_t.h"
#include "xb_paths_t.h"
#include "xb_robot_cmd_t.h"
#include "xb_user_cmd_t.h"

#define ACT_MAX_PARAMS 16      /* params of every action but FOLLOW_PATH's points */
#define ACT_NUM_ACTIONS 11     /* codes 0..10 */
#define ACT_PLAN_POINTS 30     /* points of a planned path on PATHS */

typedef struct {
    int16_t code;
    double tx, ty, tphi;
    int8_t ref_team, ref_id;
    int n_params;
    double p[ACT_MAX_PARAMS];
} act_action_t;

/* A path (FOLLOW_PATH, recorded paths, the drawn path): points and the arc
 * length at each. */
typedef struct {
    int n, cap;
    double *x, *y, *s;
} act_path_t;

enum { ACT_OUT_NONE = 0, ACT_OUT_PLAN, ACT_OUT_VELOCITY, ACT_OUT_TRACK, ACT_OUT_BRAKE };

/* What an action wants this frame; the core turns it into a command. */
typedef struct {
    int mode;
    double gx, gy, gphi;      /* PLAN: goal pose */
    double vmax, amax, wmax;  /* PLAN: limits (0 = the configured ones) */
    double vx, vy, omega;     /* VELOCITY: field frame */
    xb_track_element_t track; /* TRACK: one element (sent unchanged while it runs) */
    bool avoid_ball;          /* the ball is an obstacle ... */
    double ball_margin;       /* ... with this clearance */
    bool enter_defence;       /* may enter the defence areas */
    double wall_margin;       /* < 0: configured boundary margin; else the disc's clearance to the walls */
    bool near_field;          /* false: the centre may go up to the walls (ball at a wall) */
    int8_t kick_mode, dribbler;
    double kick_speed;
    bool stop_on_ball;
    uint16_t mates_along;     /* our robots that move with this one (a formation): checked as going on as now */
} act_out_t;

typedef struct {
    /* the action in force and where it came from */
    bool has_regie, manual;
    act_action_t regie, user;
    act_path_t regie_path, user_path; /* FOLLOW_PATH source 0 points */
    /* running state */
    bool running;
    act_action_t a;           /* == regie or user */
    const act_path_t *points; /* its FOLLOW_PATH points */
    int phase, status;
    const char *phase_name;
    char reason[96];
    int64_t t_start, t_phase;
    double start_phi;         /* heading when the action began */
    act_plan_memory_t mem;
    act_plan_t plan;
    bool have_plan;
    int64_t plan_t;
    /* the velocity last commanded (field frame): the robot's velocity one
     * frame from now, better known than the camera's lagging estimate */
    bool have_cmd;
    bool fin_latched;         /* the final track element to the goal is in force */
    xb_track_element_t fin_el;
    int64_t fin_t;
    double fin_T, fin_phi;
    act_xy_t fin_goal;
    double cmd_vx, cmd_vy, cmd_omega;
    int64_t cmd_t;
    act_out_t out;
    double target_x, target_y, target_phi;
    /* action-specific memory */
    act_path_t follow;        /* FOLLOW_PATH: the path being followed (resampled every 50 mm) */
    int follow_index;
    double follow_s;          /* progress along it, m */
    int follow_source_seq;    /* recorded/drawn path version taken */
    bool latched;             /* a track element in force */
    xb_track_element_t latch;
    int64_t latch_t;
    double latch_T;           /* its expected duration, s */
    act_xy_t latch_end;       /* its end point, field frame */
    act_xy_t latch_goal;      /* the goal it was planned for */
    double latch_phi;
    bool cat_latched;         /* catalogue mode: an element in force */
    xb_track_element_t cat_el;
    int64_t cat_t;
    double cat_T;
    act_xy_t cat_start, cat_goal;
    double cat_start_phi;
    int side;                 /* FETCH_BALL: own side of the demarcation line (+1 / -1) */
    double space_s;           /* FIND_SPACE: chosen point along the scan line (-1: none) */
    int64_t kick_seen;        /* SHOOT/PASS: kick_utime at the start (a newer one is ours) */
} act_slot_t;

typedef void (*act_report_fn)(void *ctx, const char *msg);

typedef struct {
    int64_t actions_in, refused, foreign_team, unknown_code, bad_value, bad_path, bad_objects, user_in;
    int64_t frames, commands_out, planned;
} act_stats_t;

typedef struct {
    act_config_t cfg;
    int team;
    uint16_t ids;          /* bit i: robot i is ours */
    char source[64];       /* robot_cmd_t.source */
    act_slot_t slot[ACT_IDS];
    act_world_t world;
    act_checker_t checker; /* scratch of the planner */
    act_obstacle_t obs[ACT_MAX_OBSTACLES];
    act_zones_t zones;
    act_path_t recorded[ACT_TEAMS][ACT_IDS]; /* recorded paths from PATHS */
    int recorded_seq[ACT_TEAMS][ACT_IDS];
    act_path_t drawn;      /* last path drawn on USER_<team> */
    int drawn_seq;
    act_stats_t st;
    act_report_fn report;
    void *report_ctx;
    struct fm_set *formations; /* NULL: none (formation_set.h; virtual ids on ACTIONS, formation kinds on USER) */
    int64_t seq_cmd, seq_state, seq_paths;
    /* output buffers (valid until the next call) */
    xb_robot_command_t cmd[ACT_IDS];
    xb_track_element_t track[ACT_IDS];
    xb_robot_action_state_t state[ACT_IDS];
    char state_phase[ACT_IDS][32], state_reason[ACT_IDS][96];
    xb_path_t path[ACT_IDS];
    double path_x[ACT_IDS][ACT_PLAN_POINTS], path_y[ACT_IDS][ACT_PLAN_POINTS];
    int64_t path_t[ACT_IDS][ACT_PLAN_POINTS];
} act_core_t;

typedef struct {
    xb_robot_cmd_t cmd;       /* COMMANDS_<team> */
    xb_action_state_t state;  /* ACTION_STATE_<team> */
    bool paths_due;
    xb_paths_t paths;         /* PATHS (planned), when due */
} act_output_t;

/* cfg is copied.  Returns 0. */
int act_core_init(act_core_t *c, const act_config_t *cfg, int team, uint16_t ids, const char *source,
                  act_report_fn report, void *report_ctx);
void act_core_free(act_core_t *c);

/* ACTIONS_<team>: returns the entries refused. */
int act_core_on_actions(act_core_t *c, const xb_action_cmd_t *m);
/* USER_<team>: returns 1 if refused. */
int act_core_on_user(act_core_t *c, const xb_user_cmd_t *m);
/* An action for one of our robots as if regie gave it (a formation's
 * member or head); points: FOLLOW_PATH source 0's.  Clearing stops it. */
void act_core_set_action(act_core_t *c, int id, const act_action_t *a, const act_path_t *points);
void act_core_clear_action(act_core_t *c, int id);
/* PATHS: recorded paths (planned ones are ignored). */
void act_core_on_paths(act_core_t *c, const xb_paths_t *m);
/* OBJECTS: the frame's outputs, stamped utime = now. */
void act_core_on_objects(act_core_t *c, const xb_objects_t *m, int64_t now, act_output_t *out);

const char *act_action_name(int code);
/* Index of the flags parameter of an action code (docs/actions.md), -1 if it has none. */
int act_flags_index(int code);
/* Code of a name ("goto", "GOTO", "follow-path" ...), -1 if none. */
int act_action_code(const char *name);

/* Paths: set from points (resampled at `spacing` if > 0), free. */
int act_path_set(act_path_t *p, const double *x, const double *y, int n, double spacing);
void act_path_free(act_path_t *p);
/* The point at arc length s (clamped), and the unit tangent there. */
void act_path_at(const act_path_t *p, double s, act_xy_t *pt, act_xy_t *tangent);
/* Arc length of the point of the path nearest to q, searched from s_from to s_from + window. */
double act_path_project(const act_path_t *p, act_xy_t q, double s_from, double window);
#endif
