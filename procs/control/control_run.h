/* Runs a control script step by step: which command to publish now.
 * Held commands last their SECONDS; pose steps last until every pose is
 * reached (from OBJECTS) or SECONDS pass.  Without a fresh pose of the robot
 * (older than stale_s) a pose step commands a stop, so a dead tracker can
 * never leave the robot driving.  Every command carries the robot's
 * tracked pose for the firmware's odometry correction (§4.7.3,
 * robot_command_t.pose_*) while a fresh, measured one is known.  Pure: times
 * and poses in, commands out. */
#ifndef CONTROL_RUN_H
#define CONTROL_RUN_H
#include <stdbool.h>
#include <stdint.h>

#include "script.h"
#include "xb_objects_t.h"

typedef struct {
    const script_t *script;
    int step;
    int64_t step_start;   /* utime, 0 = not started */
    pose_seq_t seq;
    pose_seq_limits_t limits;
    bool have_robot;
    xb_pose_t robot;
    int64_t robot_utime;
    bool have_fix;        /* a pose the camera measured (not coasted), for the correction */
    xb_pose_t fix;
    int64_t fix_seen, fix_utime; /* when it arrived; the time it refers to */
    double stale_s;
    int timeouts;         /* pose steps that ended by timeout */
} control_run_t;

void control_run_init(control_run_t *r, const script_t *script);
void control_run_observe(control_run_t *r, xb_pose_t robot, int64_t utime);
/* A pose the tracker updated from a detection in this frame, valid at
 * pose_utime (OBJECTS.predict_utime), received at utime. */
void control_run_observe_fix(control_run_t *r, xb_pose_t robot, int64_t utime, int64_t pose_utime);
/* Sets out->pose_* from a fix not older than stale_s at now. */
void control_run_attach_pose(const control_run_t *r, int64_t now, xb_robot_command_t *out);
/* Takes the pose of robot (team, id) from an OBJECTS message received at
 * now (observe, and observe_fix when measured in this frame): 1 taken, 0 not
 * in it, -1 with the reason in why when its state is out of range
 * (xb_sane.h: a pose of 1e300 m is no target to drive to at full speed). */
int control_run_objects(control_run_t *r, const xb_objects_t *m, int team, int id, int64_t now, char *why,
                        size_t why_len);
/* Fills *out (track elements point into the script) for time now; false
 * when the script has finished. */
bool control_run_tick(control_run_t *r, int64_t now, xb_robot_command_t *out);
/* Index of the running step, and a short description of it. */
const char *control_run_describe(const control_run_t *r);
#endif
