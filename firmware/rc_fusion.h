/* Pose correction (§4.7.3, permanent external position control): the
 * master sends the pose the camera saw and its age (XB_CMD_POSE); the robot
 * compares it with its own odometry pose of that moment, taken from a short
 * history of its poses, so the camera, tracker and radio latency is
 * compensated from the robot's own recent motion.
 *
 *  - The first correction (or RC_FUSION_JUMP_COUNT in a row beyond the jump
 *    limits: the robot was carried or pushed) re-anchors: the odometry frame
 *    becomes the field frame by one rigid map, which the caller applies to
 *    everything it keeps in that frame, so a running motion goes on
 *    unchanged relative to the robot.
 *  - Every other correction moves the odometry pose (and the history) by
 *    RC_FUSION_GAIN of the difference (RC_FUSION_GAIN_PHI for the heading;
 *    1/n for the n-th after an anchoring
 *    while that is larger: the first ones are averaged), applied to the
 *    odometry over the next cycles; the position controller then drives
 *    the real robot back onto its path.
 *  - A correction older than the history is stale and ignored. */
#ifndef RC_FUSION_H
#define RC_FUSION_H
#include <stdbool.h>
#include <stdint.h>

#include "rc_pose.h"
#include "xb_protocol.h"

#define RC_FUSION_HISTORY 128   /* poses kept, one every RC_FUSION_DECIM cycles (~0.4 s) */
#define RC_FUSION_DECIM 2
/* Share of the difference taken per correction (chosen): position 0.2 (about
 * 0.1 s at 50 Hz; 1.5 mm tracker noise leaves 0.5 mm), heading 0.05 (0.4 s:
 * a heading error carries over a whole element, 0.5 deg of noise leaves
 * 0.09 deg, 1.6 mm at 1 m). */
#define RC_FUSION_GAIN 0.02f
#define RC_FUSION_GAIN_PHI 0.02f
#define RC_FUSION_JUMP_M 0.3f   /* differences beyond these are not blended (chosen) */
#define RC_FUSION_JUMP_RAD 0.5f
#define RC_FUSION_JUMP_COUNT 3
#define RC_FUSION_SPREAD 0.1f   /* share of the pending correction applied per cycle (chosen: ~16 ms) */
#define RC_FUSION_TRANSIT_MS 1u /* transmission of the packet after the master stamped its age (chosen) */

typedef struct {
    uint32_t ms;
    rc_pose_t pose;
} rc_stamped_pose_t;

/* Rigid map of a re-anchoring: x -> to + R(to.phi - from.phi) (x - from). */
typedef struct {
    rc_pose_t from, to;
} rc_frame_map_t;

enum rc_fuse_result { RC_FUSE_STALE = 0, RC_FUSE_IGNORED, RC_FUSE_BLENDED, RC_FUSE_ANCHORED };

typedef struct {
    rc_stamped_pose_t h[RC_FUSION_HISTORY];
    uint16_t next, count; /* ring: next slot to write, entries held */
    uint8_t decim;
    bool anchored;
    uint8_t jumps;        /* consecutive corrections beyond the jump limits */
    uint16_t since_anchor; /* corrections since the last anchoring, the first counted 1 */
    uint32_t blended, anchors, ignored, stale;
    float err[3];         /* difference at the last correction: x, y (m), phi (rad) */
    float pending[3];     /* blended correction not yet applied to the odometry */
    float shift[3];       /* applied to the odometry since the last lookup, not yet to h (h + shift = the poses) */
} rc_fusion_t;

void rc_fusion_reset(rc_fusion_t *f);
/* Called every control cycle with the odometry pose: applies a share of
 * the pending correction to it, then records it. */
void rc_fusion_step(rc_fusion_t *f, uint32_t now_ms, rc_pose_t *pose);
/* Records a pose in the history (rc_fusion_step does; tests feed it directly). */
void rc_fusion_record(rc_fusion_t *f, uint32_t now_ms, rc_pose_t pose);
/* The odometry pose at time ms, interpolated; false if outside the history. */
bool rc_fusion_at(const rc_fusion_t *f, uint32_t ms, rc_pose_t *out);
/* Applies a pose correction received at now_ms to *pose (the current
 * odometry pose); on RC_FUSE_ANCHORED *map holds the frame change. */
int rc_fusion_correct(rc_fusion_t *f, uint32_t now_ms, const xb_pose_params_t *m, rc_pose_t *pose,
                      rc_frame_map_t *map);
rc_pose_t rc_frame_apply(const rc_frame_map_t *map, rc_pose_t x);
#endif
