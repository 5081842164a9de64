/* Wheel-based control, §3.5.3 / Abb. 3.24: per wheel one struct holding its
 * measurements, set-points and limits; a PI speed controller with a fixed
 * output limit and anti-windup, under a proportional position loop (cascade).
 *
 * Anti-windup is conditional integration: while the output is saturated the
 * integrator only moves in the direction that leaves saturation, and it is
 * itself bounded by the output limit, so a long saturation leaves no charge.
 * With a model feed-forward the integrator only has to carry the model
 * error, so it also rests while the error is large (integral separation,
 * band `sep`): a step then does not charge it and overshoot. */
#ifndef RC_WHEEL_H
#define RC_WHEEL_H
#include <stdint.h>

typedef struct {
    float kp, ki;   /* output per error, output per (error * s) */
    float limit;    /* |output| <= limit */
    float sep;      /* integrate only while |err| < sep; 0 = always */
    float integ;    /* integrator state, same unit as the output */
} rc_pi_t;

/* One PI step; ff is a feed-forward added before the limit. */
float rc_pi_step(rc_pi_t *pi, float err, float ff, float dt);
void rc_pi_reset(rc_pi_t *pi);

typedef struct {
    int32_t last_count;
    float angle;      /* rad since init, from the encoder */
    float speed;      /* rad/s, low-pass filtered difference */
    float angle_ref;  /* rad, position loop set-point */
    float speed_ref;  /* rad/s, speed loop set-point */
    float volts;      /* last output, V */
    rc_pi_t pi;
} rc_wheel_t;

void rc_wheel_init(rc_wheel_t *w, int32_t count);
/* New encoder reading -> angle and speed (filter time constant tau). */
void rc_wheel_measure(rc_wheel_t *w, int32_t count, float rad_per_count, float dt, float tau);
/* Speed loop: volts for speed_ref, limited to +-u_max; ff is the model's
 * voltage for holding speed_ref (eq. 3.39), so the integrator only carries
 * the model error and need not charge up on every step. */
float rc_wheel_speed_step(rc_wheel_t *w, float kp, float ki, float ff, float u_max, float dt);
/* Position loop: sets speed_ref = kp_pos (angle_ref - angle), limited to +-w_max. */
void rc_wheel_position_step(rc_wheel_t *w, float kp_pos, float w_max);
#endif
