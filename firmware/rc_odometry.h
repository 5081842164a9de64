/* Dead reckoning from the wheel encoders (§3.3.1): wheel rim speeds ->
 * body velocity in the robot frame (+x forward, +y left) through the
 * kinematics of lib/xb_kinematics.h, integrated to a pose in the odometry
 * frame (the robot pose at power-up; heading unwrapped).  Position, Lissajous and track control
 * all work in this frame. */
#ifndef RC_ODOMETRY_H
#define RC_ODOMETRY_H
#include "rc_params.h"
#include "rc_pose.h"

typedef struct {
    rc_pose_t pose;   /* odometry frame */
    float vel[3];     /* vx, vy (m/s, robot frame), omega (rad/s) */
} rc_odom_t;

/* Robot-frame body velocity (vx, vy, omega) <-> wheel angular speeds. */
void rc_body_to_wheels(const rc_params_t *p, const float body[3], float wheels[3]);
void rc_wheels_to_body(const rc_params_t *p, const float wheels[3], float body[3]);
/* One cycle: wheel angle increments (rad) -> pose; filtered wheel speeds
 * (rad/s) -> velocity (the raw increments are too coarsely quantised). */
void rc_odom_update(rc_odom_t *o, const rc_params_t *p, const float dangle[3], const float speeds[3]);
/* p (+) (dx, dy) with the heading p.phi + dphi (not wrapped: a turn beyond pi stays one). */
rc_pose_t rc_pose_offset(rc_pose_t p, float dx, float dy, float dphi);
#endif
