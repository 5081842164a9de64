/* Command-line words -> one robot_command_t of any control level (§1.4,
 * "Control-Handsteuerung").  Pure: no LCM, no I/O besides the error text.
 *
 *   stop | voltage V1 V2 V3 | wheel-speed W1 W2 W3 | wheel-position P1 P2 P3
 *   velocity VX VY OMEGA | position DX DY DPHI
 *   lissajous AX AY TX TY [phase=R] [periods=N] [rotation=W]
 *   circle DIAMETER PERIOD [rotation=W] [periods=N]
 *   track KIND LENGTH DIRECTION END_PHI [width=M] [start=R] [speed=V] [chain]
 *   kick [SPEED] | dribble on|off|auto
 * Units: V, rad/s, rad, m, m/s, s (robot frame, +x forward, +y left). */
#ifndef CONTROL_CMD_H
#define CONTROL_CMD_H
#include <stddef.h>

#include "xb_robot_command_t.h"

/* Fills *cmd (whose track array must hold one element) from argv.
 * Returns 0, or -1 with a one-line reason in err. */
int control_parse_command(int argc, char **argv, xb_robot_command_t *cmd, xb_track_element_t *track_storage,
                          char *err, size_t errlen);

/* Level-name <-> code, for messages. */
const char *control_level_name(int level);
/* Track kind name (straight, arc, ellipse, avoid-early, avoid-late, avoid-long, dribble, shot) -> code or -1. */
int control_track_kind(const char *name);
#endif
