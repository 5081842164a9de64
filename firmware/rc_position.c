#include "rc_position.h"

#include <math.h>

#include "xb_geom.h"

/* Below these errors the characteristic is linear (chosen: 5 mm, 3 degrees). */
#define RC_POS_LIN_M 0.005f
#define RC_POS_LIN_RAD 0.05f

float rc_sqrt_characteristic(float d, float k, float d_lin)
{
    return d >= d_lin ? k * sqrtf(d) : k * sqrtf(d_lin) * (d / d_lin);
}

void rc_position_hold(rc_position_t *c, rc_pose_t target)
{
    c->target = target;
    c->ff[0] = c->ff[1] = c->ff[2] = 0.0f;
}

void rc_position_follow(rc_position_t *c, rc_pose_t from, rc_pose_t next, float T)
{
    c->target = from;
    c->ff[0] = (next.x - from.x) / T;
    c->ff[1] = (next.y - from.y) / T;
    c->ff[2] = (next.phi - from.phi) / T;
}

void rc_position_advance(rc_position_t *c, float dt)
{
    c->target.x += c->ff[0] * dt;
    c->target.y += c->ff[1] * dt;
    c->target.phi += c->ff[2] * dt;
}

static void limit2(float *x, float *y, float lim)
{
    float n = sqrtf(*x * *x + *y * *y);
    if (n > lim) {
        *x *= lim / n;
        *y *= lim / n;
    }
}

void rc_position_step(const rc_position_t *c, const rc_params_t *p, rc_pose_t pose, float body[3])
{
    float ex = c->target.x - pose.x, ey = c->target.y - pose.y;
    float d = sqrtf(ex * ex + ey * ey);
    float vx = c->ff[0], vy = c->ff[1];
    if (d > 1e-6f) {
        float v = rc_sqrt_characteristic(d, p->local_gain, RC_POS_LIN_M);
        vx += v * ex / d;
        vy += v * ey / d;
    }
    limit2(&vx, &vy, p->max_speed);
    xb_vec2_t local = xb_rotate((xb_vec2_t){vx, vy}, -pose.phi);
    float eph = c->target.phi - pose.phi; /* both unwrapped */
    float w = c->ff[2] + copysignf(rc_sqrt_characteristic(fabsf(eph), p->local_gain, RC_POS_LIN_RAD), eph);
    body[0] = local.x;
    body[1] = local.y;
    body[2] = fmaxf(-p->max_omega, fminf(p->max_omega, w));
}

bool rc_position_reached(const rc_position_t *c, rc_pose_t pose)
{
    float ex = c->target.x - pose.x, ey = c->target.y - pose.y;
    return ex * ex + ey * ey < RC_POS_LIN_M * RC_POS_LIN_M && fabsf(c->target.phi - pose.phi) < 0.0175f;
}
