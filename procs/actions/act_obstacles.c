#include "act_obstacles.h"

#include <math.h>

/* Reaction time with the present acceleration (speed capped), then braking. */
static void braking_at(const act_obstacle_t *o, double t, act_xy_t *p)
{
    const double vcap = o->vcap > 0 ? o->vcap : 2.0;
    const double tr = fmin(t, o->react);
    act_xy_t v = o->v, q = o->p;
    /* the reaction phase: constant acceleration until the speed cap */
    double ta = tr;
    const double a2 = o->a.x * o->a.x + o->a.y * o->a.y;
    if (a2 > 1e-12) {
        /* |v + a t| = vcap: smallest t >= 0 */
        const double b = 2 * (v.x * o->a.x + v.y * o->a.y), c = v.x * v.x + v.y * v.y - vcap * vcap;
        const double disc = b * b - 4 * a2 * c;
        if (c < 0 && disc >= 0)
            ta = fmin(tr, (-b + sqrt(disc)) / (2 * a2));
        else if (c >= 0)
            ta = 0;
        q.x += v.x * ta + 0.5 * o->a.x * ta * ta;
        q.y += v.y * ta + 0.5 * o->a.y * ta * ta;
        v.x += o->a.x * ta;
        v.y += o->a.y * ta;
    } else {
        ta = 0;
    }
    q.x += v.x * (tr - ta);
    q.y += v.y * (tr - ta);
    /* then braking to a stand */
    const double speed = hypot(v.x, v.y);
    if (t > tr && speed > 1e-9 && o->decel > 0) {
        const double ts = fmin(t - tr, speed / o->decel);
        const double s = speed * ts - 0.5 * o->decel * ts * ts;
        q.x += v.x / speed * s;
        q.y += v.y / speed * s;
    }
    *p = q;
}

void act_obstacle_at(const act_obstacle_t *o, double t, act_xy_t *p)
{
    act_xy_t v;
    switch (o->kind) {
    case ACT_OBS_MOTION:
        act_motion_state(o->motion, t + o->motion_t0, p, &v);
        return;
    case ACT_OBS_BRAKING:
        braking_at(o, t, p);
        return;
    case ACT_OBS_ROLLING: {
        const double speed = hypot(o->v.x, o->v.y);
        if (speed < 1e-9 || !(o->decel > 0)) {
            *p = o->p;
            return;
        }
        const double ts = fmin(t, speed / o->decel);
        const double s = speed * ts - 0.5 * o->decel * ts * ts;
        p->x = o->p.x + o->v.x / speed * s;
        p->y = o->p.y + o->v.y / speed * s;
        return;
    }
    default:
        *p = o->p;
    }
}

static double segment_distance(act_xy_t p, double x, double y0, double y1)
{
    const double y = fmin(fmax(p.y, y0), y1);
    return hypot(p.x - x, p.y - y);
}

double act_zone_clearance(const act_zones_t *z, act_xy_t p)
{
    double c = fmin(z->x_max - fabs(p.x), z->y_max - fabs(p.y));
    for (int side = 0; side < 2; side++) {
        const double x = side ? z->def_x : -z->def_x;
        if (z->defence[side])
            c = fmin(c, segment_distance(p, x, -z->def_half, z->def_half) - z->def_radius);
        const double gx = side ? p.x - z->goal_x : -z->goal_x - p.x; /* > 0: past the goal line */
        c = fmin(c, fmax(-gx, fabs(p.y) - z->goal_half));
    }
    return c;
}

act_xy_t act_zone_project(const act_zones_t *z, act_xy_t p, double extra)
{
    act_xy_t q = p;
    for (int pass = 0; pass < 3 && act_zone_clearance(z, q) < extra; pass++) {
        q.x = fmin(fmax(q.x, -(z->x_max - extra)), z->x_max - extra);
        q.y = fmin(fmax(q.y, -(z->y_max - extra)), z->y_max - extra);
        for (int side = 0; side < 2; side++) {
            const double x = side ? z->def_x : -z->def_x;
            if (z->defence[side]) {
                const double yc = fmin(fmax(q.y, -z->def_half), z->def_half);
                double dx = q.x - x, dy = q.y - yc, d = hypot(dx, dy);
                const double want = z->def_radius + extra;
                if (d < want) {
                    if (d < 1e-9) {
                        dx = side ? -1 : 1; /* toward the field */
                        dy = 0;
                        d = 1;
                    }
                    q.x = x + dx / d * want;
                    q.y = yc + dy / d * want;
                }
            }
            const double gx = side ? q.x - z->goal_x : -z->goal_x - q.x;
            if (gx > -extra && fabs(q.y) < z->goal_half + extra)
                q.x = side ? z->goal_x - extra : -z->goal_x + extra;
        }
    }
    return q;
}

void act_checker_prepare(act_checker_t *c, const act_obstacle_t *obs, int n, const act_zones_t *zones,
                         double robot_radius, act_xy_t start, double horizon)
{
    if (n > ACT_MAX_OBSTACLES)
        n = ACT_MAX_OBSTACLES;
    c->n_obs = n;
    c->zones = *zones;
    c->robot_radius = robot_radius;
    int k = 0;
    for (double t = 0; k < ACT_CHECK_SAMPLES && t <= horizon + 1e-9; k++) {
        c->t[k] = t;
        t += t < 1.0 - 1e-9 ? 0.02 : 0.05;
    }
    c->n_t = k;
    for (int j = 0; j < n; j++) {
        const act_obstacle_t *o = &obs[j];
        for (k = 0; k < c->n_t; k++) {
            act_xy_t p;
            act_obstacle_at(o, c->t[k], &p);
            const double r = robot_radius + o->radius + o->margin + fmin(o->grow * c->t[k], o->grow_max);
            c->ox[k][j] = (float)p.x;
            c->oy[k][j] = (float)p.y;
            c->rr[k][j] = (float)(r * r);
        }
        const double r0 = robot_radius + o->radius + o->margin;
        c->start_gap[j] = hypot(start.x - o->p.x, start.y - o->p.y) - r0;
        c->speed_margin[j] = o->speed_margin;
    }
    c->start_zone = act_zone_clearance(zones, start);
}

/* An obstacle overlapping the robot at the start counts only when the gap
 * shrinks below its start value (the robot may leave, not dig in). */
#define ACT_DIG_IN 0.005

void act_check_motion(const act_checker_t *c, const act_motion_t *m, double until, act_check_t *out)
{
    out->t_hit = INFINITY;
    out->what = ACT_HIT_NONE;
    out->min_gap = INFINITY;
    for (int k = 0; k < c->n_t && c->t[k] <= until + 1e-9 && c->t[k] <= out->t_hit + 1.0; k++) {
        act_xy_t p, v;
        act_motion_state(m, c->t[k], &p, &v);
        const float px = (float)p.x, py = (float)p.y;
        const double speed = hypot(v.x, v.y);
        for (int j = 0; j < c->n_obs; j++) {
            const float dx = px - c->ox[k][j], dy = py - c->oy[k][j];
            const float d2 = dx * dx + dy * dy;
            const float rr = c->rr[k][j];
            if (d2 >= rr + 0.25f) /* more than ~0.5 m clear: no need for the root */
                continue;
            double gap = sqrt((double)d2) - sqrt((double)rr) - c->speed_margin[j] * speed;
            if (c->start_gap[j] < 0) /* overlapping at the start: only digging in counts */
                gap = fmin(gap - c->start_gap[j] + ACT_DIG_IN, 0.5);
            if (gap < out->min_gap)
                out->min_gap = gap;
            if (gap < 0 && isinf(out->t_hit)) {
                out->t_hit = c->t[k];
                out->what = j;
            }
        }
        double zc = act_zone_clearance(&c->zones, p);
        if (c->start_zone < 0)
            zc = fmin(zc - c->start_zone + ACT_DIG_IN, 0.5);
        if (zc < out->min_gap)
            out->min_gap = zc;
        if (zc < 0 && isinf(out->t_hit)) {
            out->t_hit = c->t[k];
            out->what = ACT_HIT_ZONE;
        }
    }
}
