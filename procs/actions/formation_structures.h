/* The two structures whose masks are more than bonds (§4.7.6, Tab. 4.4):
 *
 * Line (Reihe, lines 08-10): the head robot is the virtual object; its
 * positions go into a path buffer (the trace, a point every 20 mm); each
 * other member's mask lies on that trace, `spacing` metres (straight
 * distance: the bond's fixed distance, its angle free) behind its
 * predecessor's mask, heading along the trace.  The trace starts as the
 * base constellation's polyline, so the masks are defined at once; where
 * the trace is too short the mask stays (line 09).  A mask's velocity is
 * its speed along the trace in the trace's direction FM_LINE_LEAD ahead:
 * the way is known, and the robot needs that long to turn its velocity.
 *
 * Rout (Rotte, lines 11-29): each mask keeps its own position in the
 * virtual object's frame (carried along as it moves) and drifts back to
 * its stored place at drift_speed (12-13); it waits for its robot when
 * more than `lag` ahead of it (14-15); two members swap places when that
 * shortens their ways (16-19, 25-26); it leaves obstacles (robots not in
 * the formation, with their motion for 0.5 s) by the shortest way, at the
 * radii plus `clearance` (20-21); the lower-priority mask of two that
 * touch gives way (22-24); and it stays within `limit` of its place
 * (28-29).  Mask velocities are the masks' frame-to-frame motion.
 * Pure. */
#ifndef FORMATION_STRUCTURES_H
#define FORMATION_STRUCTURES_H
#include "formation_model.h"

#define FM_TRACE_STEP 0.02
#define FM_LINE_LEAD 0.12 /* s: a line mask's velocity is the trace's direction this far ahead */

typedef struct {
    double x, y, vx, vy, radius;
} fm_obstacle_t;

/* Line: seeds the trace with the base polyline placed at the head's pose. */
void fm_line_start(const fm_formation_t *f, const fm_pose_t *head, fm_masks_t *m);
/* Appends the head's position (every FM_TRACE_STEP), drops the oldest half when full. */
void fm_trace_push(fm_trace_t *t, double x, double y);
/* The point of the trace at arc length s (clamped) and the heading there. */
void fm_trace_at(const fm_trace_t *t, double s, double *x, double *y, double *phi);
/* Line masks for the head's state (m->virt must hold it), dt since the last call. */
void fm_line_masks(const fm_formation_t *f, fm_masks_t *m, double dt);

/* Rout: masks start on their places. */
void fm_rout_start(const fm_formation_t *f, fm_masks_t *m);
/* One step of dt seconds; m->virt holds the virtual object's new state. */
void fm_rout_step(const fm_formation_t *f, fm_masks_t *m, const fm_robots_t *r, const fm_obstacle_t *obs, int n_obs,
                  double robot_radius, double dt);
/* The stored place of base place k for the virtual object's state (world frame). */
fm_state_t fm_place(const fm_formation_t *f, const fm_state_t *virt, int k);
#endif
