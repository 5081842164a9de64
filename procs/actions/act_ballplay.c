/* Actions with the ball (§4.7.7, Tab. 4.5): SHOOT, PASS, RECEIVE_PASS,
 * LINE_DEFENCE, FETCH_BALL.  They use the firmware's automatics: the
 * kicker fires through the light barrier (KICK_ON_BARRIER) and is armed only
 * once the robot stands behind the ball in the shot direction; the dribbler
 * runs on its own (AUTO) or on, with stop_on_ball; for a ball at rest the
 * last metre of a shot is the firmware's aimed-shot element (SHOT), driven
 * at 625 Hz on the robot's own odometry instead of from outside with the
 * camera's latency. */
#include <math.h>
#include <stdio.h>

#include "act_actions.h"

#define PI 3.14159265358979323846
#define RUNNING XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING
#define DONE XB_ROBOT_ACTION_STATE_T_STATUS_DONE

static act_xy_t me_xy(const act_ctx_t *c) { return (act_xy_t){c->me->x, c->me->y}; }
static act_xy_t ball_xy(const act_ctx_t *c) { return (act_xy_t){c->w->ball.x, c->w->ball.y}; }
static act_xy_t ball_v(const act_ctx_t *c) { return (act_xy_t){c->w->ball.vx, c->w->ball.vy}; }
static act_xy_t dir_of(double a) { return (act_xy_t){cos(a), sin(a)}; }

static void plan_to(act_out_t *o, act_xy_t p, double phi, double vmax)
{
    o->mode = ACT_OUT_PLAN;
    o->gx = p.x;
    o->gy = p.y;
    o->gphi = phi;
    o->vmax = vmax;
}

/* The ball at the kicker plate: in the light barrier's reach. */
static bool ball_at_plate(const act_ctx_t *c, double slack)
{
    if (!c->w->ball.valid)
        return false;
    const double front = c->cfg->kicker_front, br = c->cfg->field.ball_radius;
    const act_xy_t d = act_sub(ball_xy(c), me_xy(c));
    const double fx = d.x * cos(c->me->phi) + d.y * sin(c->me->phi);
    const double fy = -d.x * sin(c->me->phi) + d.y * cos(c->me->phi);
    return fx > front - 0.01 && fx < front + br + 0.015 + slack && fabs(fy) < 0.035 + slack;
}

/* The ball is ours: touching our plate (within the camera's noise) and
 * moving with us, or held by our dribbler as the tracker says. */
static bool ball_held(const act_ctx_t *c)
{
    const act_ball_t *b = &c->w->ball;
    if (!b->valid)
        return false;
    const double rel = hypot(b->vx - c->me->vx, b->vy - c->me->vy);
    const bool touching = ball_at_plate(c, -0.007); /* ball centre within 8 mm of the plate contact */
    return touching && (rel < 0.3 || (b->held && b->touch_team == c->team && b->touch_id == c->id));
}

/* Earliest point of the moving ball's path where the robot, placed by
 * place(), can be before the ball; the ball's rest point if none. */
typedef act_xy_t (*place_fn)(const act_ctx_t *c, act_xy_t ball_at, const void *arg);

static double meet(const act_ctx_t *c, place_fn place, const void *arg, act_xy_t *ball_at, act_xy_t *robot_at)
{
    const double dec = c->cfg->ball_roll_decel;
    for (double tau = 0; tau <= 3.0; tau += 0.05) {
        act_xy_t p, v;
        act_ball_predict(&c->w->ball, dec, tau, &p, &v);
        const act_xy_t r = place(c, p, arg);
        if (act_zone_clearance(c->zones, r) > 0 && act_time_to(c, r) <= tau) {
            *ball_at = p;
            *robot_at = r;
            return tau;
        }
    }
    *ball_at = act_ball_rest(&c->w->ball, dec);
    *robot_at = place(c, *ball_at, arg);
    return INFINITY;
}

/* ---------------- SHOOT and PASS ---------------- */

#define STAGE 0.25 /* m behind the ball centre where the robot lines up */

static act_xy_t stage_for(const act_ctx_t *c, act_xy_t ball_at, const void *arg)
{
    const act_xy_t aim = *(const act_xy_t *)arg;
    (void)c;
    return act_sub(ball_at, act_scale(act_unit(act_sub(aim, ball_at), (act_xy_t){1, 0}), STAGE));
}

static void go_get_ball(const act_ctx_t *c, act_slot_t *s, act_out_t *o, int approach, int grab);
static act_xy_t wall_approach(const act_ctx_t *c, act_xy_t B, bool *near);

/* A ball the robot cannot get behind: fetched with the dribbler (phases 4,
 * 5), pulled away from the wall (6), turned toward the aim and kicked out of
 * the dribbler (7). */
static void wall_shot(const act_ctx_t *c, act_slot_t *s, act_out_t *o, act_xy_t aim, double ball_speed)
{
    const act_config_t *cfg = c->cfg;
    if (!(ball_held(c) || (s->phase >= 6 && ball_at_plate(c, 0.03)))) {
        go_get_ball(c, s, o, 4, 5);
        return;
    }
    o->dribbler = XB_ROBOT_COMMAND_T_DRIBBLER_ON;
    o->near_field = false;
    bool at_wall;
    const act_xy_t n = wall_approach(c, ball_xy(c), &at_wall);
    const act_xy_t me = me_xy(c);
    if (at_wall && s->phase != 7) {
        if (s->phase != 6)
            s->latch_goal = act_sub(me, act_scale(n, 0.35));
        plan_to(o, s->latch_goal, c->me->phi, cfg->dribble_speed);
        o->amax = cfg->dribble_accel;
        act_phase(s, c->w->t, 6, "pulling out", RUNNING);
        return;
    }
    const act_xy_t d = act_sub(aim, ball_xy(c));
    const double h = atan2(d.y, d.x), herr = remainder(h - c->me->phi, 2 * PI);
    if (s->phase != 7)
        s->latch_goal = me;
    plan_to(o, s->latch_goal, h, cfg->dribble_speed);
    o->amax = cfg->dribble_accel;
    o->wmax = cfg->dribble_omega; /* turning with the ball: slowly, or it comes loose */
    if (fabs(herr) < 0.05) {
        /* the dribbler lets go as the kicker fires (the simulator's dribbler
         * would catch the kicked ball again) */
        o->dribbler = XB_ROBOT_COMMAND_T_DRIBBLER_OFF;
        o->kick_mode = XB_ROBOT_COMMAND_T_KICK_ON_BARRIER;
        o->kick_speed = fmin(ball_speed, cfg->kick_speed_max);
    }
    act_phase(s, c->w->t, 7, "turn and kick", RUNNING);
}

/* Tab. 4.5 "gezielter Ballschuss": a moving ball is met where a linear
 * prediction puts it, else the robot gets behind the ball in the shot
 * direction; standing there it arms the light barrier and drives through
 * the ball.  kick: the ball speed wanted; returns when kicked (DONE);
 * again: play a saved or blocked ball once more (SHOOT, not PASS). */
static void shot(const act_ctx_t *c, act_slot_t *s, act_out_t *o, act_xy_t aim, double ball_speed, bool again)
{
    const act_config_t *cfg = c->cfg;
    const act_ball_t *b = &c->w->ball;
    o->kick_mode = XB_ROBOT_COMMAND_T_KICK_OFF;
    if (s->phase == 3) {
        /* kicked: the robot waits while the ball runs toward the aim; once it
         * is slow or turned away short of the aim (saved, blocked, deflected)
         * a SHOOT plays it again (a regie repeats the action, so the phase
         * would otherwise keep the robot braking beside a loose ball for
         * good).  A ball past the aim (a goal) stays done, and so does a
         * PASS (the ball is the mate's now). */
        const double v = b->valid ? hypot(b->vx, b->vy) : 0;
        const act_xy_t ua = act_unit(act_sub(aim, ball_xy(c)), (act_xy_t){1, 0});
        const bool away = b->valid && v > 0.5 && act_dot(ball_v(c), ua) > 0.7 * v;
        const bool past = act_dot(act_sub(ball_xy(c), aim), act_sub(aim, me_xy(c))) > 0;
        if (!again || !b->valid || away || past || c->w->t - s->t_phase < 300000) {
            o->mode = ACT_OUT_BRAKE;
            return;
        }
        s->latched = false;
        act_phase(s, c->w->t, 1, "behind ball", RUNNING);
    }
    if (!b->valid) {
        o->mode = ACT_OUT_BRAKE;
        s->latched = false;
        act_phase(s, c->w->t, 0, "no ball", RUNNING);
        snprintf(s->reason, sizeof s->reason, "the ball is not in OBJECTS");
        return;
    }
    const bool ours = b->touch_team == c->team && b->touch_id == c->id;
    const act_xy_t bv = ball_v(c);
    const double speed = act_norm(bv);
    /* kicked: the ball leaves us fast toward the aim (the tracker's kick
     * flag alone also fires when a dribbled ball comes loose) */
    const act_xy_t to_aim = act_unit(act_sub(aim, ball_xy(c)), (act_xy_t){1, 0});
    if ((s->phase == 2 || s->phase == 7) && speed > 0.8 && act_dot(bv, to_aim) > 0.8 * speed &&
        act_norm(act_sub(ball_xy(c), me_xy(c))) > 0.12 && (ours || b->touch_team < 0)) {
        s->latched = false;
        o->mode = ACT_OUT_BRAKE;
        act_phase(s, c->w->t, 3, "kicked", DONE);
        return;
    }
    const bool moving = speed > 0.15;
    act_xy_t P = ball_xy(c), S;
    if (moving)
        meet(c, stage_for, &aim, &P, &S);
    else
        S = stage_for(c, P, &aim);
    const act_xy_t u = act_unit(act_sub(aim, P), (act_xy_t){1, 0});
    const double h = atan2(u.y, u.x);
    if (s->phase >= 4 || (!moving && act_zone_clearance(c->zones, S) < 0)) {
        /* no room behind the ball (a wall): take it, pull it out, turn, kick */
        wall_shot(c, s, o, aim, ball_speed);
        return;
    }
    const act_xy_t rel = act_sub(me_xy(c), P);
    const double along = act_dot(rel, u), lateral = act_cross(u, rel);
    const double herr = remainder(h - c->me->phi, 2 * PI);
    /* the kicked ball leaves at robot speed + kick speed: the robot comes in
     * faster when the kicker alone is not enough */
    const double approach = fmin(fmax(ball_speed - cfg->kick_speed_max, cfg->shot_approach), cfg->shot_approach_max);
    const double kick = fmin(fmax(ball_speed - approach, 0.3), cfg->kick_speed_max);
    if (s->phase < 2) {
        const act_xy_t ub0 = act_unit(act_sub(aim, ball_xy(c)), u);
        const act_xy_t tb = act_sub(ball_xy(c), me_xy(c));
        const double ahead0 = act_dot(tb, ub0), off0 = act_cross(ub0, tb);
        const bool lined = moving ? (ahead0 > 0.1 && ahead0 < 0.45 && fabs(off0) < 0.03 &&
                                     fabs(remainder(atan2(ub0.y, ub0.x) - c->me->phi, 2 * PI)) < 0.1)
                                  : (along < -0.12 && along > -0.4 && fabs(lateral) < 0.025 && fabs(herr) < 0.07);
        if (lined) {
            act_phase(s, c->w->t, 2, "kick", RUNNING);
            s->latched = false;
        } else {
            plan_to(o, S, h, 0);
            o->avoid_ball = true;
            o->ball_margin = cfg->ball_margin;
            act_phase(s, c->w->t, 1, "behind ball", RUNNING);
            return;
        }
    }
    /* phase 2: through the ball, kicker armed for the barrier.  Measured
     * against the ball where it is now: the robot keeps it centred on its
     * plate (lateral offset and the ball's own lateral speed) and closes in
     * along the shot line, so a rolling ball meets the light barrier. */
    const act_xy_t B = ball_xy(c);
    const act_xy_t ub = act_unit(act_sub(aim, B), u), nb = {-ub.y, ub.x};
    const act_xy_t to_ball = act_sub(B, me_xy(c));
    const double ahead = act_dot(to_ball, ub), off = act_dot(to_ball, nb);
    const double hb = atan2(ub.y, ub.x), herr_b = remainder(hb - c->me->phi, 2 * PI);
    const bool lost = fabs(off) > 0.07 || ahead < 0.03 || ahead > 0.6 || fabs(herr_b) > 0.25;
    if (lost && !(s->latched && c->w->t - s->latch_t < (int64_t)(1e6 * (s->latch_T + 0.3)))) {
        s->latched = false;
        plan_to(o, S, h, 0);
        o->avoid_ball = true;
        o->ball_margin = cfg->ball_margin;
        act_phase(s, c->w->t, 1, "behind ball", RUNNING);
        return;
    }
    o->kick_mode = XB_ROBOT_COMMAND_T_KICK_ON_BARRIER;
    o->kick_speed = kick;
    if (!moving && cfg->shot_element) {
        if (s->latched && c->w->t - s->latch_t > (int64_t)(1e6 * (s->latch_T + 0.5)))
            s->latched = false; /* ran out without a kick: line up again */
        if (!s->latched) {
            const act_xy_t end = act_add(P, act_scale(u, 0.04));
            const act_xy_t d = act_sub(end, me_xy(c));
            xb_track_element_t el = {0};
            el.kind = XB_TRACK_ELEMENT_T_KIND_SHOT;
            el.length = act_norm(d);
            el.direction = remainder(atan2(d.y, d.x) - c->me->phi, 2 * PI);
            el.end_phi = herr;
            el.speed = approach;
            s->latch = el;
            s->latched = true;
            s->latch_t = c->w->t;
            s->latch_T = el.length / el.speed + el.speed / (0.5 * cfg->robot.control.max_accel);
        }
        o->mode = ACT_OUT_TRACK;
        o->track = s->latch;
        return;
    }
    s->latched = false;
    const double v_along = fmax(act_dot(bv, ub) + approach, 0.2);
    const double v_lat = act_dot(bv, nb) + 5.0 * off;
    o->mode = ACT_OUT_VELOCITY;
    o->vx = v_along * ub.x + v_lat * nb.x;
    o->vy = v_along * ub.y + v_lat * nb.y;
    o->omega = fmin(fmax(5.0 * herr_b, -cfg->plan.wmax), cfg->plan.wmax);
    o->gx = B.x;
    o->gy = B.y;
    o->gphi = hb;
}

void act_run_shoot(const act_ctx_t *c, act_slot_t *s, act_out_t *o)
{
    const act_xy_t aim = {s->a.tx, s->a.ty};
    /* default: strong enough to arrive with 1 m/s, at least the kicker's full shot */
    double want = act_param(&s->a, 0, 0);
    if (want <= 0) {
        const double d = c->w->ball.valid ? act_norm(act_sub(aim, ball_xy(c))) : 0;
        want = fmax(act_kick_speed_for(d, 1.0, c->cfg->ball_slide_decel, c->cfg->ball_roll_decel),
                    c->cfg->kick_speed_max + c->cfg->shot_approach);
    }
    shot(c, s, o, aim, want, true);
}

/* A pass: a shot at the receive point, the kick chosen so that the ball
 * arrives there with the wanted speed (ball model: sliding, then rolling). */
void act_run_pass(const act_ctx_t *c, act_slot_t *s, act_out_t *o)
{
    const act_action_t *a = &s->a;
    act_xy_t to = {a->tx, a->ty};
    if (act_param(a, 1, 0) != 1) {
        const act_body_t *m = (a->ref_id >= 0 && a->ref_id < ACT_IDS) ? &c->w->robot[c->team][a->ref_id] : NULL;
        if (!m || !m->valid) {
            o->mode = ACT_OUT_BRAKE;
            act_phase(s, c->w->t, 0, "no receiver", RUNNING);
            snprintf(s->reason, sizeof s->reason, "team mate %d is not in OBJECTS", a->ref_id);
            return;
        }
        to = (act_xy_t){m->x, m->y};
    }
    const double d = c->w->ball.valid ? act_norm(act_sub(to, ball_xy(c))) : 0;
    const double want = act_param(a, 0, c->cfg->pass_speed);
    const double v0 = act_kick_speed_for(d, want, c->cfg->ball_slide_decel, c->cfg->ball_roll_decel);
    shot(c, s, o, to, v0, false);
    if (s->status == RUNNING && v0 > c->cfg->kick_speed_max + c->cfg->shot_approach_max)
        snprintf(s->reason, sizeof s->reason, "out of range: %.2f m/s needed, %.2f possible", v0,
                 c->cfg->kick_speed_max + c->cfg->shot_approach_max);
}

/* ---------------- RECEIVE_PASS ---------------- */

typedef struct {
    bool redirect;
    act_xy_t target;
} receive_arg_t;

/* Heading to meet a ball coming along v at p: facing it (stop), or turned
 * toward the target (redirect), at most 60° off the incoming line so the
 * ball still meets the plate. */
static double receive_heading(const act_ctx_t *c, act_xy_t p, const receive_arg_t *r)
{
    const act_xy_t back = act_unit(act_scale(ball_v(c), -1), (act_xy_t){-1, 0});
    const double face = atan2(back.y, back.x);
    if (!r->redirect)
        return face;
    const act_xy_t t = act_sub(r->target, p);
    const double want = atan2(t.y, t.x), off = remainder(want - face, 2 * PI);
    return face + fmin(fmax(off, -1.05), 1.05);
}

static act_xy_t receive_place(const act_ctx_t *c, act_xy_t ball_at, const void *arg)
{
    const double h = receive_heading(c, ball_at, arg);
    return act_sub(ball_at, act_scale(dir_of(h), c->cfg->kicker_front + c->cfg->field.ball_radius));
}

/* Tab. 4.5 "Passannahme": a moving ball is met at the nearest point of its
 * way the robot reaches in time, in the reflection orientation toward the
 * shot target (redirect) or facing it with the dribbler (stop); a ball at
 * rest: stand still. */
void act_run_receive_pass(const act_ctx_t *c, act_slot_t *s, act_out_t *o)
{
    const act_action_t *a = &s->a;
    const receive_arg_t r = {act_param(a, 0, 0) == 1, {a->tx, a->ty}};
    const act_ball_t *b = &c->w->ball;
    if (!b->valid) {
        o->mode = ACT_OUT_BRAKE;
        act_phase(s, c->w->t, 0, "no ball", RUNNING);
        return;
    }
    if (s->phase == 3 || (s->phase == 2 && ball_at_plate(c, 0.04))) {
        o->mode = ACT_OUT_BRAKE;
        o->dribbler = r.redirect ? XB_ROBOT_COMMAND_T_DRIBBLER_AUTO : XB_ROBOT_COMMAND_T_DRIBBLER_ON;
        return;
    }
    if (!r.redirect && ball_held(c)) {
        o->mode = ACT_OUT_BRAKE;
        o->dribbler = XB_ROBOT_COMMAND_T_DRIBBLER_ON;
        act_phase(s, c->w->t, 2, "received", DONE);
        return;
    }
    if (r.redirect && s->phase == 1 && b->kick_utime > s->kick_seen && b->touch_team == c->team &&
        b->touch_id == c->id) {
        o->mode = ACT_OUT_BRAKE;
        act_phase(s, c->w->t, 3, "redirected", DONE);
        return;
    }
    const act_xy_t to_me = act_sub(me_xy(c), ball_xy(c));
    const bool coming = act_norm(ball_v(c)) > 0.3 && act_dot(ball_v(c), to_me) > 0;
    if (!coming) {
        /* Tab. 4.5 "Sonst Bleibe Stehen", facing the passer or the ball */
        act_xy_t face = ball_xy(c);
        if (a->ref_team >= 0 && a->ref_id >= 0 && c->w->robot[a->ref_team][a->ref_id].valid)
            face = (act_xy_t){c->w->robot[a->ref_team][a->ref_id].x, c->w->robot[a->ref_team][a->ref_id].y};
        if (s->phase != 0)
            s->latch_goal = me_xy(c); /* where it waits */
        plan_to(o, s->latch_goal, atan2(face.y - c->me->y, face.x - c->me->x), 0);
        o->dribbler = r.redirect ? XB_ROBOT_COMMAND_T_DRIBBLER_OFF : XB_ROBOT_COMMAND_T_DRIBBLER_AUTO;
        act_phase(s, c->w->t, 0, "waiting", RUNNING);
        return;
    }
    act_xy_t P, R;
    meet(c, receive_place, &r, &P, &R);
    /* the nearest point of the ball's way if it cannot be met in time */
    const act_xy_t u = act_unit(ball_v(c), (act_xy_t){1, 0});
    const double along = act_dot(to_me, u);
    const act_xy_t nearest = act_add(ball_xy(c), act_scale(u, fmax(along, 0)));
    if (act_norm(act_sub(R, me_xy(c))) > act_norm(act_sub(receive_place(c, nearest, &r), me_xy(c))) + 0.3) {
        P = nearest;
        R = receive_place(c, nearest, &r);
    }
    const double h = receive_heading(c, P, &r);
    plan_to(o, R, h, 0);
    if (r.redirect) {
        o->kick_mode = XB_ROBOT_COMMAND_T_KICK_ON_BARRIER;
        o->kick_speed = c->cfg->kick_speed_max;
        o->dribbler = XB_ROBOT_COMMAND_T_DRIBBLER_OFF;
    } else {
        o->dribbler = XB_ROBOT_COMMAND_T_DRIBBLER_ON;
        o->stop_on_ball = true;
    }
    act_phase(s, c->w->t, 1, "intercept", RUNNING);
}

/* ---------------- LINE_DEFENCE ---------------- */

/* Tab. 4.5 "Linienverteidigung": far from the defended object, the middle
 * of the line; else the intercept of the object on the line: where its way
 * crosses it when it moves toward the line, otherwise where the object
 * stands seen along the defence orientation. */
void act_run_line_defence(const act_ctx_t *c, act_slot_t *s, act_out_t *o)
{
    const act_action_t *a = &s->a;
    const act_xy_t p0 = {act_param(a, 0, 0), act_param(a, 1, 0)}, p1 = {act_param(a, 2, 0), act_param(a, 3, 0)};
    const act_xy_t d = act_sub(p1, p0), mid = act_scale(act_add(p0, p1), 0.5);
    const act_xy_t ud = dir_of(a->tphi);
    act_xy_t O, V;
    bool have = false;
    if (a->ref_team < 0 || a->ref_id < 0) {
        have = c->w->ball.valid;
        O = ball_xy(c);
        V = ball_v(c);
    } else {
        const act_body_t *r = &c->w->robot[a->ref_team][a->ref_id];
        have = r->valid;
        O = (act_xy_t){r->x, r->y};
        V = (act_xy_t){r->vx, r->vy};
    }
    o->dribbler = XB_ROBOT_COMMAND_T_DRIBBLER_AUTO;
    if (!have || act_norm(act_sub(O, mid)) > 4.0) {
        plan_to(o, mid, a->tphi, 0);
        act_phase(s, c->w->t, 0, have ? "object far" : "no object", RUNNING);
        return;
    }
    /* where the object's way crosses the line: O + k V = p0 + t d */
    const double den = act_cross(V, d);
    const double toward = -act_dot(V, ud); /* the object approaches against the defence orientation */
    double t = -1;
    if (fabs(den) > 1e-9 && toward > 0.2) {
        const act_xy_t w = act_sub(p0, O);
        const double k = act_cross(w, d) / den;
        if (k > 0)
            t = act_cross(w, V) / den;
    }
    int phase = 2;
    const char *name = "intercept";
    if (t < -0.25 || t > 1.25 || t == -1) {
        /* mirror: the point X on the line with O - X along the defence orientation */
        const double den2 = act_cross(ud, d);
        t = fabs(den2) > 1e-9 ? act_cross(ud, act_sub(O, p0)) / den2 : 0.5;
        phase = 1;
        name = "guarding";
    }
    t = fmin(fmax(t, 0), 1);
    const act_xy_t X = act_add(p0, act_scale(d, t));
    plan_to(o, X, a->tphi, 0);
    act_phase(s, c->w->t, phase, name, RUNNING);
}

/* ---------------- FETCH_BALL ---------------- */

/* Outward normals of the walls the ball lies near (the robot comes from the field side). */
static act_xy_t wall_approach(const act_ctx_t *c, act_xy_t B, bool *near)
{
    const xb_field_params_t *f = &c->cfg->field;
    const double X = f->length / 2 + f->boundary, Y = f->width / 2 + f->boundary, near_d = 0.2;
    act_xy_t n = {0, 0};
    if (B.x > X - near_d)
        n.x += 1;
    if (B.x < -X + near_d)
        n.x -= 1;
    if (B.y > Y - near_d)
        n.y += 1;
    if (B.y < -Y + near_d)
        n.y -= 1;
    *near = n.x != 0 || n.y != 0;
    return act_unit(n, (act_xy_t){1, 0});
}

/* To the ball with the dribbler: from the field side when it lies at a wall
 * (the walls' normals), else straight from the robot; lined up behind it, in
 * slowly with the dribbler on until the light barrier stops the robot.
 * Phases `approach` and `grab` are the caller's numbers. */
static void go_get_ball(const act_ctx_t *c, act_slot_t *s, act_out_t *o, int approach, int grab)
{
    const act_config_t *cfg = c->cfg;
    const act_ball_t *b = &c->w->ball;
    const act_xy_t B = ball_xy(c), me = me_xy(c);
    bool at_wall;
    act_xy_t u = wall_approach(c, B, &at_wall);
    if (!at_wall)
        u = act_unit(act_sub(B, me), (act_xy_t){1, 0});
    /* a moving ball: go to where it will be */
    act_xy_t P = B, bv;
    if (act_norm(ball_v(c)) > 0.2)
        act_ball_predict(b, cfg->ball_roll_decel, fmin(act_time_to(c, B), 1.5), &P, &bv);
    const double h = atan2(u.y, u.x);
    const act_xy_t rel = act_sub(me, P);
    const double along = act_dot(rel, u), lateral = act_cross(u, rel);
    const double herr = remainder(h - c->me->phi, 2 * PI);
    o->near_field = false;
    o->dribbler = XB_ROBOT_COMMAND_T_DRIBBLER_ON;
    const bool lined_up = along < -0.1 && along > -0.45 && fabs(lateral) < 0.03 && fabs(herr) < 0.12;
    if (s->phase == grab ? (fabs(lateral) < 0.07 && fabs(herr) < 0.3 && along < 0.02) : lined_up) {
        o->mode = ACT_OUT_VELOCITY;
        const act_xy_t nrm = {-u.y, u.x};
        const double v = 0.4;
        o->vx = v * u.x - 4.0 * lateral * nrm.x;
        o->vy = v * u.y - 4.0 * lateral * nrm.y;
        o->omega = fmin(fmax(5.0 * herr, -cfg->plan.wmax), cfg->plan.wmax);
        o->stop_on_ball = true;
        o->wall_margin = 0.002;
        o->gx = P.x;
        o->gy = P.y;
        o->gphi = h;
        act_phase(s, c->w->t, grab, "grab", RUNNING);
        return;
    }
    const act_xy_t S = act_sub(P, act_scale(u, 0.25));
    plan_to(o, S, h, 0);
    o->avoid_ball = true;
    o->ball_margin = 0.04;
    o->dribbler = XB_ROBOT_COMMAND_T_DRIBBLER_AUTO;
    act_phase(s, c->w->t, approach, "approach", RUNNING);
}

/* Tab. 4.5 "Ballholen": with the ball on the robot's side of the
 * demarcation line, go to the ball with the dribbler (light barrier and
 * dribbler automatic), facing it; a ball behind the line: wait at the line
 * facing it.  Held, the ball is carried to the target if asked. */
void act_run_fetch_ball(const act_ctx_t *c, act_slot_t *s, act_out_t *o)
{
    const act_action_t *a = &s->a;
    const act_config_t *cfg = c->cfg;
    const act_ball_t *b = &c->w->ball;
    const bool bring = act_param(a, 4, 0) == 1;
    if (!b->valid) {
        o->mode = ACT_OUT_BRAKE;
        act_phase(s, c->w->t, 0, "no ball", RUNNING);
        return;
    }
    const act_xy_t B = ball_xy(c), me = me_xy(c);
    if (ball_held(c) || (s->phase >= 3 && ball_at_plate(c, 0.03))) {
        o->dribbler = XB_ROBOT_COMMAND_T_DRIBBLER_ON;
        o->near_field = false;
        if (bring) {
            const act_xy_t t = {a->tx, a->ty};
            const act_xy_t dd = act_sub(t, me);
            const bool there = act_norm(dd) < 0.05;
            plan_to(o, t, there ? c->me->phi : atan2(dd.y, dd.x), cfg->dribble_speed);
            o->amax = cfg->dribble_accel;
            if (act_norm(dd) < 0.3)
                o->gphi = c->me->phi;
            act_phase(s, c->w->t, there ? 4 : 3, there ? "delivered" : "carrying", there ? DONE : RUNNING);
        } else {
            o->mode = ACT_OUT_BRAKE;
            act_phase(s, c->w->t, 3, "holding", DONE);
        }
        return;
    }
    const act_xy_t l0 = {act_param(a, 0, 0), act_param(a, 1, 0)}, l1 = {act_param(a, 2, 0), act_param(a, 3, 0)};
    const act_xy_t ld = act_sub(l1, l0);
    if (act_norm(ld) > 1e-6) {
        if (s->side == 0)
            s->side = act_cross(ld, act_sub(me, l0)) >= 0 ? 1 : -1;
        const int ball_side = act_cross(ld, act_sub(B, l0)) >= 0 ? 1 : -1;
        if (ball_side != s->side) {
            const act_xy_t u = act_unit(ld, (act_xy_t){1, 0});
            const double k = act_dot(act_sub(B, l0), u);
            const act_xy_t nrm = act_scale((act_xy_t){-u.y, u.x}, s->side);
            const act_xy_t wait = act_add(act_add(l0, act_scale(u, k)), act_scale(nrm, cfg->robot.radius + 0.1));
            plan_to(o, wait, atan2(B.y - wait.y, B.x - wait.x), 0);
            o->avoid_ball = true;
            o->ball_margin = cfg->ball_margin;
            act_phase(s, c->w->t, 0, "ball behind the line", RUNNING);
            return;
        }
    }
    go_get_ball(c, s, o, 1, 2);
}
