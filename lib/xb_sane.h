/* Value sanity of what consumers act on (docs/robustness.md).  The harness
 * already refuses NaN and infinities in every double (xb_msg_check_values);
 * these say whether the finite values make sense: team 0/1, id 0..15, a
 * position inside the largest field with its surroundings, speeds no robot
 * or ball reaches.  A consumer skips (and counts) what fails: an OBJECTS
 * robot at x = 1e300 is no reason to drive at full speed.  Host only, C11. */
#ifndef XB_SANE_H
#define XB_SANE_H
#include <stdbool.h>
#include <stddef.h>

#include "xb_ball_state_t.h"
#include "xb_robot_state_t.h"
#include "xb_sim_robot_t.h"

#ifdef __cplusplus
extern "C" {
#endif

#define XB_SANE_MAX_COORD 10.0   /* m from the centre spot: a Division B field (9 x 6 m) and its run-off */
#define XB_SANE_MAX_SPEED 15.0   /* m/s: faster than any kicked ball or robot */
#define XB_SANE_MAX_OMEGA 100.0  /* rad/s */
#define XB_SANE_MAX_ACCEL 1000.0 /* m/s^2, rad/s^2 (a kick's step in the filter) */

bool xb_sane_team_id(int team, int id);
bool xb_sane_position(double x, double y);
/* Each: true, or false with the reason ("robot BLUE 3: x = 1e+300 outside
 * +-10 m") in why. */
bool xb_sane_robot_state(const xb_robot_state_t *r, char *why, size_t why_len);
bool xb_sane_ball_state(const xb_ball_state_t *b, char *why, size_t why_len);
bool xb_sane_sim_robot(const xb_sim_robot_t *r, char *why, size_t why_len);

#ifdef __cplusplus
}
#endif
#endif
