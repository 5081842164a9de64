#include "rc_position.h"

#include <math.h>

#include "xb_geom.h"

/* Below these errors the characteristic is linear (chosen: 5 mm, 3 degrees). */
#define RC_POS_LIN_M 0.005f
#define RC_POS_LIN_RAD 0.05f
/* Speed limit of the output behind a set-point moving at max_speed, times
 * max_speed (chosen). */
#define RC_POS_SPEED_MARGIN 1.2f

float rc_sqrt_characteristic(float d, float k, float d_lin)
{
    return d >= d_lin ? k * sqrtf(d) : k * sqrtf(d_lin) * (d / d_lin);
}

void rc_position_hold(rc_position_t *c, rc_pose_t target)
{
    c->target = target;
    c->ff[0] = c->ff[1] = c->ff[2] = 0.0f;
    for (int i = 0; i < 4; i++)
        c->knot[i] = target;
    c->tau = 0.0f;
    c->path = c->waiting = false;
}

void rc_position_start(rc_position_t *c, rc_pose_t from, float period)
{
    rc_position_hold(c, from);
    c->period = period;
    c->path = c->waiting = true; /* the first segment begins with the first set-point */
}

/* Catmull-Rom segment from p1 to p2 (tangents from the neighbours) at
 * u = tau / T: value and derivative per time. */
static float spline(float p0, float p1, float p2, float p3, float u, float T, float *rate)
{
    float m1 = 0.5f * (p2 - p0), m2 = 0.5f * (p3 - p1), d = p2 - p1;
    float u2 = u * u, u3 = u2 * u;
    *rate = ((6.0f * u - 6.0f * u2) * d + (3.0f * u2 - 4.0f * u + 1.0f) * m1 + (3.0f * u2 - 2.0f * u) * m2) / T;
    return p1 + (3.0f * u2 - 2.0f * u3) * d + (u3 - 2.0f * u2 + u) * m1 + (u3 - u2) * m2;
}

static void evaluate(rc_position_t *c)
{
    const rc_pose_t *k = c->knot;
    /* Bounded: a set-point later than a control cycle would extrapolate. */
    float u = fmaxf(-0.1f, fminf(c->tau / c->period, 1.1f));
    c->target.x = spline(k[0].x, k[1].x, k[2].x, k[3].x, u, c->period, &c->ff[0]);
    c->target.y = spline(k[0].y, k[1].y, k[2].y, k[3].y, u, c->period, &c->ff[1]);
    c->target.phi = spline(k[0].phi, k[1].phi, k[2].phi, k[3].phi, u, c->period, &c->ff[2]);
}

void rc_position_push(rc_position_t *c, rc_pose_t next)
{
    if (!c->path)
        rc_position_start(c, c->target, c->period > 0.0f ? c->period : 0.02f);
    for (int i = 0; i < 3; i++)
        c->knot[i] = c->knot[i + 1];
    c->knot[3] = next;
    /* The generator ticks every 12 or 13 control cycles (20 ms = 12.5
     * cycles): keeping the remainder keeps the target's time continuous. */
    c->tau = c->waiting ? 0.0f : c->tau - c->period;
    c->waiting = false;
    evaluate(c);
}

static bool same(rc_pose_t a, rc_pose_t b) { return a.x == b.x && a.y == b.y && a.phi == b.phi; }

bool rc_position_settle(rc_position_t *c)
{
    if (!c->path)
        return true;
    if (same(c->knot[1], c->knot[3]) && same(c->knot[2], c->knot[3])) {
        rc_position_hold(c, c->knot[3]);
        return true;
    }
    rc_position_push(c, c->knot[3]);
    return false;
}

void rc_position_advance(rc_position_t *c, float dt)
{
    if (!c->path || c->waiting)
        return;
    c->tau += dt;
    evaluate(c);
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
    /* A path may run at max_speed itself: the feedback gets a share on top
     * of a moving set-point, or a robot that fell behind could never catch
     * up (it trailed a 2 m/s element by 0.2 m and overshot its end).  A
     * fixed target is approached at max_speed at most. */
    float ff = fminf(hypotf(c->ff[0], c->ff[1]), p->max_speed);
    limit2(&vx, &vy, p->max_speed + (RC_POS_SPEED_MARGIN - 1.0f) * ff);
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
