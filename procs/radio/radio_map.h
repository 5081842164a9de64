/* robot_command_t (SI doubles, one control level) -> the typed RoboCon
 * messages of lib/xb_protocol.h that carry it.  Velocity-type levels (STOP,
 * VOLTAGE, WHEEL_SPEED, WHEEL_POSITION, BODY_VELOCITY, LOCAL_POSITION) map to
 * one motion message; LISSAJOUS to one 4-part message with periods converted
 * from seconds to 20 ms generator ticks; TRACK to one 2-part message per
 * element; kicker, dribbler and light barrier to one AUX message; a valid
 * tracked pose (pose_*) to one POSE message, whose age is stamped when it is
 * sent (radio_map_pose_age).  Pure
 * functions; a value the wire cannot hold is refused, never clipped. */
#ifndef RADIO_MAP_H
#define RADIO_MAP_H
#include <stdbool.h>

#include "xb_protocol.h"
#include "xb_robot_command_t.h"

#define RADIO_MAX_TRACK 4 /* elements per command: one 2-bit tag each within a burst */

typedef struct {
    int level;           /* robot_command_t.LEVEL_* */
    xb_msg_t motion;     /* velocity-type levels */
    xb_msg_t path[RADIO_MAX_TRACK]; /* LISSAJOUS: 1, TRACK: num_track */
    int num_path;
    xb_msg_t aux;
    bool have_pose;      /* pose_valid: a POSE to send once */
    xb_msg_t pose;
    int64_t pose_utime;  /* the time that pose refers to */
} radio_want_t;

bool radio_level_is_path(int level);
bool radio_level_is_motion(int level);

/* Seconds -> generator ticks of XB_GENERATOR_TICK_S; fractions of a period ->
 * tick windows.  XB_OK or XB_ERR_RANGE. */
int radio_map_lissajous(const xb_lissajous_t *l, xb_lissajous_params_t *out);
int radio_map_track(const xb_track_element_t *t, xb_track_params_t *out);

/* Everything one command asks of robot address dst.  Returns XB_OK, or an
 * xb_err with *why naming the offending field. */
int radio_map_command(const xb_robot_command_t *c, uint8_t dst, radio_want_t *out, const char **why);

/* The POSE's age at transmission time now (µs clock of pose_utime):
 * XB_OK, or XB_ERR_RANGE when it would be negative or above 255 ms (then
 * the pose is too old to correct anything and is not sent). */
int radio_map_pose_age(xb_msg_t *pose, int64_t pose_utime, int64_t now);
#endif
