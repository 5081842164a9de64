#include "act_planner.h"

#include <math.h>
#include <string.h>

#include "act_minmax.h"

#define PI 3.14159265358979323846

typedef struct {
    act_motion_t m;
    act_check_t c;
} cand_t;

void act_plan_memory_init(act_plan_memory_t *m, uint64_t seed)
{
    memset(m, 0, sizeof *m);
    m->rng = seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull;
    if (!m->rng)
        m->rng = 1;
}

static double rnd(act_plan_memory_t *m) /* uniform [0, 1) */
{
    uint64_t x = m->rng;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    m->rng = x;
    return (double)((x * 0x2545F4914F6CDD1Dull) >> 11) * (1.0 / 9007199254740992.0);
}

static bool is_free(const cand_t *c) { return isinf(c->c.t_hit); }

#define STUCK_SPEED 0.2   /* m/s: slower, a robot with nothing free is stuck */
#define PARTIAL_GAIN 0.02 /* m: a partial motion must bring the robot this much further (stuck_cost) */

/* A free motion's cost: its arrival time, plus a penalty for grazing the
 * clearances (the real robot deviates from the plan by centimetres). */
#define GRAZE_GAP 0.05   /* m */
#define GRAZE_COST 10.0  /* s per m closer than GRAZE_GAP */
static double free_cost(const cand_t *c) { return c->m.T + GRAZE_COST * act_fmax(0, GRAZE_GAP - c->c.min_gap); }

/* a better than b: free first (earliest arrival); of two that collide, the
 * one that digs less deep into the clearances (a brush of the margin beats
 * a crash), then the later collision. */
static bool better(const cand_t *a, const cand_t *b)
{
    if (is_free(a) != is_free(b))
        return is_free(a);
    if (is_free(a))
        return free_cost(a) < free_cost(b);
    if (fabs(a->c.min_gap - b->c.min_gap) > 0.005)
        return a->c.min_gap > b->c.min_gap;
    if (fabs(a->c.t_hit - b->c.t_hit) > 1e-6)
        return a->c.t_hit > b->c.t_hit;
    return a->m.T < b->m.T;
}

static void check(const act_planner_params_t *pp, const act_checker_t *ck, cand_t *c)
{
    act_check_motion(ck, &c->m, act_fmin(c->m.T + 0.5, pp->horizon), &c->c);
}

/* Checks c as a rival of best and keeps the better.  A free best is beaten
 * only by a free motion that costs less: one arriving no earlier cannot
 * (free_cost >= T), so it is not checked at all, and a rival's check may
 * stop at its first collision (its min_gap then decides nothing). */
static void compete(const act_planner_params_t *pp, const act_checker_t *ck, cand_t *c, cand_t *best)
{
    if (is_free(best)) {
        if (c->m.T >= free_cost(best))
            return;
        act_check_motion_free(ck, &c->m, act_fmin(c->m.T + 0.5, pp->horizon), &c->c);
    } else {
        check(pp, ck, c);
    }
    if (better(c, best))
        *best = *c;
}

/* Moves the goal out of the zones, then out of robots that stand on it (a
 * mate's planned end point counts as standing). */
static act_xy_t free_goal(const act_zones_t *z, const act_obstacle_t *obs, int n, double robot_radius, act_xy_t g)
{
    g = act_zone_project(z, g, 0.005);
    for (int pass = 0; pass < 2; pass++)
        for (int j = 0; j < n; j++) {
            const act_obstacle_t *o = &obs[j];
            act_xy_t at = o->p;
            if (o->kind == ACT_OBS_MOTION) {
                at.x = o->motion->to_goal.x.x_end;
                at.y = o->motion->to_goal.y.x_end;
            } else if (hypot(o->v.x, o->v.y) > 0.1)
                continue;
            /* the clearance the checker wants once the forecast's growth is full:
             * the robot stands at the goal for longer than that */
            const double r = robot_radius + o->radius + o->margin + o->grow_max + 0.01;
            const double dx = g.x - at.x, dy = g.y - at.y, d = hypot(dx, dy);
            if (d >= r)
                continue;
            if (d < 1e-6) {
                g.x = at.x + r;
                continue;
            }
            g.x = at.x + dx / d * r;
            g.y = at.y + dy / d * r;
            g = act_zone_project(z, g, 0.005);
        }
    return g;
}

/* A motion via sub, leaving it after frac of the way there (or at t_switch if frac < 0). */
static void try_via(const act_planner_params_t *pp, const act_checker_t *ck, const act_zones_t *z,
                    const act_state_t *s, act_xy_t sub, double frac, double t_switch, act_xy_t goal, cand_t *best,
                    int *count)
{
    cand_t c;
    sub = act_zone_project(z, sub, 0.01);
    const act_xy_t p0 = {s->x, s->y}, v0 = {s->vx, s->vy};
    act_bb2_t to_sub;
    act_bb2_plan(&to_sub, p0, v0, sub, pp->vmax, pp->amax);
    if (frac >= 0)
        t_switch = frac * to_sub.T;
    act_motion_via_from(&c.m, &to_sub, sub, t_switch, goal, pp->vmax, pp->amax);
    (*count)++;
    compete(pp, ck, &c, best);
}

/* Sub-goal candidates (last frame's, a ring around the robot, beside the
 * obstacle the direct motion hits, random ones around the way) under the
 * limits of pp; the best one is kept in *via. */
static void search_via(const act_planner_params_t *pp, const act_checker_t *ck, const act_zones_t *zones,
                       const act_state_t *s, double now, act_xy_t goal, const cand_t *direct, act_plan_memory_t *mem,
                       cand_t *via, int *count)
{
    const act_xy_t p0 = {s->x, s->y};
    if (mem->have_sub && mem->switch_at > now + 0.02)
        try_via(pp, ck, zones, s, mem->sub, -1, mem->switch_at - now, goal, via, count);
    const double dir = atan2(goal.y - p0.y, goal.x - p0.x);
    static const double ring_angle[] = {0.35, -0.35, 0.8, -0.8, 1.3, -1.3, 2.0, -2.0, PI};
    static const double ring_dist[] = {0.5, 1.0};
    for (int i = 0; i < (int)(sizeof ring_dist / sizeof *ring_dist); i++)
        for (int k = 0; k < (int)(sizeof ring_angle / sizeof *ring_angle); k++) {
            const double a = dir + ring_angle[k];
            try_via(pp, ck, zones, s, (act_xy_t){p0.x + ring_dist[i] * cos(a), p0.y + ring_dist[i] * sin(a)}, 0.7,
                    0, goal, via, count);
        }
    if (direct->c.what >= 0) {
        const int j = direct->c.what;
        int k = 0;
        while (k + 1 < ck->n_t && ck->t[k] < direct->c.t_hit)
            k++;
        const act_xy_t o = {ck->ox[k][j], ck->oy[k][j]};
        const double r = sqrt(ck->rr[k][j]) + 0.15;
        const double ox = o.x - p0.x, oy = o.y - p0.y, d = act_fmax(hypot(ox, oy), 1e-6);
        for (int side = -1; side <= 1; side += 2)
            try_via(pp, ck, zones, s, (act_xy_t){o.x - side * oy / d * r, o.y + side * ox / d * r}, 0.8, 0, goal,
                    via, count);
    }
    const double mx = 0.5 * (p0.x + goal.x), my = 0.5 * (p0.y + goal.y);
    const double rad = 0.5 + 0.5 * hypot(goal.x - p0.x, goal.y - p0.y);
    for (int i = 0; i < pp->random_samples; i++) {
        const double a = 2 * PI * rnd(mem), r = rad * sqrt(rnd(mem));
        try_via(pp, ck, zones, s, (act_xy_t){mx + r * cos(a), my + r * sin(a)}, 0.3 + 0.7 * rnd(mem), 0, goal, via,
                count);
    }
}

/* How far p is from the goal, plus how deep it is inside obstacles'
 * clearances (the ball's STOP circle a robot was caught in) and how near the
 * edge of the allowed area (the field's edge lies field_margin inside it:
 * a robot escaping a wedge does not leave the field), weighted. */
#define OVERLAP_WEIGHT 3.0
#define EDGE_CLEARANCE 0.35 /* m: beyond field_margin (0.3) */
static double stuck_cost(const act_checker_t *ck, act_xy_t p, act_xy_t goal)
{
    double c = hypot(goal.x - p.x, goal.y - p.y);
    c += OVERLAP_WEIGHT * act_fmax(0, EDGE_CLEARANCE - act_zone_clearance(&ck->zones, p));
    for (int j = 0; j < ck->n_obs; j++) {
        const double in = sqrt(ck->rr[0][j]) - hypot(p.x - ck->ox[0][j], p.y - ck->oy[0][j]);
        if (in > 0)
            c += OVERLAP_WEIGHT * in;
    }
    return c;
}

/* Stuck (nothing to the goal is free and the robot stands): a free motion
 * that stops at a better point (a ring of end points around the robot):
 * nearer the goal, or out of a clearance it stands in; the best one; false
 * if none.  Braking in place would keep a robot wedged between robots, or
 * inside the ball's STOP circle, for ever. */
static bool search_partial(const act_planner_params_t *pp, const act_checker_t *ck, const act_zones_t *z,
                           const act_state_t *s, act_xy_t goal, cand_t *out, int *count)
{
    const act_xy_t p0 = {s->x, s->y}, v0 = {s->vx, s->vy};
    const double dir = atan2(goal.y - p0.y, goal.x - p0.x);
    static const double ring_angle[] = {0, 0.35, -0.35, 0.8, -0.8, 1.3, -1.3, 2.0, -2.0, PI};
    static const double ring_dist[] = {0.2, 0.4, 0.7};
    double best = stuck_cost(ck, p0, goal) - PARTIAL_GAIN;
    bool found = false;
    for (int i = 0; i < (int)(sizeof ring_dist / sizeof *ring_dist); i++)
        for (int k = 0; k < (int)(sizeof ring_angle / sizeof *ring_angle); k++) {
            const double a = dir + ring_angle[k];
            const act_xy_t q =
                act_zone_project(z, (act_xy_t){p0.x + ring_dist[i] * cos(a), p0.y + ring_dist[i] * sin(a)}, 0.01);
            const double cost = stuck_cost(ck, q, goal);
            if (cost >= best)
                continue;
            cand_t c;
            act_motion_direct(&c.m, p0, v0, q, pp->vmax, pp->amax);
            check(pp, ck, &c);
            (*count)++;
            if (is_free(&c)) {
                best = cost;
                *out = c;
                found = true;
            }
        }
    return found;
}

/* Braking to a stop at pp's deceleration. */
static void brake_candidate(const act_planner_params_t *pp, const act_checker_t *ck, const act_state_t *s,
                            cand_t *out)
{
    const act_xy_t p0 = {s->x, s->y}, v0 = {s->vx, s->vy};
    const double sp = hypot(v0.x, v0.y), stop = sp * sp / (2 * pp->amax);
    act_xy_t to = p0;
    if (sp > 1e-6)
        to.x += v0.x / sp * stop, to.y += v0.y / sp * stop;
    act_motion_direct(&out->m, p0, v0, to, pp->vmax, pp->amax);
    check(pp, ck, out);
}

void act_plan(const act_planner_params_t *pp, act_checker_t *ck, const act_obstacle_t *obs, int n_obs,
              const act_zones_t *zones, double robot_radius, const act_state_t *s, double now, double goal_x,
              double goal_y, double goal_phi, act_plan_memory_t *mem, act_plan_t *out)
{
    const act_xy_t p0 = {s->x, s->y}, v0 = {s->vx, s->vy};
    const act_xy_t goal = free_goal(zones, obs, n_obs, robot_radius, (act_xy_t){goal_x, goal_y});
    act_checker_prepare(ck, obs, n_obs, zones, robot_radius, p0, pp->horizon);
    out->goal = goal;
    out->candidates = 1;

    cand_t best;
    act_motion_direct(&best.m, p0, v0, goal, pp->vmax, pp->amax);
    check(pp, ck, &best);
    out->result = ACT_PLAN_DIRECT;
    mem->have_sub = false;
    const bool was_partial = mem->partial;
    mem->partial = false;
    if (is_free(&best))
        goto done;
    const cand_t direct = best;
    cand_t via = best;
    via.c.t_hit = -1; /* any candidate beats it */
    via.c.min_gap = -INFINITY;
    via.c.what = ACT_HIT_NONE;
    int count = 0;
    search_via(pp, ck, zones, s, now, goal, &direct, mem, &via, &count);
    if (!is_free(&via) && pp->emergency > 1) {
        /* nothing free within the comfortable limits: what the robot can do */
        act_planner_params_t em = *pp;
        em.amax *= pp->emergency;
        em.random_samples = 0;
        search_via(&em, ck, zones, s, now, goal, &direct, mem, &via, &count);
    }
    out->candidates += count;
    const bool via_wins = better(&via, &best);
    if (via_wins)
        best = via;
    out->result = is_free(&best) ? ACT_PLAN_VIA : ACT_PLAN_BEST_EFFORT;
    if (!is_free(&best)) {
        /* nothing free: braking to a stop competes (hard braking too) */
        act_planner_params_t hard = *pp;
        hard.amax *= act_fmax(pp->emergency, 1);
        for (int k = 0; k < 2; k++) {
            cand_t brake;
            brake_candidate(k ? &hard : pp, ck, s, &brake);
            out->candidates++;
            if (better(&brake, &best)) {
                best = brake;
                out->result = ACT_PLAN_BRAKE;
            }
        }
    }
    if (!is_free(&best) || out->result == ACT_PLAN_BRAKE) {
        cand_t part;
        if ((hypot(v0.x, v0.y) < STUCK_SPEED || was_partial) &&
            search_partial(pp, ck, zones, s, goal, &part, &out->candidates)) {
            best = part;
            out->result = ACT_PLAN_PARTIAL;
        }
    }
    mem->have_sub = out->result != ACT_PLAN_BRAKE && out->result != ACT_PLAN_PARTIAL && via_wins && best.m.via;
    mem->partial = out->result == ACT_PLAN_PARTIAL;
    if (mem->have_sub) {
        mem->sub = best.m.sub;
        mem->switch_at = now + best.m.t_switch;
    }
done:
    out->motion = best.m;
    out->check = best.c;
    act_xy_t p, v;
    act_motion_state(&out->motion, pp->lookahead, &p, &v);
    out->vx = v.x;
    out->vy = v.y;
    const double phi_goal = s->phi + remainder(goal_phi - s->phi, 2 * PI);
    act_bb1_plan(&out->rot, s->phi, s->omega, phi_goal, pp->wmax, pp->alpha_max);
    double ph, w;
    act_bb1_state(&out->rot, pp->lookahead, &ph, &w);
    out->omega = w;
}

int act_plan_points(const act_plan_t *p, double dt, int max, double *x, double *y, double *t)
{
    int n = 0;
    for (double tt = 0; n < max; tt += dt) {
        act_xy_t q, v;
        const bool last = tt >= p->motion.T;
        act_motion_state(&p->motion, last ? p->motion.T : tt, &q, &v);
        x[n] = q.x;
        y[n] = q.y;
        t[n] = last ? p->motion.T : tt;
        n++;
        if (last)
            break;
    }
    return n;
}
