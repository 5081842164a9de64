#include "act_obstacles.h"

#include <math.h>
#include <string.h>

#include "act_minmax.h"

/* Reaction time with the present acceleration (speed capped), then braking. */
static void braking_at(const act_obstacle_t *o, double t, act_xy_t *p)
{
    const double vcap = o->vcap > 0 ? o->vcap : 2.0;
    const double tr = act_fmin(t, o->react);
    act_xy_t v = o->v, q = o->p;
    /* the reaction phase: constant acceleration until the speed cap */
    double ta = tr;
    const double a2 = o->a.x * o->a.x + o->a.y * o->a.y;
    if (a2 > 1e-12) {
        /* |v + a t| = vcap: smallest t >= 0 */
        const double b = 2 * (v.x * o->a.x + v.y * o->a.y), c = v.x * v.x + v.y * v.y - vcap * vcap;
        const double disc = b * b - 4 * a2 * c;
        if (c < 0 && disc >= 0)
            ta = act_fmin(tr, (-b + sqrt(disc)) / (2 * a2));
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
        const double ts = act_fmin(t - tr, speed / o->decel);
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
        const double ts = act_fmin(t, speed / o->decel);
        const double s = speed * ts - 0.5 * o->decel * ts * ts;
        p->x = o->p.x + o->v.x / speed * s;
        p->y = o->p.y + o->v.y / speed * s;
        return;
    }
    default:
        *p = o->p;
    }
}

/* min(c, distance of p from the segment x, y0..y1 minus r); the root only
 * when the distance can be the smaller: hypot(a, b) >= max(|a|, |b|) holds
 * after rounding too, so the result is the same as with it. */
static double fmin_segment_gap(double c, act_xy_t p, double x, double y0, double y1, double r)
{
    const double y = act_fmin(act_fmax(p.y, y0), y1), dx = p.x - x, dy = p.y - y;
    if (act_fmax(fabs(dx), fabs(dy)) - r >= c)
        return c;
    return act_fmin(c, hypot(dx, dy) - r);
}

double act_zone_clearance(const act_zones_t *z, act_xy_t p)
{
    double c = act_fmin(z->x_max - fabs(p.x), z->y_max - fabs(p.y));
    for (int side = 0; side < 2; side++) {
        const double x = side ? z->def_x : -z->def_x;
        if (z->defence[side])
            c = fmin_segment_gap(c, p, x, -z->def_half, z->def_half, z->def_radius);
        const double gx = side ? p.x - z->goal_x : -z->goal_x - p.x; /* > 0: past the goal line */
        c = act_fmin(c, act_fmax(-gx, fabs(p.y) - z->goal_half));
    }
    return c;
}

act_xy_t act_zone_project(const act_zones_t *z, act_xy_t p, double extra)
{
    act_xy_t q = p;
    for (int pass = 0; pass < 3 && act_zone_clearance(z, q) < extra; pass++) {
        q.x = act_fmin(act_fmax(q.x, -(z->x_max - extra)), z->x_max - extra);
        q.y = act_fmin(act_fmax(q.y, -(z->y_max - extra)), z->y_max - extra);
        for (int side = 0; side < 2; side++) {
            const double x = side ? z->def_x : -z->def_x;
            if (z->defence[side]) {
                const double yc = act_fmin(act_fmax(q.y, -z->def_half), z->def_half);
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

static bool same(const void *a, const void *b, size_t n) { return memcmp(a, b, n) == 0; }
#define SAME(a, b) same(&(a), &(b), sizeof(a))

static bool same_bb1(const act_bb1_t *a, const act_bb1_t *b)
{
    if (a->n != b->n || !SAME(a->x_end, b->x_end) || a->n < 0 || a->n > ACT_BB_PARTS)
        return false;
    const size_t k = sizeof(double) * (size_t)a->n;
    return same(a->t_end, b->t_end, k) && same(a->acc, b->acc, k) && same(a->x, b->x, k) && same(a->v, b->v, k);
}

static bool same_bb2(const act_bb2_t *a, const act_bb2_t *b)
{
    return same_bb1(&a->x, &b->x) && same_bb1(&a->y, &b->y);
}

/* Does row key k hold the positions of o?  Everything act_obstacle_at reads,
 * bit for bit (a mate's motion by its content: its pointer is the same slot
 * whatever plan it holds). */
static bool same_track(const act_row_key_t *k, const act_obstacle_t *o)
{
    const act_obstacle_t *a = &k->o;
    if (a->kind != o->kind || !SAME(a->p, o->p))
        return false;
    switch (o->kind) {
    case ACT_OBS_MOTION: {
        const act_motion_t *m = &k->motion, *n = o->motion;
        return SAME(a->motion_t0, o->motion_t0) && m->via == n->via && same_bb2(&m->to_goal, &n->to_goal) &&
               (!m->via || (SAME(m->t_switch, n->t_switch) && same_bb2(&m->to_sub, &n->to_sub)));
    }
    case ACT_OBS_BRAKING:
        return SAME(a->v, o->v) && SAME(a->a, o->a) && SAME(a->vcap, o->vcap) && SAME(a->decel, o->decel) &&
               SAME(a->react, o->react);
    case ACT_OBS_ROLLING:
        return SAME(a->v, o->v) && SAME(a->decel, o->decel);
    default:
        return true;
    }
}

static bool same_clearance(const act_row_key_t *k, const act_obstacle_t *o, double robot_radius)
{
    return SAME(k->robot_radius, robot_radius) && SAME(k->o.radius, o->radius) && SAME(k->o.margin, o->margin) &&
           SAME(k->o.grow, o->grow) && SAME(k->o.grow_max, o->grow_max);
}

/* Row j of the table for o: positions (the costly part: a mate's motion or a
 * braking forecast per sample) are kept from an earlier prepare while the
 * obstacle is the same (the opponents and the ball for every robot of a
 * frame, the mates planned before), extended when more samples are wanted;
 * the clearances are recomputed unless they are the same too.  Exactly the
 * values a fresh computation gives. */
static void prepare_row(act_checker_t *c, int j, const act_obstacle_t *o, double robot_radius)
{
    act_row_key_t *key = &c->key[j];
    int from_pos = 0, from_rr = 0;
    if (key->n_pos > 0 && same_track(key, o)) {
        from_pos = key->n_pos < c->n_t ? key->n_pos : c->n_t;
        if (same_clearance(key, o, robot_radius))
            from_rr = key->n_rr < from_pos ? key->n_rr : from_pos;
    }
    for (int k = from_pos; k < c->n_t; k++) {
        act_xy_t p;
        act_obstacle_at(o, c->t[k], &p);
        c->ox[k][j] = (float)p.x;
        c->oy[k][j] = (float)p.y;
    }
    for (int k = from_rr; k < c->n_t; k++) {
        const double r = robot_radius + o->radius + o->margin + act_fmin(o->grow * c->t[k], o->grow_max);
        c->rr[k][j] = (float)(r * r);
    }
    if (from_pos == 0) {
        key->o = *o;
        if (o->kind == ACT_OBS_MOTION)
            key->motion = *o->motion;
    }
    if (from_rr == 0) {
        key->o.radius = o->radius, key->o.margin = o->margin;
        key->o.grow = o->grow, key->o.grow_max = o->grow_max;
        key->robot_radius = robot_radius;
    }
    if (c->n_t > from_pos)
        key->n_pos = c->n_t;
    key->n_rr = c->n_t > from_rr ? c->n_t : key->n_rr;
}

void act_checker_forget(act_checker_t *c)
{
    for (int j = 0; j < ACT_MAX_OBSTACLES; j++)
        c->key[j].n_pos = c->key[j].n_rr = 0;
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
        prepare_row(c, j, o, robot_radius);
        const double r0 = robot_radius + o->radius + o->margin;
        c->start_gap[j] = hypot(start.x - o->p.x, start.y - o->p.y) - r0;
        c->speed_margin[j] = o->speed_margin;
    }
    c->start_zone = act_zone_clearance(zones, start);
}

/* An obstacle overlapping the robot at the start counts only when the gap
 * shrinks below its start value (the robot may leave, not dig in). */
#define ACT_DIG_IN 0.005

static void check_motion(const act_checker_t *c, const act_motion_t *m, double until, bool to_first_hit,
                         act_check_t *out)
{
    out->t_hit = INFINITY;
    out->what = ACT_HIT_NONE;
    out->min_gap = INFINITY;
    for (int k = 0; k < c->n_t && c->t[k] <= until + 1e-9 && c->t[k] <= out->t_hit + 1.0; k++) {
        if (to_first_hit && !isinf(out->t_hit))
            return;
        act_xy_t p, v;
        act_motion_state(m, c->t[k], &p, &v);
        const float px = (float)p.x, py = (float)p.y;
        double speed = -1; /* our speed, when an obstacle near enough needs it */
        const bool finite_v = isfinite(v.x) && isfinite(v.y);
        for (int j = 0; j < c->n_obs; j++) {
            const float dx = px - c->ox[k][j], dy = py - c->oy[k][j];
            const float d2 = dx * dx + dy * dy;
            const float rr = c->rr[k][j];
            if (d2 >= rr + 0.25f) /* more than ~0.5 m clear: no need for the root */
                continue;
            double gap = sqrt((double)d2) - sqrt((double)rr);
            /* the speed term; a margin of +0 adds nothing when the speed is finite */
            const double sm = c->speed_margin[j];
            if (sm != 0 || signbit(sm) || !finite_v) {
                if (speed < 0)
                    speed = hypot(v.x, v.y);
                gap -= sm * speed;
            }
            if (c->start_gap[j] < 0) /* overlapping at the start: only digging in counts */
                gap = act_fmin(gap - c->start_gap[j] + ACT_DIG_IN, 0.5);
            if (gap < out->min_gap)
                out->min_gap = gap;
            if (gap < 0 && isinf(out->t_hit)) {
                out->t_hit = c->t[k];
                out->what = j;
            }
        }
        double zc = act_zone_clearance(&c->zones, p);
        if (c->start_zone < 0)
            zc = act_fmin(zc - c->start_zone + ACT_DIG_IN, 0.5);
        if (zc < out->min_gap)
            out->min_gap = zc;
        if (zc < 0 && isinf(out->t_hit)) {
            out->t_hit = c->t[k];
            out->what = ACT_HIT_ZONE;
        }
    }
}

void act_check_motion(const act_checker_t *c, const act_motion_t *m, double until, act_check_t *out)
{
    check_motion(c, m, until, false, out);
}

void act_check_motion_free(const act_checker_t *c, const act_motion_t *m, double until, act_check_t *out)
{
    check_motion(c, m, until, true, out);
}
