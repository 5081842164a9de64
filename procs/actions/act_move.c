/* Actions that move a robot without the ball: STOP, GOTO, FOLLOW_OBJECT,
 * FIND_SPACE (Tab. 4.5), FOLLOW_PATH (Tab. 4.2). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "act_actions.h"

#define PI 3.14159265358979323846

static act_xy_t me_xy(const act_ctx_t *c) { return (act_xy_t){c->me->x, c->me->y}; }

static void plan_to(act_out_t *o, double x, double y, double phi, double vmax)
{
    o->mode = ACT_OUT_PLAN;
    o->gx = x;
    o->gy = y;
    o->gphi = phi;
    o->vmax = vmax;
}

void act_run_stop(const act_ctx_t *c, act_slot_t *s, act_out_t *o)
{
    o->mode = ACT_OUT_BRAKE;
    const double sp = hypot(c->me->vx, c->me->vy);
    if (sp < 0.05 && fabs(c->me->omega) < 0.2)
        act_phase(s, c->w->t, 1, "stopped", XB_ROBOT_ACTION_STATE_T_STATUS_DONE);
    else
        act_phase(s, c->w->t, 0, "braking", XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING);
}

void act_run_goto(const act_ctx_t *c, act_slot_t *s, act_out_t *o)
{
    const act_action_t *a = &s->a;
    const double tol = act_param(a, 1, c->cfg->pos_tolerance), atol = act_param(a, 2, c->cfg->angle_tolerance);
    plan_to(o, a->tx, a->ty, a->tphi, act_param(a, 0, 0));
    const double d = hypot(a->tx - c->me->x, a->ty - c->me->y), e = fabs(remainder(a->tphi - c->me->phi, 2 * PI));
    /* arrived = within the tolerances and standing (a robot passing through is not there) */
    const bool still = hypot(c->me->vx, c->me->vy) < 0.05 && fabs(c->me->omega) < 0.1;
    if (d <= tol && e <= atol && (still || s->phase == 1))
        act_phase(s, c->w->t, 1, "arrived", XB_ROBOT_ACTION_STATE_T_STATUS_DONE);
    else if (s->phase != 1 || d > 2 * tol || e > 2 * atol) /* hysteresis: noise does not flip DONE */
        act_phase(s, c->w->t, 0, "driving", XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING);
}

/* The object referenced: a robot of either team, or the ball (-1/-1). */
static bool ref_object(const act_ctx_t *c, const act_action_t *a, act_xy_t *p, act_xy_t *v)
{
    if (a->ref_team < 0 || a->ref_id < 0) {
        if (!c->w->ball.valid)
            return false;
        *p = (act_xy_t){c->w->ball.x, c->w->ball.y};
        *v = (act_xy_t){c->w->ball.vx, c->w->ball.vy};
        return true;
    }
    const act_body_t *b = &c->w->robot[a->ref_team][a->ref_id];
    if (!b->valid)
        return false;
    *p = (act_xy_t){b->x, b->y};
    *v = (act_xy_t){b->vx, b->vy};
    return true;
}

/* Tab. 4.5 "Objektverfolgung": stand at the target distance from the object,
 * on the side of the defended point, facing the object. */
void act_run_follow_object(const act_ctx_t *c, act_slot_t *s, act_out_t *o)
{
    const act_action_t *a = &s->a;
    act_xy_t p, v;
    if (!ref_object(c, a, &p, &v)) {
        o->mode = ACT_OUT_BRAKE;
        act_phase(s, c->w->t, 0, "object not seen", XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING);
        snprintf(s->reason, sizeof s->reason, "the followed object is not in OBJECTS");
        return;
    }
    /* a moving object is met where it will be when the robot gets there (0.2 s ahead at most) */
    const act_xy_t at = act_add(p, act_scale(v, 0.2));
    const double dist = act_param(a, 0, 0.3);
    const act_xy_t toward = act_unit(act_sub((act_xy_t){a->tx, a->ty}, at), act_unit(act_sub(me_xy(c), at), (act_xy_t){-1, 0}));
    const act_xy_t goal = act_add(at, act_scale(toward, dist));
    plan_to(o, goal.x, goal.y, atan2(p.y - goal.y, p.x - goal.x), 0);
    const bool near = hypot(goal.x - c->me->x, goal.y - c->me->y) < 0.05;
    act_phase(s, c->w->t, near ? 1 : 0, near ? "following" : "closing in", XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING);
}

/* Is the straight line from q to t free for the ball (every robot but me
 * keeps half the free width from it)? */
static bool line_free(const act_ctx_t *c, act_xy_t q, act_xy_t t, double half)
{
    const act_xy_t d = act_sub(t, q);
    const double L2 = fmax(act_dot(d, d), 1e-12);
    for (int team = 0; team < ACT_TEAMS; team++)
        for (int id = 0; id < ACT_IDS; id++) {
            const act_body_t *b = &c->w->robot[team][id];
            if (!b->valid || (team == c->team && id == c->id))
                continue;
            const act_xy_t r = {b->x - q.x, b->y - q.y};
            const double u = fmin(fmax(act_dot(r, d) / L2, 0), 1);
            const act_xy_t e = act_sub(r, act_scale(d, u));
            if (act_norm(e) < half)
                return false;
        }
    return true;
}

/* Tab. 4.5 "Freiraumsuche": raster the scan line, find the free intervals
 * (free line to the target point) at least as wide as the robot needs, and
 * stand in the middle of the one nearest the robot (the previous one while
 * it stays free). */
void act_run_find_space(const act_ctx_t *c, act_slot_t *s, act_out_t *o)
{
    const act_action_t *a = &s->a;
    const act_xy_t p0 = {act_param(a, 0, 0), act_param(a, 1, 0)}, p1 = {act_param(a, 2, 0), act_param(a, 3, 0)};
    const act_xy_t t = {a->tx, a->ty};
    const double width = act_param(a, 4, 2 * c->cfg->robot.radius + 0.1);
    const double L = act_norm(act_sub(p1, p0)), step = 0.02;
    const double half = c->cfg->robot.radius + c->cfg->field.ball_radius;
    const int n = L > 0 ? (int)(L / step) + 1 : 1;
    double best_s = -1, best_d = INFINITY, keep = -1;
    int run = 0;
    for (int i = 0; i <= n; i++) {
        const double sa = i * step;
        const act_xy_t q = act_add(p0, act_scale(act_unit(act_sub(p1, p0), (act_xy_t){1, 0}), fmin(sa, L)));
        const bool inside = i < n && act_zone_clearance(c->zones, q) > 0;
        const bool free = inside && line_free(c, q, t, half);
        if (free) {
            run++;
            continue;
        }
        if (run > 0 && (run - 1) * step >= width) {
            const double lo = (i - run) * step, hi = (i - 1) * step, mid = 0.5 * (lo + hi);
            const act_xy_t m = act_add(p0, act_scale(act_unit(act_sub(p1, p0), (act_xy_t){1, 0}), mid));
            const double d = act_norm(act_sub(m, me_xy(c)));
            if (d < best_d) {
                best_d = d;
                best_s = mid;
            }
            if (s->space_s >= lo && s->space_s <= hi)
                keep = mid;
        }
        run = 0;
    }
    if (keep >= 0)
        best_s = keep;
    if (best_s < 0) {
        s->space_s = -1;
        plan_to(o, c->me->x, c->me->y, atan2(t.y - c->me->y, t.x - c->me->x), 0);
        act_phase(s, c->w->t, 0, "no free space", XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING);
        snprintf(s->reason, sizeof s->reason, "no interval of %.2f m on the scan line sees the target", width);
        return;
    }
    s->space_s = best_s;
    const act_xy_t g = act_add(p0, act_scale(act_unit(act_sub(p1, p0), (act_xy_t){1, 0}), best_s));
    plan_to(o, g.x, g.y, atan2(t.y - g.y, t.x - g.x), 0);
    const bool there = act_norm(act_sub(g, me_xy(c))) < 0.05;
    act_phase(s, c->w->t, there ? 2 : 1, there ? "in free space" : "moving to free space",
              there ? XB_ROBOT_ACTION_STATE_T_STATUS_DONE : XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING);
}

/* The source path of FOLLOW_PATH; its version (a change restarts the follower). */
static const act_path_t *path_source(const act_ctx_t *c, act_slot_t *s, int *version)
{
    const int src = (int)act_param(&s->a, 0, 0);
    *version = 0;
    if (src == 1 && s->a.ref_team >= 0 && s->a.ref_team < ACT_TEAMS && s->a.ref_id >= 0 && s->a.ref_id < ACT_IDS) {
        *version = c->core->recorded_seq[s->a.ref_team][s->a.ref_id];
        return &c->core->recorded[s->a.ref_team][s->a.ref_id];
    }
    if (src == 2) {
        *version = c->core->drawn_seq;
        return &c->core->drawn;
    }
    if (src == 0)
        return s->points;
    return NULL;
}

/* Source 3: the planner's motion to the target pose, sampled. */
static void planned_path(const act_ctx_t *c, act_slot_t *s)
{
    act_plan_t plan;
    act_plan_memory_t mem;
    act_plan_memory_init(&mem, 77);
    const act_state_t st = {c->me->x, c->me->y, c->me->phi, c->me->vx, c->me->vy, c->me->omega};
    act_plan(&c->cfg->plan, &c->core->checker, c->obs, c->n_obs, c->zones, c->cfg->robot.radius, &st, 0, s->a.tx,
             s->a.ty, s->a.tphi, &mem, &plan);
    double x[400], y[400], t[400];
    const int n = act_plan_points(&plan, 0.02, 400, x, y, t);
    act_path_set(&s->follow, x, y, n, 0.05);
}

/* Tab. 4.2 "Lagepfad je 50 mm": waypoints every 50 mm; the set-point moves
 * on along the path as the robot gets within tolerance of it; implausible
 * points (outside the carpet) are not taken.  Between waypoints the robot
 * is steered along the path at the path speed (slower in curves and toward
 * the end) with cross-track feedback, so it follows the line, not a chain
 * of stops. */
void act_run_follow_path(const act_ctx_t *c, act_slot_t *s, act_out_t *o)
{
    const act_action_t *a = &s->a;
    const act_config_t *cfg = c->cfg;
    const int src = (int)act_param(a, 0, 0);
    int version;
    if (src == 3) {
        if (s->follow.n == 0)
            planned_path(c, s);
    } else {
        const act_path_t *from = path_source(c, s, &version);
        if (!from || from->n < 2) {
            o->mode = ACT_OUT_BRAKE;
            act_phase(s, c->w->t, 0, "no path", XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING);
            snprintf(s->reason, sizeof s->reason, "source %d has no path (yet)", src);
            return;
        }
        if (s->follow.n == 0 || version != s->follow_source_seq) {
            /* plausibility: only points on the carpet */
            act_path_t kept = {0};
            act_path_set(&kept, from->x, from->y, from->n, 0);
            int n = 0;
            for (int i = 0; i < kept.n; i++)
                if (act_zone_clearance(c->zones, (act_xy_t){kept.x[i], kept.y[i]}) > -0.3)
                    kept.x[n] = kept.x[i], kept.y[n] = kept.y[i], n++;
            act_path_set(&s->follow, kept.x, kept.y, n, 0.05);
            act_path_free(&kept);
            s->follow_source_seq = version;
            s->follow_s = act_path_project(&s->follow, (act_xy_t){c->me->x, c->me->y}, 0, 1e9);
        }
    }
    const act_path_t *P = &s->follow;
    if (P->n < 2) {
        o->mode = ACT_OUT_BRAKE;
        act_phase(s, c->w->t, 0, "no path", XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING);
        return;
    }
    const double speed = act_param(a, 1, 1.0), tol = act_param(a, 2, 0.05);
    const double Ltot = P->s[P->n - 1];
    const act_xy_t me = me_xy(c);
    s->follow_s = fmax(s->follow_s, act_path_project(P, me, fmax(s->follow_s - 0.1, 0), 0.6));
    /* Tab. 4.2: the set-point is the next waypoint beyond the robot within tolerance */
    while (s->follow_index + 1 < P->n && (P->s[s->follow_index] <= s->follow_s ||
                                         hypot(P->x[s->follow_index] - me.x, P->y[s->follow_index] - me.y) < tol))
        s->follow_index++;
    const act_xy_t end = {P->x[P->n - 1], P->y[P->n - 1]};
    const double hold_phi = src == 3 ? a->tphi : s->start_phi;
    if (Ltot - s->follow_s < tol && act_norm(act_sub(end, me)) < tol) {
        plan_to(o, end.x, end.y, hold_phi, 0);
        act_phase(s, c->w->t, 2, "at the end", XB_ROBOT_ACTION_STATE_T_STATUS_DONE);
        return;
    }
    /* speed: the set speed, braking toward the end, limited in curves */
    act_xy_t q, tan0, tan1, qa, ta;
    const double ahead = fmax(fabs(c->me->vx) + fabs(c->me->vy), speed) * cfg->plan.lookahead;
    act_path_at(P, s->follow_s, &q, &tan0);
    act_path_at(P, s->follow_s + ahead, &qa, &ta);
    double v = fmin(speed, sqrt(2 * 0.8 * cfg->plan.amax * fmax(Ltot - s->follow_s, 0)));
    for (double look = 0.05; look <= 0.4; look += 0.05) {
        act_xy_t q1;
        act_path_at(P, s->follow_s + look, &q1, &tan1);
        const double turn = fabs(remainder(atan2(tan1.y, tan1.x) - atan2(tan0.y, tan0.x), 2 * PI));
        const double kappa = turn / look;
        if (kappa > 1e-3)
            v = fmin(v, sqrt(cfg->path_lat_accel / kappa));
    }
    const act_xy_t err = act_sub(q, me);
    o->mode = ACT_OUT_VELOCITY;
    o->vx = v * ta.x + cfg->path_lateral_gain * err.x;
    o->vy = v * ta.y + cfg->path_lateral_gain * err.y;
    o->omega = fmin(fmax(4.0 * remainder(hold_phi - c->me->phi, 2 * PI), -cfg->plan.wmax), cfg->plan.wmax);
    o->gx = P->x[s->follow_index];
    o->gy = P->y[s->follow_index];
    o->gphi = hold_phi;
    act_phase(s, c->w->t, 1, "following", XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING);
}
