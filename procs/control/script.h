/* Control scripts: a text file of steps, one per line,
 *     SECONDS COMMAND WORDS...      hold a command (control_cmd.h) that long
 *     SECONDS poses X,Y,PHI ...     drive to poses in turn; SECONDS is the timeout
 * '#' starts a comment.  The make-run demonstration of the control levels is
 * such a script (config/demo-control-levels.txt). */
#ifndef SCRIPT_H
#define SCRIPT_H
#include <stddef.h>

#include "pose_seq.h"
#include "xb_robot_command_t.h"

#define SCRIPT_MAX_STEPS 64
#define SCRIPT_MAX_WORDS 16

typedef struct {
    double seconds;
    int is_poses;
    xb_robot_command_t cmd;
    xb_track_element_t track;
    xb_pose_t poses[POSE_SEQ_MAX];
    int num_poses;
    char text[160];
} script_step_t;

typedef struct {
    script_step_t step[SCRIPT_MAX_STEPS];
    int n;
} script_t;

/* Parses one step from words; 0 or -1 with reason. */
int script_parse_step(int argc, char **argv, double seconds, script_step_t *out, char *err, size_t errlen);
/* Loads a script file; 0 or -1 with "FILE:LINE: reason". */
int script_load(const char *path, script_t *s, char *err, size_t errlen);
#endif
