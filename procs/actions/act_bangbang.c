#include "act_bangbang.h"

#include <math.h>

#include "act_minmax.h"

/* Parts shorter than this are dropped (their effect is below 1e-12 m). */
#define BB_EPS_T 1e-9

static void add_part(act_bb1_t *b, double *t, double *x, double *v, double dt, double a)
{
    if (dt <= BB_EPS_T || b->n >= ACT_BB_PARTS)
        return;
    b->x[b->n] = *x;
    b->v[b->n] = *v;
    b->acc[b->n] = a;
    *t += dt;
    b->t_end[b->n] = *t;
    b->n++;
    *x += *v * dt + 0.5 * a * dt * dt;
    *v += a * dt;
}

void act_bb1_plan(act_bb1_t *b, double x0, double v0, double xt, double vmax, double amax)
{
    b->n = 0;
    b->x_end = xt;
    if (!(vmax > 0) || !(amax > 0)) {
        b->x_end = x0;
        return;
    }
    double t = 0, x = x0, v = v0;
    double d = xt - x;
    const double stop = v * fabs(v) / (2 * amax); /* signed stopping distance */
    if (v * d < 0 || fabs(stop) > fabs(d)) {
        /* moving away, or too fast to stop in time: brake to rest first */
        add_part(b, &t, &x, &v, fabs(v) / amax, v > 0 ? -amax : amax);
        v = 0;
        d = xt - x;
    }
    const double s = d >= 0 ? 1 : -1;
    double u = fabs(v), D = fabs(d);
    if (D < 1e-12 && u < 1e-12)
        return;
    if (u > vmax) {
        add_part(b, &t, &x, &v, (u - vmax) / amax, -s * amax);
        D -= (u * u - vmax * vmax) / (2 * amax);
        u = vmax;
    }
    const double peak = sqrt(amax * D + 0.5 * u * u);
    if (peak > vmax) {
        const double cruise = D - (vmax * vmax - u * u) / (2 * amax) - vmax * vmax / (2 * amax);
        add_part(b, &t, &x, &v, (vmax - u) / amax, s * amax);
        add_part(b, &t, &x, &v, act_fmax(cruise, 0) / vmax, 0);
        add_part(b, &t, &x, &v, vmax / amax, -s * amax);
    } else {
        add_part(b, &t, &x, &v, (peak - u) / amax, s * amax);
        add_part(b, &t, &x, &v, peak / amax, -s * amax);
    }
}

double act_bb1_duration(const act_bb1_t *b) { return b->n ? b->t_end[b->n - 1] : 0; }

void act_bb1_state(const act_bb1_t *b, double t, double *x, double *v)
{
    if (b->n == 0) {
        *x = b->x_end;
        *v = 0;
        return;
    }
    if (t <= 0) {
        *x = b->x[0];
        *v = b->v[0];
        return;
    }
    double start = 0;
    for (int i = 0; i < b->n; i++) {
        if (t <= b->t_end[i]) {
            const double dt = t - start;
            *x = b->x[i] + b->v[i] * dt + 0.5 * b->acc[i] * dt * dt;
            *v = b->v[i] + b->acc[i] * dt;
            return;
        }
        start = b->t_end[i];
    }
    *x = b->x_end;
    *v = 0;
}

void act_bb2_plan(act_bb2_t *b, act_xy_t p0, act_xy_t v0, act_xy_t pt, double vmax, double amax)
{
    /* x gets cos(alpha) of the limits: more alpha, slower x.  Bisection on
     * alpha until both axes take the same time (within 2 ms). */
    const double lo_lim = 1e-3, hi_lim = 1.5707963267948966 - 1e-3;
    double lo = lo_lim, hi = hi_lim;
    double alpha = atan2(fabs(pt.y - p0.y), fabs(pt.x - p0.x));
    alpha = act_fmin(act_fmax(alpha, lo_lim), hi_lim);
    for (int it = 0; it < 16; it++) {
        const double c = cos(alpha), s = sin(alpha);
        act_bb1_plan(&b->x, p0.x, v0.x, pt.x, vmax * c, amax * c);
        act_bb1_plan(&b->y, p0.y, v0.y, pt.y, vmax * s, amax * s);
        const double tx = act_bb1_duration(&b->x), ty = act_bb1_duration(&b->y);
        if (fabs(tx - ty) < 0.002)
            break;
        if (tx > ty)
            hi = alpha;
        else
            lo = alpha;
        alpha = 0.5 * (lo + hi);
    }
    b->T = act_fmax(act_bb1_duration(&b->x), act_bb1_duration(&b->y));
}

void act_bb2_state(const act_bb2_t *b, double t, act_xy_t *p, act_xy_t *v)
{
    act_bb1_state(&b->x, t, &p->x, &v->x);
    act_bb1_state(&b->y, t, &p->y, &v->y);
}
