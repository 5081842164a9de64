#include "rc_wheel.h"

#include <stdbool.h>

static float clampf(float v, float lim) { return v > lim ? lim : (v < -lim ? -lim : v); }

float rc_pi_step(rc_pi_t *pi, float err, float ff, float dt)
{
    float p = pi->kp * err + ff;
    float trial = pi->integ + pi->ki * err * dt;
    float u = p + trial;
    /* Integrate only if unsaturated, or if the step leads out of saturation. */
    bool near = pi->sep <= 0.0f || (err < pi->sep && err > -pi->sep);
    if (near && ((u <= pi->limit && u >= -pi->limit) || (u > pi->limit && err < 0.0f) || (u < -pi->limit && err > 0.0f)))
        pi->integ = clampf(trial, pi->limit);
    return clampf(p + pi->integ, pi->limit);
}

void rc_pi_reset(rc_pi_t *pi) { pi->integ = 0.0f; }

void rc_wheel_init(rc_wheel_t *w, int32_t count)
{
    *w = (rc_wheel_t){.last_count = count};
}

void rc_wheel_measure(rc_wheel_t *w, int32_t count, float rad_per_count, float dt, float tau)
{
    /* Unsigned difference: correct across the 2^31 wrap of the counter. */
    int32_t d = (int32_t)((uint32_t)count - (uint32_t)w->last_count);
    w->last_count = count;
    float da = (float)d * rad_per_count;
    w->angle += da;
    w->speed += (da / dt - w->speed) * (dt / (dt + tau));
}

float rc_wheel_speed_step(rc_wheel_t *w, float kp, float ki, float ff, float u_max, float dt)
{
    w->pi.kp = kp;
    w->pi.ki = ki;
    w->pi.limit = u_max;
    /* Separation band: where the P term alone asks for a tenth of the battery. */
    w->pi.sep = kp > 0.0f ? 0.1f * u_max / kp : 0.0f;
    w->volts = rc_pi_step(&w->pi, w->speed_ref - w->speed, ff, dt);
    return w->volts;
}

void rc_wheel_position_step(rc_wheel_t *w, float kp_pos, float w_max)
{
    w->speed_ref = clampf(kp_pos * (w->angle_ref - w->angle), w_max);
}
