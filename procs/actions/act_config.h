/* Parameters of the action layer (config/actions.cfg, libconfig).  Every
 * setting has a built-in default (act_config_defaults, the values of the
 * shipped file); a file may override any of them, and a name the loader
 * does not know is an error (a typo never falls back to a default).  The
 * robot and field parameters come from the files named in it (looked up
 * beside it first, then in xb_config_dir()). */
#ifndef ACT_CONFIG_H
#define ACT_CONFIG_H
#include <stdbool.h>
#include <stddef.h>

#include "act_planner.h"
#include "xb_params.h"

enum { ACT_PLANNER_BANGBANG = 0, ACT_PLANNER_CATALOGUE = 1 };

typedef struct {
    double reach;       /* m: a track element goes at most this far (§4.7.2: about 1 m) */
    double speed;       /* m/s cruise speed of the elements */
    double margin;      /* m clearance of the avoidance arcs beyond both radii */
    double replan_dist; /* m: the goal moved more than this -> new element */
} act_catalogue_params_t;

typedef struct {
    int planner;                 /* ACT_PLANNER_* */
    act_planner_params_t plan;   /* speed, accel, omega, alpha, lookahead, horizon, random_samples */
    act_catalogue_params_t cat;
    double cmd_trust;            /* m/s: plan from the reference while its velocity is this close to the tracked one */
    double ref_reset;            /* m: a reference farther from the tracked pose is dropped */
    double pos_gain, angle_gain; /* 1/s: feedback of the reference's offset from the tracked pose */
    double turn_latency;         /* s from the tracked heading to the command acting (body-frame conversion) */
    double final_dist;           /* m: nearer the goal (and slow) the robot drives one track element to it */
    double final_speed;          /* m/s cruise of that element */
    double margin;               /* m clearance to other robots beyond both radii */
    double mate_margin;          /* m clearance to team mates (their plans are known) */
    double opponent_decel;       /* m/s^2 of the braking model of opponents ... */
    double opponent_react;       /* ... after going on as now (velocity, acceleration) this long, s */
    double opponent_accel;       /* m/s^2: an opponent's acceleration is taken up to this */
    double opponent_speed_margin;/* s: clearance to opponents grows by this times our speed */
    double opponent_grow;        /* m/s: clearance growth per second of an opponent's forecast ... */
    double opponent_grow_max;    /* ... up to this, m */
    double ball_margin;          /* m clearance to the ball when it is an obstacle */
    double ball_far_margin;      /* m: flag "keep 0.5 m from the ball" (referee STOP) */
    double boundary_margin;      /* m the robot's disc keeps from the walls */
    double field_margin;         /* m the centre may go beyond the field lines */
    double defence_margin;       /* m the disc keeps from the defence areas */
    double pos_tolerance;        /* m GOTO default */
    double angle_tolerance;      /* rad GOTO default */
    double stop_speed;           /* m/s STOP (referee) speed limit */
    double kick_speed_max;       /* m/s the kicker can give (0: the robot's ball_speed) */
    double ball_roll_decel;      /* m/s^2 rolling ball */
    double ball_slide_decel;     /* m/s^2 right after a kick */
    double pass_speed;           /* m/s wanted at the receiver (PASS default) */
    double dribble_speed;        /* m/s carrying the ball */
    double dribble_accel;        /* m/s^2 carrying the ball */
    double dribble_omega;        /* rad/s turning with the ball */
    double shot_approach;        /* m/s the robot meets the ball with in SHOOT / PASS ... */
    double shot_approach_max;    /* ... up to this when the kicker alone is too weak */
    double kicker_front;         /* m from the robot centre to the kicker plate (the simulator's: 0.07) */
    bool shot_element;           /* use the firmware's aimed-shot element for a ball at rest */
    bool pose_fix;               /* attach the measured pose to commands (the firmware's odometry correction) */
    int paths_every;             /* PATHS (planned) every n-th frame */
    int max_path_points;         /* FOLLOW_PATH: longest accepted path (points) */
    double path_lateral_gain;    /* 1/s FOLLOW_PATH cross-track feedback */
    double path_lat_accel;       /* m/s^2 FOLLOW_PATH lateral acceleration limit in curves */
    char robot_config[512], field_config[512];
    xb_robot_params_t robot;
    xb_field_params_t field;
} act_config_t;

void act_config_defaults(act_config_t *c);
/* Defaults, then path (NULL: none), then the robot and field files.
 * 0, or -1 with a one-line reason naming the file and setting. */
int act_config_load(const char *path, act_config_t *c, char *err, size_t errlen);
#endif
