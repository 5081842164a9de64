#include "rc_pathspeed.h"

#include <math.h>

#include "rc_dynamics.h"
#include "xb_geom.h"
#include "xb_kinematics.h"

/* Samples of a figure's period (chosen: a circle's direction every 5.6 deg). */
#define RC_PATH_SAMPLES 64
/* Probe magnitude beyond any reach, so rc_dyn_limit scales it down (m/s^2). */
#define RC_PATH_PROBE 100.0f

float rc_accel_reach(const rc_params_t *p, float ax, float ay)
{
    float n = sqrtf(ax * ax + ay * ay);
    if (n <= 0.0f)
        return p->max_accel;
    xb_vec3 robot = {RC_PATH_PROBE * ax / n, RC_PATH_PROBE * ay / n, 0.0f}, thesis;
    xb_kin_from_robot(robot, thesis);
    float acc[3] = {thesis[0], thesis[1], 0.0f}, v[3] = {0.0f, 0.0f, 0.0f}, f[3];
    rc_dyn_inverse(p, acc, v, f);
    /* From rest: the motors' back-EMF leaves the adhesion the binding limit. */
    float lambda = rc_dyn_limit(p, f, v, p->battery_nominal);
    return fminf(lambda * RC_PATH_PROBE, p->max_accel);
}

void rc_liss_speed(const rc_liss_t *g, const rc_params_t *p, float *sigma_max, float *ramp)
{
    float L = rc_liss_period_ticks(g), v_peak = 0.0f, need = 0.0f, reach_min = p->max_accel;
    for (int i = 0; i < RC_PATH_SAMPLES; i++) {
        float c = L * (float)i / RC_PATH_SAMPLES, pos[2], vel[2], acc[2];
        rc_liss_eval(g, c, pos, vel, acc);
        v_peak = fmaxf(v_peak, hypotf(vel[0], vel[1]));
        /* The path stays in the start frame while a pirouette turns the robot. */
        xb_vec2_t a = xb_rotate((xb_vec2_t){acc[0], acc[1]}, -g->p.rotation * c * XB_GENERATOR_TICK_S);
        float reach = rc_accel_reach(p, a.x, a.y);
        reach_min = fminf(reach_min, reach);
        need = fmaxf(need, hypotf(a.x, a.y) / reach);
    }
    float s = 1.0f;
    if (need > 0.0f) /* the path's acceleration grows with sigma^2 */
        s = fminf(s, sqrtf(RC_PATH_SHARE / need));
    if (v_peak > 0.0f)
        s = fminf(s, p->max_speed / v_peak);
    float w = fabsf(g->p.rotation);
    if (w > 0.0f)
        s = fminf(s, p->max_omega / w);
    *sigma_max = s;
    /* Ramp: the path speed sigma v_peak changes by a_t per second, the
     * rotation by the same share of max_alpha. */
    float r = 0.0f, T = XB_GENERATOR_TICK_S;
    if (v_peak > 0.0f)
        r = RC_PATH_RAMP_SHARE * reach_min * T / v_peak;
    if (w > 0.0f) {
        float rw = RC_PATH_RAMP_SHARE * p->max_alpha * T / w;
        r = r > 0.0f ? fminf(r, rw) : rw;
    }
    *ramp = r;
}
