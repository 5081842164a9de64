/* Pose-sequence mode: drives one robot to a list of field poses in turn,
 * from the tracker's estimate, by body-velocity commands.  Translation
 * follows the square-root braking characteristic v = sqrt(2 a d) (limited by
 * v_max and, near the goal, by a linear gain so latency cannot make it
 * oscillate); rotation likewise.  A pose is reached when the robot stays
 * within the tolerances for settle_time.  Pure: poses and times in,
 * velocities out. */
#ifndef POSE_SEQ_H
#define POSE_SEQ_H
#include <stdbool.h>
#include <stdint.h>

#include "xb_geom.h"

#define POSE_SEQ_MAX 32

typedef struct {
    double v_max, a_brake, k_lin;         /* m/s, m/s^2, 1/s */
    double w_max, alpha_brake, k_phi;     /* rad/s, rad/s^2, 1/s */
    double pos_tol, phi_tol, settle_time; /* m, rad, s */
} pose_seq_limits_t;

typedef struct {
    pose_seq_limits_t lim;
    xb_pose_t target[POSE_SEQ_MAX];
    int n, current;
    int64_t within_since; /* utime the robot entered the tolerance, 0 = outside */
} pose_seq_t;

void pose_seq_default_limits(pose_seq_limits_t *lim);
int pose_seq_init(pose_seq_t *s, const pose_seq_limits_t *lim, const xb_pose_t *targets, int n);
bool pose_seq_done(const pose_seq_t *s);
/* Robot pose (field frame) at utime -> command in the robot frame.  Returns
 * the index of the pose being approached, or -1 when all are reached. */
int pose_seq_step(pose_seq_t *s, xb_pose_t robot, int64_t utime, double *vx, double *vy, double *omega);
/* "X,Y,PHI" (m, m, degrees) -> pose; 0 or -1. */
int pose_parse(const char *text, xb_pose_t *out);
#endif
