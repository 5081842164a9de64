#include "rc_dynamics.h"

#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "xb_kinematics.h"

#define RC_G 9.81f
/* Rim speed below which the Coulomb term fades linearly to zero (chosen). */
#define RC_COULOMB_FADE 0.02f
/* The Coulomb term is taken at the rim speed this far ahead, so a wheel
 * starting from rest gets its friction in the direction it is meant to turn
 * (chosen, s). */
#define RC_COULOMB_LEAD 0.01f
/* Estimator weights of the odometry per cycle, rolling and slipping (chosen). */
#define RC_EST_W_ROLL 0.3f
#define RC_EST_W_SLIP 0.02f
/* Rim speed below which slip is judged as an absolute difference (chosen). */
#define RC_EST_V_FLOOR 0.1f
/* Low-pass (per cycle) of the slip the forces imply: slower than the real
 * slip and the 4 ms wheel speed filter, so that the correction cannot lead
 * them and feed a force change back on itself (chosen, ~20 ms). */
#define RC_EST_SLIP_LP 0.08f
/* Share of the force limits the set-point ramp may use; the rest is the
 * feedback's (chosen). */
#define RC_RAMP_MARGIN 0.9f
/* Jerk with which the set-point ramp lands on the command (chosen: 4 m/s^2
 * to 0 in 40 ms). */
#define RC_RAMP_JERK 200.0f
/* Bound of the velocity feedback's acceleration, share of max_accel (chosen). */
#define RC_FEEDBACK_SHARE 0.5f

static float clampf(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }
static xb_wheel_geom_t geom(const rc_params_t *p) { return (xb_wheel_geom_t){p->a, p->b, p->wheel_r}; }

void rc_dyn_inverse(const rc_params_t *p, const float acc[3], const float v[3], float f[3])
{
    /* Acceleration of the centre of gravity in the inertial frame, expressed
     * locally: the local velocity derivative plus the rotating-frame term. */
    float ax = acc[0] - v[2] * v[1], ay = acc[1] + v[2] * v[0];
    float a = p->a, sx = p->cog_x, sy = p->cog_y;
    float f3 = p->mass * ax, s = p->mass * ay;               /* f3 and f1 + f2 */
    float m = p->inertia * acc[2] - (p->b + sy) * f3;        /* (a-sx) f1 - (a+sx) f2, eq. 3.33 */
    f[0] = (m + (a + sx) * s) / (2.0f * a);
    f[1] = s - f[0];
    f[2] = f3;
}

void rc_dyn_forward(const rc_params_t *p, const float f[3], float acc[3])
{
    float a = p->a, sx = p->cog_x, sy = p->cog_y;
    acc[0] = f[2] / p->mass;
    acc[1] = (f[0] + f[1]) / p->mass;
    acc[2] = ((a - sx) * f[0] - (a + sx) * f[1] + (p->b + sy) * f[2]) / p->inertia;
}

void rc_dyn_normal(const rc_params_t *p, const float f[3], float fz[3])
{
    float a = p->a, b = p->b, k = p->cog_z / (2.0f * a * b), g = p->mass * RC_G / (2.0f * a * b);
    fz[0] = k * (-a * f[0] - a * f[1] - b * f[2]) + g * (a * b + b * p->cog_x + a * p->cog_y);
    fz[1] = k * (-a * f[0] - a * f[1] + b * f[2]) + g * (a * b - b * p->cog_x + a * p->cog_y);
    fz[2] = k * (2.0f * a * f[0] + 2.0f * a * f[1]) + g * (-2.0f * a * p->cog_y);
}

static float coulomb(const rc_params_t *p, float v_r)
{
    return p->f_coulomb * clampf(v_r / RC_COULOMB_FADE, -1.0f, 1.0f);
}

/* Tighten lambda so that lo <= lambda*x + c <= hi (lambda >= 0). */
static float bound(float lambda, float x, float c, float lo, float hi)
{
    if (c > hi) /* over speed already: only braking forces are allowed */
        return x < 0.0f ? lambda : 0.0f;
    if (c < lo)
        return x > 0.0f ? lambda : 0.0f;
    if (x > 0.0f)
        return fminf(lambda, (hi - c) / x);
    if (x < 0.0f)
        return fminf(lambda, (lo - c) / x);
    return lambda;
}

float rc_dyn_limit(const rc_params_t *p, const float f[3], const float v_r[3], float u_bat)
{
    float lambda = 1.0f, fz0[3], zero[3] = {0.0f, 0.0f, 0.0f}, ffz[3];
    rc_dyn_normal(p, zero, fz0); /* G */
    rc_dyn_normal(p, f, ffz);
    for (int i = 0; i < 3; i++) {
        /* Adhesion: |l f_i| <= mu (l (F f)_i + G_i), linear in l. */
        float ff = ffz[i] - fz0[i];
        float den = fabsf(f[i]) - p->mu * ff;
        if (den > 0.0f)
            lambda = fminf(lambda, fmaxf(0.0f, p->mu * fz0[i] / den));
        /* Motor: the voltage of eq. 3.29 stays within the battery. */
        float c = p->k_omega * v_r[i] + coulomb(p, v_r[i]);
        float lim = p->k_u * u_bat;
        lambda = bound(lambda, f[i], c, -lim, lim);
    }
    return fmaxf(0.0f, lambda);
}

void rc_dyn_voltages(const rc_params_t *p, const float f[3], const float v_r[3], const float dv_r[3], float u[3])
{
    /* The measured rim speed lags the real one by the speed filter and half
     * a cycle (the encoder difference), and the voltage acts over the coming
     * cycle: the back-EMF is taken that far ahead (at 2 m/s^2 the lag cost 0.1 N per wheel, 10 % too little force,
     * and the slip the estimator expected from the commanded force was too
     * large by as much). */
    float lead = p->speed_tau + p->dt;
    for (int i = 0; i < 3; i++) {
        float v = v_r[i] + lead * dv_r[i];
        u[i] = (f[i] + p->k_omega * v + p->k_j * dv_r[i] + coulomb(p, v_r[i] + RC_COULOMB_LEAD * dv_r[i])) / p->k_u;
    }
}

float rc_dyn_hold_voltage(const rc_params_t *p, float wheel_speed)
{
    float v_r = p->wheel_r * wheel_speed;
    return (p->k_omega * v_r + coulomb(p, v_r)) / p->k_u;
}

float rc_slip(float v_r, float v_b)
{
    float n = fmaxf(fabsf(v_r), fabsf(v_b));
    return n > 1e-3f ? (v_r - v_b) / n : 0.0f;
}

void rc_dyn_reset(rc_dyn_t *d, const float wheel_speed[3], const rc_params_t *p)
{
    memset(d, 0, sizeof *d);
    xb_wheel_geom_t g = geom(p);
    xb_kin_wheels_to_local(&g, wheel_speed, d->v_est);
    memcpy(d->v_sp, d->v_est, sizeof d->v_sp);
    d->lambda = d->ramp_lambda = 1.0f;
}

float rc_dyn_expected_slip(const rc_params_t *p, float f, float f_z)
{
    /* mu(s) of Abb. 3.20 up to its peak as a parabola through 0 with the
     * vertex at (slip_peak, mu_peak): mu = mu_peak t (2 - t), t = s / slip_peak. */
    float m = f_z > 0.0f ? clampf(fabsf(f) / (p->mu_peak * f_z), 0.0f, 1.0f) : 1.0f;
    return copysignf(p->slip_peak * (1.0f - sqrtf(1.0f - m)), f);
}

/* Ground speed under a rim moving at v_r with slip s (eq. 3.30 solved for
 * v_b): drive slip leaves |v_b| < |v_r|, brake slip |v_b| > |v_r|. */
float rc_ground_speed(float v_r, float s)
{
    float k = fmaxf(1.0f - fabsf(s), 1e-3f); /* |s| <= slip_peak, which a PARAM could make ~1 */
    return s * v_r >= 0.0f ? v_r * k : v_r / k;
}

/* Propagate the ground velocity with the model, pull it toward the wheel
 * odometry corrected by the slip the applied forces imply; a wheel slipping
 * more than that (beyond the peak) makes the odometry weight drop. */
void rc_dyn_estimate(rc_dyn_t *d, const rc_params_t *p, const float wheel_speed[3])
{
    float v_r[3], acc[3], v_b[3], fz[3], w_b[3], v_odo[3];
    for (int i = 0; i < 3; i++)
        v_r[i] = p->wheel_r * wheel_speed[i];
    rc_dyn_forward(p, d->force, acc);
    float *v = d->v_est;
    float dvx = acc[0] + v[2] * v[1], dvy = acc[1] - v[2] * v[0];
    v[0] += dvx * p->dt;
    v[1] += dvy * p->dt;
    v[2] += acc[2] * p->dt;
    xb_mat3 ci;
    xb_wheel_geom_t g = geom(p);
    xb_kin_C_inv(&g, ci);
    xb_mat3_apply(ci, v, v_b); /* ground speed along each wheel's drive direction */
    rc_dyn_normal(p, d->force, fz);
    float worst = 0.0f;
    for (int i = 0; i < 3; i++) {
        d->slip_exp[i] += RC_EST_SLIP_LP * (rc_dyn_expected_slip(p, d->force[i], fz[i]) - d->slip_exp[i]);
        float s = d->slip_exp[i];
        w_b[i] = rc_ground_speed(v_r[i], s) / p->wheel_r;
        /* Relative slip means nothing for a wheel near rest (encoder
         * quantisation, a wheel reversing): compare at RC_EST_V_FLOOR at least. */
        float n = fmaxf(fmaxf(fabsf(v_r[i]), fabsf(v_b[i])), RC_EST_V_FLOOR);
        d->slip[i] = rc_slip(v_r[i], v_b[i]);
        worst = fmaxf(worst, fabsf((v_r[i] - v_b[i]) / n - s));
    }
    xb_kin_wheels_to_local(&g, w_b, v_odo);
    float w = worst < p->slip_peak ? RC_EST_W_ROLL : RC_EST_W_SLIP;
    for (int i = 0; i < 3; i++)
        v[i] += w * (v_odo[i] - v[i]);
}

/* Moves the velocity set-point v_sp toward ref on a straight line in
 * velocity space, at the acceleration the limits allow with RC_RAMP_MARGIN
 * left for the feedback; a_ff is that acceleration.  Beyond the adhesion
 * limit the PI then corrects a small tracking error in every direction
 * instead of the whole step (whose direction hardly turns when the forces
 * come out wrong), so the velocity keeps the commanded direction.
 * The bound is on the inertial acceleration: v_sp is first turned with the
 * robot's rotation (a velocity constant in the field turns in the robot
 * frame at no cost), then ramped; a_ff is the local derivative, as
 * rc_dyn_inverse takes it.  (Bounding the local derivative spent the ramp on
 * the frame's rotation: a robot turning at 1.5 rad/s at 2 m/s had 3 of its
 * 4 m/s^2 used up and fell 0.2 m behind a track element.) */
static void ramp(rc_dyn_t *d, const rc_params_t *p, const float ref[3], const float v_r[3], float u_bat,
                 float a_ff[3])
{
    float w = d->v_est[2];
    float turn[2] = {w * d->v_sp[1], -w * d->v_sp[0]}; /* -omega x v_sp */
    d->v_sp[0] += turn[0] * p->dt;
    d->v_sp[1] += turn[1] * p->dt;
    float dx = ref[0] - d->v_sp[0], dy = ref[1] - d->v_sp[1], n = sqrtf(dx * dx + dy * dy);
    /* The acceleration comes down to zero with a bounded jerk where the
     * ramp reaches the command (a <= sqrt(2 J n)): a sudden drop of the
     * forces at full acceleration shifted the loads and slips faster than
     * the estimator's slip model follows, and the robot turned. */
    float a = n > 0.0f ? fminf(fminf(p->max_accel, sqrtf(2.0f * RC_RAMP_JERK * n)), n / p->dt) / n : 0.0f;
    float acc[3] = {a * dx, a * dy, clampf((ref[2] - d->v_sp[2]) / p->dt, -p->max_alpha, p->max_alpha)}, f[3];
    float local[3] = {acc[0] + turn[0], acc[1] + turn[1], acc[2]};
    rc_dyn_inverse(p, local, d->v_est, f);
    d->ramp_lambda = rc_dyn_limit(p, f, v_r, u_bat);
    for (int i = 0; i < 3; i++)
        f[i] /= RC_RAMP_MARGIN;
    float s = rc_dyn_limit(p, f, v_r, u_bat);
    for (int i = 0; i < 3; i++) {
        d->v_sp[i] += s * acc[i] * p->dt;
        a_ff[i] = s * acc[i] + (i < 2 ? turn[i] : 0.0f);
    }
}

void rc_dyn_step(rc_dyn_t *d, const rc_params_t *p, const float ref_body[3], const float wheel_speed[3], float u_bat,
                 float volts[3])
{
    xb_wheel_geom_t g = geom(p);
    float v_r[3], ref[3], a_ff[3];
    for (int i = 0; i < 3; i++)
        v_r[i] = p->wheel_r * wheel_speed[i];
    rc_dyn_estimate(d, p, wheel_speed);
    xb_kin_from_robot(ref_body, ref);
    ramp(d, p, ref, v_r, u_bat, a_ff);

    /* PI per local axis on the ramped set-point, plus the ramp's
     * acceleration.  The ramp alone is held to max_accel; the feedback comes
     * on top, limited as a vector (a per-axis clamp would turn the
     * direction) to RC_FEEDBACK_SHARE of it, so it can make up what the
     * model lacks (the rollers' drag across a wheel, the wheels' own
     * inertia: 0.3 m/s^2 at 4 m/s^2) and the robot still accelerates at
     * max_accel; the adhesion and motor limit below bounds the sum.  The
     * integrators hold while any limit, or last cycle's force scaling, is
     * active (anti-windup). */
    float acc[3], e[3], fb[3];
    for (int i = 0; i < 3; i++) {
        e[i] = d->v_sp[i] - d->v_est[i];
        fb[i] = p->body_kp * e[i] + d->integ[i];
    }
    float n = sqrtf(fb[0] * fb[0] + fb[1] * fb[1]), fb_max = RC_FEEDBACK_SHARE * p->max_accel;
    float s = n > fb_max ? fb_max / n : 1.0f;
    for (int i = 0; i < 3; i++)
        acc[i] = a_ff[i] + (i < 2 ? s : 1.0f) * fb[i];
    bool saturated = s < 1.0f || fabsf(acc[2]) > p->max_alpha || d->lambda < 0.999f;
    if (!saturated)
        for (int i = 0; i < 3; i++) {
            float lim = i < 2 ? fb_max : p->max_alpha;
            d->integ[i] = clampf(d->integ[i] + p->body_ki * e[i] * p->dt, -lim, lim);
        }
    acc[2] = clampf(acc[2], -p->max_alpha, p->max_alpha);

    float f[3], dv_r[3];
    rc_dyn_inverse(p, acc, d->v_est, f);
    d->lambda = rc_dyn_limit(p, f, v_r, u_bat);
    for (int i = 0; i < 3; i++) {
        f[i] *= d->lambda;
        acc[i] *= d->lambda;
    }
    xb_mat3 ci;
    xb_kin_C_inv(&g, ci);
    xb_mat3_apply(ci, acc, dv_r);
    rc_dyn_voltages(p, f, v_r, dv_r, volts);
    for (int i = 0; i < 3; i++)
        volts[i] = clampf(volts[i], -u_bat, u_bat);
    memcpy(d->force, f, sizeof f);
}
