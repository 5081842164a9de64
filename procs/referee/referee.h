/* The automatic referee of a simulated match (thesis §4.3, planned there), a
 * pure library: OBJECTS frames, simulator contacts and a person's commands in;
 * the state of a REFEREE message and ball placements out.  Its clock is the
 * frame time of the OBJECTS it is given, so a replay gives the same decisions.
 *
 * Game flow (SSL semantics, numbering of xb_referee_t): HALT at the start,
 * STOP, PREPARE_KICKOFF, NORMAL_START; the ball is in play once it moved
 * 0.05 m from its restart spot, or at FORCE_START.  Rules in play: goal (score,
 * kick-off for the other team), ball out over the touch or goal line (free
 * kick for the team that did not touch it last; corner or goal kick), ball
 * faster than the limit, robot crash above a relative speed (the faster robot
 * is at fault), attacker touching the ball in the opponent's defence area
 * (free kick), a defender other than the keeper touching it in its own area
 * (penalty), no progress (ball still for a while: STOP then FORCE_START).
 * Outside play: STOP distance and speed, motion in HALT (fouls counted),
 * restart not taken in time (FORCE_START), ball placement by the simulator or
 * by the team.  Match time runs except in HALT; two halves with a break. */
#ifndef REFEREE_H
#define REFEREE_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "xb_objects_t.h"
#include "xb_params.h"
#include "xb_referee_t.h"

#define REF_MAX_ROBOTS 16 /* per team */

typedef struct {
    xb_field_params_t field;
    char team_name[2][32];
    int keeper[2];            /* goalkeeper ids: yellow, blue */
    int max_bots;             /* robots allowed per team */
    bool blue_on_positive;    /* blue defends the goal at +x */
    int first_kickoff;        /* team taking the first kick-off (0 yellow, 1 blue) */
    double half_s;            /* length of a half, s */
    double break_s;           /* half-time break, s */
    double start_delay_s;     /* HALT at the start before the first STOP, s */
    double ball_speed_max;    /* m/s */
    double crash_speed;       /* relative speed of an opponent collision that is a foul, m/s */
    double crash_fault_diff;  /* speed difference below which both robots are at fault (no free kick), m/s */
    double robot_radius;      /* m (contacts from OBJECTS, touches) */
    double stop_distance;     /* distance to keep from the ball in STOP, m */
    double stop_speed;        /* robot speed limit in STOP, m/s */
    double halt_speed;        /* speed counted as motion in HALT, m/s */
    double stop_grace_s;      /* after STOP/HALT before the distance and speed rules count, s */
    double stop_persist_s;    /* a breach of them must last this long to be a foul, s */
    double stop_min_s;        /* STOP lasts at least this long before the restart, s */
    double stop_max_s;        /* restart given after this long in STOP even if robots are not clear, s */
    double prepare_min_s;     /* PREPARE lasts at least, s */
    double prepare_max_s;     /* NORMAL_START after this long in PREPARE at the latest, s */
    double restart_time_s;    /* a kick-off / free kick / penalty must be taken within, s (then FORCE_START) */
    double no_progress_s;     /* ball moved less than 0.05 m for this long in play: no progress, s */
    double placement_time_s;  /* a team's ball placement must be done within, s */
    double placement_tol;     /* ball within this of the designated position counts as placed, m */
    bool placement_by_team;   /* true: BALL_PLACEMENT_<team> command; false: the simulator places the ball */
    double line_margin;       /* restart spots stay this far inside the lines, m */
    double area_margin;       /* and this far outside the defence areas, m */
    double goal_kick_distance; /* goal kick spot from the goal line, m */
    double penalty_distance;  /* penalty mark from the goal line, m */
    bool contacts_from_objects; /* find robot crashes in OBJECTS (else only from referee_contact) */
} referee_config_t;

/* Defaults for a field (rule values of the SSL, times chosen for simulation). */
void referee_config_default(referee_config_t *c, const xb_field_params_t *field);
/* Reads referee.* settings of a libconfig file over the defaults; 0, or -1 with err. */
int referee_config_load(referee_config_t *c, const char *path, char *err, size_t errlen);

typedef struct {
    int team, id;
    double x, y, vx, vy;
} ref_robot_t;

typedef struct {
    referee_config_t cfg;
    /* published state */
    int stage;
    int64_t stage_left_us;
    int command, next_command;
    int32_t counter;
    int64_t command_utime;
    int score[2], fouls[2];
    bool designated_valid;
    double dx, dy;
    int event, event_team, event_robot;
    char reason[160];
    int64_t action_left_us;   /* -1 none */
    int64_t match_us;
    bool changed;             /* something worth publishing at once since the last take */
    /* the world of the latest frame */
    int64_t now;
    bool started;
    ref_robot_t robots[2 * REF_MAX_ROBOTS];
    int num_robots;
    ref_robot_t prev[2 * REF_MAX_ROBOTS];
    int num_prev;
    bool ball_valid;
    double bx, by, bvx, bvy;
    int touch_team, touch_id;       /* last robot that touched the ball */
    double touch_x, touch_y;        /* where the ball was then */
    double kick_speed_now;          /* speed of a kick reported in this frame, 0 none */
    uint32_t touching[2];           /* robots touching now (bit per id) */
    uint32_t contact_pairs[REF_MAX_ROBOTS]; /* yellow i touching blue j (bit j), OBJECTS contacts */
    /* phase bookkeeping */
    bool in_play;
    int64_t phase_utime;            /* when the current command began */
    int64_t grace_utime;            /* STOP rules count from grace_utime + stop_grace_s */
    double cmd_bx, cmd_by;          /* ball at that moment */
    int restart_kind;               /* command the NORMAL_START follows (kick-off, penalty) */
    int placing_team;               /* BALL_PLACEMENT: the team placing, -1 */
    bool placement_failed;          /* the team's placement timed out: the simulator places this restart's ball */
    int64_t progress_utime;         /* last time the ball moved 0.05 m in play */
    double progress_x, progress_y;
    uint32_t fouled[2];             /* robots already counted in this STOP / HALT */
    uint32_t breached[2];           /* robots breaking a STOP / HALT rule in this frame */
    int64_t breach_since[2][REF_MAX_ROBOTS]; /* since when, 0 = not */
    int resume_command;             /* command before a manual HALT, -1 */
    int resume_next;                /* its next_command */
    bool resume_in_play;
    int64_t last_place_request;     /* simulator placement asked for at, 0 none */
    bool place_ball;                /* take: ask the simulator to put the ball at (place_x, place_y) */
    double place_x, place_y;
    int kicks_counted;              /* kicks seen (statistics) */
    int64_t last_kick_utime;
} referee_t;

void referee_init(referee_t *r, const referee_config_t *cfg);
/* One world-model frame: advances the clocks to its frame time and applies the
 * rules; returns the robots / ball it ignored as malformed (for PROC_STATUS). */
int referee_frame(referee_t *r, const xb_objects_t *o);
/* A contact the simulator reports (SIM_TRUTH): robot-robot ones are checked for crashes. */
void referee_contact(referee_t *r, int team_a, int id_a, int team_b, int id_b, double rel_speed, double x, double y);
/* A person's command ("halt", "stop", "resume", "force-start", "normal-start",
 * "kickoff yellow", "free blue [X Y]", "penalty yellow", "place blue X Y",
 * "goal yellow"); 0, or -1 with the reason in err. */
int referee_manual(referee_t *r, const char *cmd, char *err, size_t errlen);
/* The REFEREE message of the current state (utime, seq left to the caller;
 * strings point into r). */
void referee_message(const referee_t *r, xb_referee_t *m, xb_referee_team_t teams[2]);

/* internal, shared by the referee's files */
int ref_side_of(const referee_t *r, int team);      /* +1: team defends the +x goal */
void ref_command(referee_t *r, int command, int next, int event, int team, int robot, const char *fmt, ...)
    __attribute__((format(printf, 7, 8)));
void ref_foul_restart(referee_t *r, int event, int fault_team, int robot, int next, double x, double y,
                      const char *fmt, ...) __attribute__((format(printf, 8, 9)));
void ref_rules_in_play(referee_t *r);
void ref_rules_stop(referee_t *r);
const char *ref_team_name(int team);
#endif
