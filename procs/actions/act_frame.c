/* One OBJECTS frame of actions (act_core.h): the world, per robot its
 * obstacles, its action, and the command that carries the action out. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "act_actions.h"
#include "act_catalogue.h"
#include "formation_set.h"

#define PI 3.14159265358979323846

static const act_fn run[ACT_NUM_ACTIONS] = {
    act_run_stop,       act_run_goto,        act_run_follow_object, act_run_find_space,
    act_run_shoot,      act_run_receive_pass, act_run_line_defence, act_run_fetch_ball,
    act_run_follow_path, act_run_formation_member, act_run_pass};

void act_phase(act_slot_t *s, int64_t t, int phase, const char *name, int status)
{
    if (phase != s->phase) {
        s->t_phase = t;
        s->reason[0] = 0;
    }
    s->phase = phase;
    s->phase_name = name;
    s->status = status;
}

double act_param(const act_action_t *a, int i, double def)
{
    return i < a->n_params && a->p[i] != 0 ? a->p[i] : def;
}

int act_flags_index(int code)
{
    switch (code) {
    case XB_ROBOT_ACTION_T_ACTION_FIND_SPACE:
    case XB_ROBOT_ACTION_T_ACTION_FETCH_BALL:
        return 5;
    case XB_ROBOT_ACTION_T_ACTION_LINE_DEFENCE:
        return 4;
    case XB_ROBOT_ACTION_T_ACTION_STOP:
    case XB_ROBOT_ACTION_T_ACTION_FORMATION_MEMBER:
        return -1;
    default:
        return 3;
    }
}

unsigned act_flags(const act_action_t *a)
{
    const int i = act_flags_index(a->code);
    if (i < 0 || i >= a->n_params || !(a->p[i] >= 0) || a->p[i] > 255)
        return 0;
    return (unsigned)a->p[i];
}

double act_norm(act_xy_t a) { return hypot(a.x, a.y); }

act_xy_t act_unit(act_xy_t a, act_xy_t fallback)
{
    const double n = hypot(a.x, a.y);
    return n > 1e-9 ? (act_xy_t){a.x / n, a.y / n} : fallback;
}

double act_time_to(const act_ctx_t *c, act_xy_t p)
{
    act_bb2_t b;
    act_bb2_plan(&b, (act_xy_t){c->me->x, c->me->y}, (act_xy_t){c->me->vx, c->me->vy}, p, c->cfg->plan.vmax,
                 c->cfg->plan.amax);
    return b.T;
}

/* The allowed area of a robot's centre for this frame's output. */
static void make_zones(const act_config_t *cfg, const act_out_t *o, act_zones_t *z)
{
    const xb_field_params_t *f = &cfg->field;
    const double r = cfg->robot.radius;
    const double wall = (o->wall_margin >= 0 ? o->wall_margin : cfg->boundary_margin) + r;
    const double X = f->length / 2 + f->boundary - wall, Y = f->width / 2 + f->boundary - wall;
    z->x_max = o->near_field ? fmin(f->length / 2 + cfg->field_margin, X) : X;
    z->y_max = o->near_field ? fmin(f->width / 2 + cfg->field_margin, Y) : Y;
    z->defence[0] = z->defence[1] = !o->enter_defence;
    z->def_x = f->length / 2;
    z->def_half = f->defense_stretch / 2;
    z->def_radius = f->defense_radius + r + cfg->defence_margin;
    z->goal_x = f->length / 2 - r;
    z->goal_half = f->goal_width / 2 + r + 0.02;
}

/* Every robot but `self` as an obstacle: our planned robots by their plans,
 * the others as braking robots. */
static int make_obstacles(act_core_t *c, int self, act_obstacle_t *obs)
{
    const act_config_t *cfg = &c->cfg;
    int n = 0;
    for (int team = 0; team < ACT_TEAMS; team++)
        for (int id = 0; id < ACT_IDS && n < ACT_MAX_OBSTACLES - 1; id++) {
            const act_body_t *b = &c->world.robot[team][id];
            if (!b->valid || (team == c->team && id == self))
                continue;
            act_obstacle_t *o = &obs[n++];
            memset(o, 0, sizeof *o);
            o->team = (int8_t)team;
            o->id = (int8_t)id;
            o->p = (act_xy_t){b->x, b->y};
            o->v = (act_xy_t){b->vx, b->vy};
            o->radius = cfg->robot.radius;
            const act_slot_t *s = &c->slot[id];
            const int64_t age = c->world.t - s->plan_t;
            if (team == c->team && (c->ids & (1u << id)) && s->have_plan && age >= 0 && age < 200000) {
                o->kind = ACT_OBS_MOTION;
                o->motion = &s->plan.motion;
                o->motion_t0 = age * 1e-6;
                o->margin = cfg->mate_margin;
                o->grow = 0.05;
                o->grow_max = 0.03;
            } else {
                o->kind = ACT_OBS_BRAKING;
                o->decel = team == c->team ? cfg->plan.amax : cfg->opponent_decel;
                o->react = team == c->team ? 0 : cfg->opponent_react;
                if (team != c->team) {
                    o->a = (act_xy_t){b->ax, b->ay};
                    const double an = hypot(b->ax, b->ay), amax = cfg->opponent_accel;
                    if (an > amax)
                        o->a.x *= amax / an, o->a.y *= amax / an;
                }
                o->speed_margin = team == c->team ? 0 : cfg->opponent_speed_margin;
                o->margin = cfg->margin;
                o->grow = team == c->team ? 0.05 : cfg->opponent_grow;
                o->grow_max = team == c->team ? 0.03 : cfg->opponent_grow_max;
            }
        }
    return n;
}

/* Mates that move with the robot (one formation) are checked as going on
 * as now for as long as velocity_safe holds the robot's own velocity, then
 * braking as hard as it does: the formation stops together.  Braking at
 * once (the usual model) would put the mate ahead in the way of every
 * formation's motion, and the one behind would run into us. */
static void mates_along(const act_core_t *c, act_obstacle_t *obs, int n, uint16_t along)
{
    for (int j = 0; along && j < n; j++)
        if (obs[j].team == c->team && obs[j].id >= 0 && (along & (1u << obs[j].id))) {
            obs[j].kind = ACT_OBS_BRAKING;
            obs[j].react = 0.3;
            const act_slot_t *m = &c->slot[obs[j].id]; /* its own command is known better than the camera's lag */
            if (m->have_cmd && c->world.t - m->cmd_t <= 60000)
                obs[j].v = (act_xy_t){m->cmd_vx, m->cmd_vy};
            obs[j].a = (act_xy_t){0, 0};
            obs[j].decel = c->cfg.plan.amax;
            obs[j].margin = 0.04;
            obs[j].grow = obs[j].grow_max = 0;
        }
}

static void add_ball(const act_core_t *c, const act_out_t *o, act_obstacle_t *obs, int *n)
{
    const act_ball_t *b = &c->world.ball;
    if (!o->avoid_ball || !b->valid || *n >= ACT_MAX_OBSTACLES)
        return;
    act_obstacle_t *x = &obs[(*n)++];
    memset(x, 0, sizeof *x);
    x->kind = ACT_OBS_ROLLING;
    x->team = x->id = -1;
    x->p = (act_xy_t){b->x, b->y};
    x->v = (act_xy_t){b->vx, b->vy};
    x->radius = c->cfg.field.ball_radius;
    x->margin = o->ball_margin;
    x->decel = c->cfg.ball_roll_decel;
}

static void body_velocity(act_core_t *c, act_slot_t *s, xb_robot_command_t *cmd, const act_body_t *me, double vx,
                          double vy, double omega, double lookahead)
{
    if (!isfinite(vx) || !isfinite(vy) || !isfinite(omega)) {
        if (c->report)
            c->report(c->report_ctx, "internal: a non-finite velocity was computed; the robot brakes");
        vx = vy = omega = 0;
    }
    /* within what the robot and the wire can do */
    const double sp = hypot(vx, vy), vlim = c->cfg.robot.control.max_speed;
    if (sp > vlim)
        vx *= vlim / sp, vy *= vlim / sp;
    omega = fmin(fmax(omega, -2 * c->cfg.plan.wmax), 2 * c->cfg.plan.wmax);
    const int64_t t = c->world.t;
    s->have_cmd = true;
    s->cmd_vx = vx, s->cmd_vy = vy, s->cmd_omega = omega;
    s->cmd_t = t;
    /* into the robot frame at the heading the robot will have while the
     * command acts: halfway through its interval, after the loop's latency */
    const double ph = me->phi + omega * (0.5 * lookahead + c->cfg.turn_latency);
    cmd->level = XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY;
    cmd->vx = cos(ph) * vx + sin(ph) * vy;
    cmd->vy = -sin(ph) * vx + cos(ph) * vy;
    cmd->omega = omega;
}

/* A velocity an action steers with directly: held for 0.3 s then braking
 * must not run into a robot within 0.6 s; else the planner takes over
 * toward where the velocity was going. */
static bool velocity_safe(act_core_t *c, const act_body_t *me, const act_out_t *o, const act_obstacle_t *obs,
                          int n)
{
    act_motion_t m;
    const act_xy_t p0 = {me->x, me->y}, v = {o->vx, o->vy};
    const double sp = hypot(v.x, v.y), hold = 0.3;
    const act_xy_t at = {p0.x + v.x * hold, p0.y + v.y * hold};
    const double stop = sp * sp / (2 * c->cfg.plan.amax);
    const act_xy_t rest = sp > 1e-9 ? (act_xy_t){at.x + v.x / sp * stop, at.y + v.y / sp * stop} : at;
    act_motion_via(&m, p0, v, at, hold, rest, fmax(sp, 0.01), c->cfg.plan.amax);
    act_check_t r;
    act_checker_prepare(&c->checker, obs, n, &c->zones, c->cfg.robot.radius, p0, 1.0);
    act_check_motion(&c->checker, &m, 0.6, &r);
    return isinf(r.t_hit);
}

/* Near the goal: the final track element (see plan_command).  Returns true
 * when it commands the robot. */
static bool final_element(act_core_t *c, act_slot_t *s, const act_body_t *me, const act_out_t *o,
                          const act_obstacle_t *obs, int n, xb_robot_command_t *cmd)
{
    const act_config_t *cfg = &c->cfg;
    const act_xy_t g = s->plan.goal;
    const double d = hypot(g.x - me->x, g.y - me->y), e = remainder(o->gphi - me->phi, 2 * PI);
    const bool goal_moved = s->fin_latched && (hypot(g.x - s->fin_goal.x, g.y - s->fin_goal.y) > 0.01 ||
                                               fabs(remainder(o->gphi - s->fin_phi, 2 * PI)) > 0.01);
    const bool near = cfg->final_dist > 0 && d < cfg->final_dist && fabs(e) < 0.6 && hypot(me->vx, me->vy) < 0.3;
    if (!near || goal_moved) {
        s->fin_latched = false;
        if (!near)
            return false;
    }
    for (int j = 0; j < n; j++) /* nothing may stand in the last stretch */
        if (hypot(obs[j].p.x - g.x, obs[j].p.y - g.y) < cfg->robot.radius + obs[j].radius + obs[j].margin ||
            hypot(obs[j].p.x - me->x, obs[j].p.y - me->y) < cfg->robot.radius + obs[j].radius + obs[j].margin) {
            s->fin_latched = false;
            return false;
        }
    const double since = (c->world.t - s->fin_t) * 1e-6;
    const bool off = d > cfg->pos_tolerance * 0.5 || fabs(e) > cfg->angle_tolerance * 0.35;
    if (!s->fin_latched || (since > s->fin_T + 0.3 && off)) {
        xb_track_element_t el = {0};
        el.kind = XB_TRACK_ELEMENT_T_KIND_STRAIGHT;
        el.length = d;
        el.direction = remainder(atan2(g.y - me->y, g.x - me->x) - me->phi, 2 * PI);
        el.end_phi = e;
        el.speed = cfg->final_speed;
        s->fin_el = el;
        s->fin_latched = true;
        s->fin_t = c->world.t;
        s->fin_T = d / el.speed + el.speed / (0.5 * cfg->robot.control.max_accel) + fabs(e) / 2;
        s->fin_goal = g;
        s->fin_phi = o->gphi;
    }
    s->have_plan = false; /* the next plan starts from the tracked state */
    s->have_cmd = false;
    c->st.planned++;
    if (since > s->fin_T + 0.3 && !off) {
        /* arrived and settled: motors off.  The firmware's controllers fight
         * the carpet's stick-slip at rest and now and then spin a wheel up
         * (docs/actions.md "Known limits"); standing, the robot needs none. */
        cmd->level = XB_ROBOT_COMMAND_T_LEVEL_STOP;
        return true;
    }
    cmd->level = XB_ROBOT_COMMAND_T_LEVEL_TRACK;
    c->track[cmd->id] = s->fin_el;
    cmd->num_track = 1;
    cmd->track = &c->track[cmd->id];
    return true;
}

static void plan_command(act_core_t *c, int id, const act_body_t *me, const act_out_t *o, const act_obstacle_t *obs,
                         int n, xb_robot_command_t *cmd)
{
    act_slot_t *s = &c->slot[id];
    act_planner_params_t pp = c->cfg.plan;
    if (o->vmax > 0)
        pp.vmax = fmin(pp.vmax, o->vmax);
    if (o->amax > 0)
        pp.amax = fmin(pp.amax, o->amax);
    if (o->wmax > 0)
        pp.wmax = fmin(pp.wmax, o->wmax);
    /* The plan starts from the reference, not from the tracked state: the
     * last plan evaluated now (TIGERs and Thunderbots do the same).  The
     * tracked velocity lags the command by the loop's latency (camera,
     * firmware ramp), so a plan from it would start too slow and brake too
     * late.  The tracked pose closes the loop through the feedback term
     * below; a reference farther than ref_reset from the tracked pose (the
     * robot was pushed, blocked, or the plan is stale) is dropped. */
    act_state_t st = {me->x, me->y, me->phi, me->vx, me->vy, me->omega};
    const int64_t age = c->world.t - s->plan_t;
    if (s->have_plan && age >= 0 && age <= 60000 && !s->fin_latched) {
        act_xy_t p, v;
        act_motion_state(&s->plan.motion, age * 1e-6, &p, &v);
        if (hypot(p.x - me->x, p.y - me->y) < c->cfg.ref_reset && hypot(v.x - me->vx, v.y - me->vy) < c->cfg.cmd_trust)
            st.x = p.x, st.y = p.y, st.vx = v.x, st.vy = v.y;
        double ph, w;
        act_bb1_state(&s->plan.rot, age * 1e-6, &ph, &w);
        if (fabs(remainder(ph - me->phi, 2 * PI)) < 0.3) {
            st.phi = me->phi + remainder(ph - me->phi, 2 * PI);
            st.omega = w;
        }
    } else if (s->have_cmd && c->world.t - s->cmd_t <= 60000 &&
               hypot(s->cmd_vx - me->vx, s->cmd_vy - me->vy) < c->cfg.cmd_trust) {
        st.vx = s->cmd_vx, st.vy = s->cmd_vy;
    }
    /* the check covers the robot where it is, too: its disc grows by the reference's offset */
    const double off = hypot(st.x - me->x, st.y - me->y);
    act_plan(&pp, &c->checker, obs, n, &c->zones, c->cfg.robot.radius + off, &st, c->world.t * 1e-6, o->gx, o->gy,
             o->gphi, &s->mem, &s->plan);
    s->have_plan = true;
    s->plan_t = c->world.t;
    double vx = s->plan.vx + c->cfg.pos_gain * (st.x - me->x), vy = s->plan.vy + c->cfg.pos_gain * (st.y - me->y);
    const double sp = hypot(vx, vy);
    if (sp > pp.vmax) /* an axis braking from above its share (act_bangbang.h) */
        vx *= pp.vmax / sp, vy *= pp.vmax / sp;
    double w = s->plan.omega + c->cfg.angle_gain * remainder(st.phi - me->phi, 2 * PI);
    /* The last centimetres are the robot's own (§4.7.2: it is responsible
     * for reaching the target precisely): near the goal and slow, one
     * straight track element from the tracked pose to the goal, sent once,
     * driven on the robot's odometry and then held by its position control.
     * Steering the last millimetres with body velocities from outside meets
     * the camera's latency and the firmware's trouble with tiny set-points
     * (docs/actions.md "Known limits"). */
    if (final_element(c, s, me, o, obs, n, cmd))
        return;
    body_velocity(c, s, cmd, me, vx, vy, w, pp.lookahead);
    c->st.planned++;
    if (s->plan.result == ACT_PLAN_PARTIAL)
        snprintf(s->reason, sizeof s->reason, "no free way to the target: to a free point nearer it");
    else if (s->plan.result == ACT_PLAN_BEST_EFFORT || s->plan.result == ACT_PLAN_BRAKE)
        snprintf(s->reason, sizeof s->reason, "%s: no collision-free motion (first contact in %.2f s)",
                 s->plan.result == ACT_PLAN_BRAKE ? "braking" : "best effort", s->plan.check.t_hit);
}

/* Catalogue mode (act_catalogue.h): keep the element in force until it is
 * done, the goal moved, or something entered its remaining path. */
static void catalogue_command(act_core_t *c, int id, const act_body_t *me, const act_out_t *o,
                              const act_obstacle_t *obs, int n, xb_robot_command_t *cmd)
{
    act_slot_t *s = &c->slot[id];
    const act_catalogue_params_t *cp = &c->cfg.cat;
    bool replan = !s->cat_latched;
    if (s->cat_latched) {
        const double el = (c->world.t - s->cat_t) * 1e-6;
        const act_xy_t end = act_catalogue_point(&s->cat_el, s->cat_start.x, s->cat_start.y, s->cat_start_phi, 1);
        const bool at_end = hypot(end.x - me->x, end.y - me->y) < 0.04;
        replan = hypot(o->gx - s->cat_goal.x, o->gy - s->cat_goal.y) > cp->replan_dist || el > s->cat_T + 0.3 ||
                 (at_end && hypot(o->gx - end.x, o->gy - end.y) > 0.02);
        for (int i = 1; !replan && i <= 12; i++) { /* something in the rest of the way? */
            const double u = fmin(el / fmax(s->cat_T, 1e-3) + i / 12.0, 1.0);
            const act_xy_t p =
                act_catalogue_point(&s->cat_el, s->cat_start.x, s->cat_start.y, s->cat_start_phi, u);
            for (int j = 0; j < n; j++) {
                /* the clearance the element was chosen with (act_catalogue.c), also for
                 * robots the tracker confirmed only after the choice */
                const double r = c->cfg.robot.radius + obs[j].radius + obs[j].margin + 0.5 * cp->margin;
                if (hypot(p.x - obs[j].p.x, p.y - obs[j].p.y) < r &&
                    hypot(me->x - obs[j].p.x, me->y - obs[j].p.y) > r)
                    replan = true;
            }
        }
    }
    if (replan) {
        act_cat_plan_t cat;
        act_catalogue_plan(cp, c->cfg.robot.control.max_accel, obs, n, &c->zones, c->cfg.robot.radius, me->x, me->y,
                           me->phi, o->gx, o->gy, o->gphi, &cat);
        if (cat.result == ACT_CAT_STRAIGHT || cat.result == ACT_CAT_AVOID) {
            s->cat_latched = true;
            s->cat_el = cat.el;
            s->cat_t = c->world.t;
            s->cat_T = cat.T;
            s->cat_start = (act_xy_t){me->x, me->y};
            s->cat_start_phi = me->phi;
            s->cat_goal = (act_xy_t){o->gx, o->gy};
        } else if (cat.result == ACT_CAT_BLOCKED) {
            s->cat_latched = false;
            snprintf(s->reason, sizeof s->reason, "catalogue: every arc to the target is blocked");
        }
        /* ARRIVED: the element in force (if any) holds the end set-point */
    }
    s->have_cmd = false;
    if (!s->cat_latched) {
        body_velocity(c, s, cmd, me, 0, 0, 0, 0);
        return;
    }
    cmd->level = XB_ROBOT_COMMAND_T_LEVEL_TRACK;
    c->track[id] = s->cat_el;
    cmd->num_track = 1;
    cmd->track = &c->track[id];
}

static void to_command(act_core_t *c, int id, const act_body_t *me, act_out_t *o, act_obstacle_t *obs, int n,
                       xb_robot_command_t *cmd)
{
    act_slot_t *s = &c->slot[id];
    memset(cmd, 0, sizeof *cmd);
    cmd->id = (int8_t)id;
    cmd->kick_mode = o->kick_mode;
    cmd->kick_speed = o->kick_speed;
    cmd->dribbler = o->dribbler;
    cmd->stop_on_ball = o->stop_on_ball;
    if (o->mode != ACT_OUT_PLAN) { /* a catalogue element or a plan lives only while the action plans */
        s->cat_latched = false;
        s->fin_latched = false;
        s->have_plan = false;
    }
    switch (o->mode) {
    case ACT_OUT_PLAN:
        if (c->cfg.planner == ACT_PLANNER_CATALOGUE)
            catalogue_command(c, id, me, o, obs, n, cmd);
        else
            plan_command(c, id, me, o, obs, n, cmd);
        break;
    case ACT_OUT_VELOCITY:
        if (velocity_safe(c, me, o, obs, n)) {
            body_velocity(c, s, cmd, me, o->vx, o->vy, o->omega, c->cfg.plan.lookahead);
        } else {
            act_out_t around = *o;
            around.gx = me->x + o->vx;
            around.gy = me->y + o->vy;
            plan_command(c, id, me, &around, obs, n, cmd);
            snprintf(s->reason, sizeof s->reason, "a robot in the way: planning around it");
        }
        break;
    case ACT_OUT_TRACK:
        s->have_cmd = false;
        cmd->level = XB_ROBOT_COMMAND_T_LEVEL_TRACK;
        c->track[id] = o->track;
        cmd->num_track = 1;
        cmd->track = &c->track[id];
        break;
    default:
        body_velocity(c, s, cmd, me, 0, 0, 0, 0);
    }
}

/* The pose measured in this frame (predicted to OBJECTS.predict_utime, as
 * control does) lets the firmware correct its odometry, on which it drives
 * its track elements and the heading of body velocities (docs/firmware.md). */
static void attach_pose(const act_core_t *c, const act_body_t *me, xb_robot_command_t *cmd)
{
    if (!c->cfg.pose_fix || !me->measured)
        return;
    cmd->pose_valid = true;
    cmd->pose_x = me->x, cmd->pose_y = me->y, cmd->pose_phi = me->phi;
    cmd->pose_utime = c->world.t;
}

static void apply_flags(const act_core_t *c, const act_action_t *a, act_out_t *o)
{
    const unsigned f = act_flags(a);
    if (f & ACT_FLAG_BALL_OBSTACLE && !o->avoid_ball) {
        o->avoid_ball = true;
        o->ball_margin = c->cfg.ball_margin;
    }
    if (f & ACT_FLAG_BALL_FAR) {
        o->avoid_ball = true;
        o->ball_margin = fmax(o->ball_margin, c->cfg.ball_far_margin - c->cfg.robot.radius - c->cfg.field.ball_radius);
    }
    if (f & ACT_FLAG_DEFENCE)
        o->enter_defence = true;
    if (f & ACT_FLAG_SLOW) {
        o->vmax = o->vmax > 0 ? fmin(o->vmax, c->cfg.stop_speed) : c->cfg.stop_speed;
        const double sp = hypot(o->vx, o->vy);
        if (sp > c->cfg.stop_speed)
            o->vx *= c->cfg.stop_speed / sp, o->vy *= c->cfg.stop_speed / sp;
    }
    if (f & ACT_FLAG_NO_KICK)
        o->kick_mode = XB_ROBOT_COMMAND_T_KICK_OFF;
}

static void state_of(act_core_t *c, int id, const act_body_t *me, int k)
{
    const act_slot_t *s = &c->slot[id];
    xb_robot_action_state_t *st = &c->state[k];
    memset(st, 0, sizeof *st);
    st->id = (int8_t)id;
    snprintf(c->state_phase[k], sizeof c->state_phase[k], "%s", s->running ? s->phase_name : "idle");
    snprintf(c->state_reason[k], sizeof c->state_reason[k], "%s", me->valid ? s->reason : "not in OBJECTS");
    st->phase_name = c->state_phase[k];
    st->reason = c->state_reason[k];
    if (!s->running) {
        st->action = -1;
        st->status = XB_ROBOT_ACTION_STATE_T_STATUS_IDLE;
        st->target_x = me->x, st->target_y = me->y, st->target_phi = me->phi;
        return;
    }
    st->action = s->a.code;
    st->phase = (int8_t)s->phase;
    st->status = (int8_t)s->status;
    st->target_x = s->target_x;
    st->target_y = s->target_y;
    st->target_phi = s->target_phi;
    st->error = hypot(s->target_x - me->x, s->target_y - me->y);
}

static int planned_paths(act_core_t *c, int id, int k)
{
    const act_slot_t *s = &c->slot[id];
    xb_path_t *p = &c->path[k];
    memset(p, 0, sizeof *p);
    p->kind = XB_PATH_T_KIND_PLANNED;
    p->object = XB_PATH_T_OBJECT_ROBOT;
    p->team = (int8_t)c->team;
    p->id = (int8_t)id;
    p->x = c->path_x[k];
    p->y = c->path_y[k];
    p->t = c->path_t[k];
    double t[ACT_PLAN_POINTS];
    int n = 0;
    if (s->have_plan) {
        n = act_plan_points(&s->plan, fmax(s->plan.motion.T / (ACT_PLAN_POINTS - 1), 0.02), ACT_PLAN_POINTS,
                            p->x, p->y, t);
    } else if (s->cat_latched) {
        for (; n < 13; n++) {
            const act_xy_t q =
                act_catalogue_point(&s->cat_el, s->cat_start.x, s->cat_start.y, s->cat_start_phi, n / 12.0);
            p->x[n] = q.x, p->y[n] = q.y, t[n] = s->cat_T * n / 12.0;
        }
    }
    for (int i = 0; i < n; i++)
        p->t[i] = c->world.t + (int64_t)llround(t[i] * 1e6);
    p->num_points = n;
    return n > 0;
}

void act_core_on_objects(act_core_t *c, const xb_objects_t *m, int64_t now, act_output_t *out)
{
    char why[160] = "";
    const int bad = act_world_from_objects(&c->world, m, why, sizeof why);
    if (bad) {
        c->st.bad_objects += bad;
        if (c->report)
            c->report(c->report_ctx, why);
    }
    c->st.frames++;
    if (c->formations)
        fm_set_frame(c->formations, c);
    int nc = 0, ns = 0, np = 0;
    for (int id = 0; id < ACT_IDS; id++) {
        if (!(c->ids & (1u << id)))
            continue;
        act_slot_t *s = &c->slot[id];
        const act_body_t *me = &c->world.robot[c->team][id];
        if (!me->valid) {
            s->have_plan = false;
            if (s->running)
                state_of(c, id, me, ns++);
            continue;
        }
        if (!s->running) {
            state_of(c, id, me, ns++);
            continue;
        }
        if (s->t_start == 0) {
            s->t_start = s->t_phase = c->world.t;
            s->start_phi = me->phi;
            s->kick_seen = c->world.ball.kick_utime;
        }
        act_obstacle_t *obs = c->obs;
        int n = make_obstacles(c, id, obs);
        act_out_t o = {0};
        o.mode = ACT_OUT_BRAKE;
        o.wall_margin = -1;
        o.near_field = true;
        o.kick_mode = XB_ROBOT_COMMAND_T_KICK_OFF;
        o.dribbler = XB_ROBOT_COMMAND_T_DRIBBLER_OFF;
        act_zones_t zones;
        make_zones(&c->cfg, &o, &zones);
        const act_ctx_t ctx = {&c->cfg, &c->world, c, c->team, id, me, obs, n, &zones};
        run[s->a.code](&ctx, s, &o);
        mates_along(c, obs, n, o.mates_along);
        apply_flags(c, &s->a, &o);
        make_zones(&c->cfg, &o, &c->zones);
        add_ball(c, &o, obs, &n);
        s->out = o;
        if (o.mode == ACT_OUT_PLAN || o.mode == ACT_OUT_VELOCITY) {
            s->target_x = o.gx, s->target_y = o.gy, s->target_phi = o.gphi;
        } else if (o.mode == ACT_OUT_TRACK) {
            const act_xy_t e = act_catalogue_point(&o.track, me->x, me->y, me->phi, 1);
            s->target_x = e.x, s->target_y = e.y, s->target_phi = me->phi + o.track.end_phi;
        } else {
            s->target_x = me->x, s->target_y = me->y, s->target_phi = me->phi;
        }
        to_command(c, id, me, &o, obs, n, &c->cmd[nc]);
        attach_pose(c, me, &c->cmd[nc++]);
        if (o.mode == ACT_OUT_PLAN && c->cfg.planner == ACT_PLANNER_BANGBANG)
            s->target_x = s->plan.goal.x, s->target_y = s->plan.goal.y;
        state_of(c, id, me, ns++);
    }
    out->cmd = (xb_robot_cmd_t){.utime = now, .seq = c->seq_cmd++, .team = (int8_t)c->team, .source = c->source,
                                .frame_utime = m->frame_utime, .num_commands = nc, .commands = c->cmd};
    out->state = (xb_action_state_t){.utime = now, .seq = c->seq_state++, .team = (int8_t)c->team,
                                     .frame_utime = m->frame_utime, .num_robots = ns, .robots = c->state};
    c->st.commands_out += nc;
    out->paths_due = c->st.frames % c->cfg.paths_every == 0;
    if (out->paths_due) {
        for (int id = 0; id < ACT_IDS; id++)
            if ((c->ids & (1u << id)) && c->slot[id].running && c->world.robot[c->team][id].valid)
                np += planned_paths(c, id, np);
        out->paths = (xb_paths_t){.utime = now, .seq = c->seq_paths++, .num_paths = np, .paths = c->path};
    }
}
