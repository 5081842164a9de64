/* Decoupled dynamics controller, §3.5.5 / Abb. 3.25, on the inverse of the
 * extended model of §3.4.3 (thesis frame: x right, y forward).
 *
 *   set-point ramp     v_sp moves toward v_ref on a straight line at the
 *                      acceleration the limits allow (a margin kept back)
 *   body velocity PI   v_sp - v_est plus the ramp's acceleration -> desired
 *                      local acceleration
 *   inverse kinetics   acceleration -> wheel forces f_r (eq. 3.33/3.34 solved
 *                      for f_r, centripetal terms of the rotating frame included)
 *   limits             one factor lambda in [0,1] scales all three forces so
 *                      that each stays within the motor (|u| <= battery, eq.
 *                      3.29) and the adhesion limit |f_i| <= mu f_Zi with the
 *                      load transfer f_Z = F f_r + G of eq. 3.32; a common
 *                      factor keeps the direction of the acceleration
 *                      (track fidelity first, §3.5.5)
 *   inverse motor      f_r -> voltages by eq. 3.29 (smoothed Coulomb term)
 *   estimator          ground velocity from the model acceleration of the
 *                      applied forces, pulled toward the wheel odometry
 *                      corrected by the slip those forces imply (mu(s) of
 *                      eq. 3.31 inverted with the loads of eq. 3.32); the
 *                      weight drops when a wheel slips more than that. */
#ifndef RC_DYNAMICS_H
#define RC_DYNAMICS_H
#include "rc_params.h"

typedef struct {
    float integ[3];   /* body velocity PI integrators per local axis (thesis frame), m/s^2 and rad/s^2 */
    float v_sp[3];    /* velocity set-point ramped toward the command, thesis frame */
    float v_est[3];   /* estimated ground velocity, thesis frame: x, y (m/s), phi (rad/s) */
    float force[3];   /* wheel forces applied in the last cycle, N */
    float slip[3];    /* eq. 3.30 per wheel, rim speed against the estimated ground speed */
    float slip_exp[3]; /* slip the applied forces imply (low-passed) */
    float lambda;     /* last limiting factor of the applied forces, 1 = unlimited */
    float ramp_lambda; /* limiting factor of the set-point ramp's full acceleration */
} rc_dyn_t;

void rc_dyn_reset(rc_dyn_t *d, const float wheel_speed[3], const rc_params_t *p);
/* Wheel forces for a local acceleration (x, y, phi) at local velocity v (thesis frame). */
void rc_dyn_inverse(const rc_params_t *p, const float acc[3], const float v[3], float f[3]);
/* Forward kinetics (eq. 3.34 in the local frame): wheel forces -> acceleration. */
void rc_dyn_forward(const rc_params_t *p, const float f[3], float acc[3]);
/* Normal forces of eq. 3.32 for the wheel forces f. */
void rc_dyn_normal(const rc_params_t *p, const float f[3], float fz[3]);
/* Largest lambda in [0,1] with lambda*f within the adhesion limit mu and the
 * motor limit at rim speeds v_r and battery u_bat. */
float rc_dyn_limit(const rc_params_t *p, const float f[3], const float v_r[3], float u_bat);
/* Voltages for forces f at rim speeds v_r and rim accelerations dv_r (eq. 3.29). */
void rc_dyn_voltages(const rc_params_t *p, const float f[3], const float v_r[3], const float dv_r[3], float u[3]);
/* Voltage that holds a wheel at a constant speed (rad/s), eq. 3.39 per wheel. */
float rc_dyn_hold_voltage(const rc_params_t *p, float wheel_speed);
/* Slip (eq. 3.30) at which a wheel under load f_z transmits the rim force f:
 * the inverse of mu(s) below its peak, slip_peak at or beyond mu_peak f_z. */
float rc_dyn_expected_slip(const rc_params_t *p, float f, float f_z);
/* Ground speed under a rim moving at v_r with slip s (eq. 3.30 solved for v_b). */
float rc_ground_speed(float v_r, float s);
/* Slip of eq. 3.30; 0 when both speeds are ~0. */
float rc_slip(float v_r, float v_b);
/* The estimator step of rc_dyn_step: v_est, slip, slip_exp from the wheel
 * speeds (rad/s) and the forces applied in the last cycle (force). */
void rc_dyn_estimate(rc_dyn_t *d, const rc_params_t *p, const float wheel_speed[3]);
/* One control cycle: body velocity set-point (robot frame vx, vy, omega) and
 * measured wheel speeds (rad/s) -> motor voltages. */
void rc_dyn_step(rc_dyn_t *d, const rc_params_t *p, const float ref_body[3], const float wheel_speed[3], float u_bat,
                 float volts[3]);
#endif
