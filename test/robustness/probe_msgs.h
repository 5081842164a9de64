/* Valid messages the probe targets build on (probe_targets.c), shared by the
 * targets of the match processes (probe_targets_match.c).  Variant v > 0
 * breaks one value and names it in *what; 0 past the last variant. */
#ifndef PROBE_MSGS_H
#define PROBE_MSGS_H
#include <stdint.h>

#include "probe_targets.h"

int probe_detections_v(int v, const char **what, int64_t frame_utime, int64_t utime, int64_t seq, uint8_t *buf,
                       int cap);
/* OBJECTS: yellow 0 at (x, 0), blue 7, the ball; frame 20 ms before utime. */
int probe_objects_v(int v, const char **what, int64_t utime, int64_t seq, double x, uint8_t *buf, int cap);
/* COMMANDS of team: a velocity and a track command. */
int probe_commands(int64_t utime, int8_t team, uint8_t *buf, int cap);

/* PROC_STATUS of a peer "probe-peer". */
int probe_proc_status(int64_t utime, uint8_t *buf, int cap);
/* REFEREE with command, in the first half. */
int probe_referee(int64_t utime, int8_t command, uint8_t *buf, int cap);
/* SIM_TRUTH: yellow 0 at (-0.5, 0), the ball, one contact. */
int probe_sim_truth(int64_t utime, uint8_t *buf, int cap);
/* PATHS: a recorded path of blue 7. */
int probe_paths(int64_t utime, uint8_t *buf, int cap);
/* REGIE_STATE_YELLOW: play "probe", one keeper. */
int probe_regie_state(int64_t utime, uint8_t *buf, int cap);

/* The targets of probe_targets_match.c and probe_targets_viewer.c. */
extern const probe_target_t probe_match_targets[];
extern const int probe_num_match_targets;
extern const probe_target_t probe_viewer_target;
#endif
