/* Kinematics of the three-wheel omnidirectional drive, §3.3.1 (eq. 3.7-3.14, 3.40).
 *
 * The thesis frame (Abb. 3.15) has E_y as the frontal axis: wheels 1 and 2
 * drive along it at lateral offsets +a and -a, wheel 3 drives across it at
 * longitudinal offset b.  Vectors here are (x, y, phi) in THAT frame;
 * xb_kin_from_robot()/xb_kin_to_robot() are the one place that converts to
 * and from the message/jersey frame (+x forward, +y left): thesis
 * (x_t, y_t) = (-y_robot, x_robot), i.e. E_x points to the robot's right.
 *
 *   C  (local vel = C r w),  C^-1 (r w = C^-1 local vel)
 *   D = R C, D^-1 = C^-1 R^-1, Ddot = dD/dt (world frame), eq. 3.11-3.12
 *   C~ : C with the centre of gravity (s_x, s_y) off the wheel-axis crossing, eq. 3.40 */
#ifndef XB_KINEMATICS_H
#define XB_KINEMATICS_H
#include "xb_real.h"

#define xb_kin_C XB_REAL_FN(xb_kin_C)
#define xb_kin_C_inv XB_REAL_FN(xb_kin_C_inv)
#define xb_kin_C_cog XB_REAL_FN(xb_kin_C_cog)
#define xb_kin_D XB_REAL_FN(xb_kin_D)
#define xb_kin_D_inv XB_REAL_FN(xb_kin_D_inv)
#define xb_kin_D_dot XB_REAL_FN(xb_kin_D_dot)
#define xb_kin_D_inv_dot XB_REAL_FN(xb_kin_D_inv_dot)
#define xb_mat3_mul XB_REAL_FN(xb_mat3_mul)
#define xb_mat3_apply XB_REAL_FN(xb_mat3_apply)
#define xb_kin_wheels_to_local XB_REAL_FN(xb_kin_wheels_to_local)
#define xb_kin_local_to_wheels XB_REAL_FN(xb_kin_local_to_wheels)
#define xb_kin_from_robot XB_REAL_FN(xb_kin_from_robot)
#define xb_kin_to_robot XB_REAL_FN(xb_kin_to_robot)
#define xb_kin_circle XB_REAL_FN(xb_kin_circle)

typedef xb_real xb_mat3[3][3];
typedef xb_real xb_vec3[3];

typedef struct {
    xb_real a;  /* lateral offset of wheels 1 and 2, m */
    xb_real b;  /* longitudinal offset of wheel 3, m */
    xb_real r;  /* wheel radius, m */
} xb_wheel_geom_t;

void xb_kin_C(const xb_wheel_geom_t *g, xb_mat3 out);
void xb_kin_C_inv(const xb_wheel_geom_t *g, xb_mat3 out);
/* C~ for centre of gravity offset (sx, sy) in the thesis frame; |sx| < a. */
void xb_kin_C_cog(const xb_wheel_geom_t *g, xb_real sx, xb_real sy, xb_mat3 out);
void xb_kin_D(const xb_wheel_geom_t *g, xb_real phi, xb_mat3 out);
void xb_kin_D_inv(const xb_wheel_geom_t *g, xb_real phi, xb_mat3 out);
void xb_kin_D_dot(const xb_wheel_geom_t *g, xb_real phi, xb_real phi_dot, xb_mat3 out);
void xb_kin_D_inv_dot(xb_real phi, xb_real phi_dot, xb_mat3 out);

void xb_mat3_mul(const xb_mat3 a, const xb_mat3 b, xb_mat3 out);
void xb_mat3_apply(const xb_mat3 m, const xb_vec3 v, xb_vec3 out);

/* Wheel angular speeds (rad/s) <-> body velocity in the thesis frame. */
void xb_kin_wheels_to_local(const xb_wheel_geom_t *g, const xb_vec3 w, xb_vec3 local_vel);
void xb_kin_local_to_wheels(const xb_wheel_geom_t *g, const xb_vec3 local_vel, xb_vec3 w);

/* Robot frame (+x forward, +y left) <-> thesis frame; phi and phi rates unchanged. */
void xb_kin_from_robot(const xb_vec3 robot, xb_vec3 thesis);
void xb_kin_to_robot(const xb_vec3 thesis, xb_vec3 robot);

/* Eq. 3.15: world pose (thesis frame, start at the origin with phi = 0) after
 * time t at constant local velocity v = (xdot, ydot, phidot), phidot != 0. */
void xb_kin_circle(const xb_vec3 v, xb_real t, xb_vec3 out);
#endif
