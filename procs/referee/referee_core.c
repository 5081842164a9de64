/* The referee's game flow: clocks, stages, the command sequence of restarts
 * (STOP -> placement -> PREPARE -> NORMAL_START -> in play) and the world
 * snapshot of each frame.  The rules themselves are in referee_rules.c. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "referee.h"
#include "xb_field.h"
#include "xb_sane.h"

#define US 1000000.0

const char *ref_team_name(int team) { return team == 0 ? "yellow" : team == 1 ? "blue" : "none"; }

int ref_side_of(const referee_t *r, int team)
{
    int blue_side = r->cfg.blue_on_positive ? 1 : -1;
    return team == 1 ? blue_side : -blue_side;
}

/* Team of a team-specific command (PREPARE_KICKOFF_YELLOW = 4 ... pairs yellow, blue). */
static int command_team(int command) { return command >= 4 ? (command & 1) : -1; }
static bool is_free_kick(int c)
{
    return c >= XB_REFEREE_T_COMMAND_DIRECT_FREE_YELLOW && c <= XB_REFEREE_T_COMMAND_INDIRECT_FREE_BLUE;
}
static bool is_prepare(int c)
{
    return c >= XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_YELLOW && c <= XB_REFEREE_T_COMMAND_PREPARE_PENALTY_BLUE;
}
static double secs_since(const referee_t *r, int64_t t) { return (r->now - t) / US; }

void referee_init(referee_t *r, const referee_config_t *cfg)
{
    memset(r, 0, sizeof *r);
    r->cfg = *cfg;
    r->stage = XB_REFEREE_T_STAGE_NORMAL_FIRST_HALF_PRE;
    r->stage_left_us = (int64_t)(cfg->half_s * US);
    r->command = XB_REFEREE_T_COMMAND_HALT;
    r->next_command = -1;
    r->event_team = r->event_robot = -1;
    r->action_left_us = -1;
    r->touch_team = r->touch_id = -1;
    r->placing_team = -1;
    r->resume_command = -1;
    r->restart_kind = -1;
    snprintf(r->reason, sizeof r->reason, "match not started");
    r->changed = true;
}

void ref_command(referee_t *r, int command, int next, int event, int team, int robot, const char *fmt, ...)
{
    int prev = r->command;
    r->command = command;
    r->next_command = next;
    r->counter++;
    r->command_utime = r->phase_utime = r->grace_utime = r->now;
    r->cmd_bx = r->bx, r->cmd_by = r->by;
    r->event = event, r->event_team = team, r->event_robot = robot;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->reason, sizeof r->reason, fmt, ap);
    va_end(ap);
    r->fouled[0] = r->fouled[1] = 0;
    r->in_play = command == XB_REFEREE_T_COMMAND_FORCE_START;
    r->progress_utime = r->now, r->progress_x = r->bx, r->progress_y = r->by;
    r->last_place_request = 0;
    r->placing_team = command >= XB_REFEREE_T_COMMAND_BALL_PLACEMENT_YELLOW ? command_team(command) : -1;
    if (command != XB_REFEREE_T_COMMAND_STOP && r->placing_team < 0)
        r->placement_failed = false; /* the restart went on */
    if (command == XB_REFEREE_T_COMMAND_NORMAL_START)
        r->restart_kind = is_prepare(prev) ? prev : -1;
    else if (is_free_kick(command))
        r->restart_kind = command;
    if (command == XB_REFEREE_T_COMMAND_NORMAL_START && r->restart_kind < 0)
        r->in_play = true; /* a NORMAL_START without PREPARE: nothing to take */
    if (command == XB_REFEREE_T_COMMAND_NORMAL_START || is_free_kick(command))
        r->action_left_us = (int64_t)(r->cfg.restart_time_s * US);
    else if (r->placing_team >= 0)
        r->action_left_us = (int64_t)(r->cfg.placement_time_s * US);
    else
        r->action_left_us = -1;
    /* the half begins with its kick-off (or a person's start) */
    if ((command == XB_REFEREE_T_COMMAND_NORMAL_START || command == XB_REFEREE_T_COMMAND_FORCE_START) &&
        (r->stage == XB_REFEREE_T_STAGE_NORMAL_FIRST_HALF_PRE || r->stage == XB_REFEREE_T_STAGE_NORMAL_SECOND_HALF_PRE)) {
        r->stage++;
        r->stage_left_us = (int64_t)(r->cfg.half_s * US);
    }
    r->changed = true;
}

void ref_foul_restart(referee_t *r, int event, int fault_team, int robot, int next, double x, double y,
                      const char *fmt, ...)
{
    if (fault_team == 0 || fault_team == 1)
        r->fouls[fault_team]++;
    xb_field_restart_spot(&r->cfg.field, r->cfg.line_margin, r->cfg.area_margin, &x, &y);
    r->designated_valid = true, r->dx = x, r->dy = y;
    char why[160];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, sizeof why, fmt, ap);
    va_end(ap);
    ref_command(r, XB_REFEREE_T_COMMAND_STOP, next, event, fault_team, robot, "%s", why);
}

/* ---- the world of one frame ---- */

static void check_object_contacts(referee_t *r)
{
    const referee_config_t *c = &r->cfg;
    double reach = 2 * c->robot_radius + 0.01;
    uint32_t now_pairs[REF_MAX_ROBOTS] = {0};
    for (int i = 0; i < r->num_robots; i++) {
        const ref_robot_t *a = &r->robots[i];
        if (a->team != 0)
            continue;
        for (int j = 0; j < r->num_robots; j++) {
            const ref_robot_t *b = &r->robots[j];
            if (b->team != 1 || hypot(a->x - b->x, a->y - b->y) > reach)
                continue;
            now_pairs[a->id] |= 1u << b->id;
            if (r->contact_pairs[a->id] & (1u << b->id))
                continue; /* the contact began earlier */
            /* approach speed along the line of centres, from the velocities before the touch */
            const ref_robot_t *pa = a, *pb = b;
            for (int k = 0; k < r->num_prev; k++) {
                if (r->prev[k].team == a->team && r->prev[k].id == a->id)
                    pa = &r->prev[k];
                if (r->prev[k].team == b->team && r->prev[k].id == b->id)
                    pb = &r->prev[k];
            }
            double nx = b->x - a->x, ny = b->y - a->y, n = hypot(nx, ny);
            if (n < 1e-6)
                continue;
            nx /= n, ny /= n;
            double rel = (pa->vx - pb->vx) * nx + (pa->vy - pb->vy) * ny;
            referee_contact(r, a->team, a->id, b->team, b->id, rel, (a->x + b->x) / 2, (a->y + b->y) / 2);
        }
    }
    memcpy(r->contact_pairs, now_pairs, sizeof now_pairs);
}

/* Copies robots and ball (finite, known teams and ids only); returns entries dropped. */
static int take_world(referee_t *r, const xb_objects_t *o)
{
    int dropped = 0;
    memcpy(r->prev, r->robots, sizeof r->robots);
    r->num_prev = r->num_robots;
    r->num_robots = 0;
    for (int i = 0; i < o->num_robots && r->num_robots < 2 * REF_MAX_ROBOTS; i++) {
        const xb_robot_state_t *s = &o->robots[i];
        /* finite is not enough: a robot at x = 1e300 is no foul to call (xb_sane.h) */
        if ((s->team != 0 && s->team != 1) || s->id < 0 || s->id >= REF_MAX_ROBOTS || !xb_sane_robot_state(s, NULL, 0)) {
            dropped++;
            continue;
        }
        if (s->track_state == XB_ROBOT_STATE_T_TRACK_INVISIBLE)
            continue;
        r->robots[r->num_robots++] = (ref_robot_t){s->team, s->id, s->x, s->y, s->vx, s->vy};
    }
    const xb_ball_state_t *b = &o->ball;
    bool ok = b->valid && xb_sane_ball_state(b, NULL, 0);
    if (b->valid && !ok)
        dropped++;
    r->ball_valid = ok;
    if (ok)
        r->bx = b->x, r->by = b->y, r->bvx = b->vx, r->bvy = b->vy;
    /* touches: a robot at the ball, or the kicker the tracker names */
    const referee_config_t *c = &r->cfg;
    r->touching[0] = r->touching[1] = 0;
    double best = 1e9;
    for (int i = 0; ok && i < r->num_robots; i++) {
        const ref_robot_t *q = &r->robots[i];
        double d = hypot(q->x - r->bx, q->y - r->by);
        if (d <= c->robot_radius + c->field.ball_radius + 0.02) {
            r->touching[q->team] |= 1u << q->id;
            if (d < best)
                best = d, r->touch_team = q->team, r->touch_id = q->id, r->touch_x = r->bx, r->touch_y = r->by;
        }
    }
    if (ok && b->kicked && (b->last_touch_team == 0 || b->last_touch_team == 1) && b->last_touch_id >= 0 &&
        b->last_touch_id < REF_MAX_ROBOTS) {
        r->touch_team = b->last_touch_team, r->touch_id = b->last_touch_id;
        r->touching[r->touch_team] |= 1u << r->touch_id;
    }
    r->kick_speed_now = 0;
    if (ok && b->kick_utime > r->last_kick_utime && isfinite(b->kick_speed)) {
        r->last_kick_utime = b->kick_utime;
        r->kicks_counted++;
        r->kick_speed_now = b->kick_speed;
    }
    if (c->contacts_from_objects)
        check_object_contacts(r);
    return dropped;
}

/* ---- clocks and stages ---- */

static void advance_clocks(referee_t *r, int64_t dt)
{
    if (r->command == XB_REFEREE_T_COMMAND_HALT)
        return;
    bool half = r->stage == XB_REFEREE_T_STAGE_NORMAL_FIRST_HALF || r->stage == XB_REFEREE_T_STAGE_NORMAL_SECOND_HALF;
    if (half)
        r->match_us += dt;
    if (half || r->stage == XB_REFEREE_T_STAGE_NORMAL_HALF_TIME)
        r->stage_left_us -= dt;
    if (r->action_left_us >= 0)
        r->action_left_us = r->action_left_us > dt ? r->action_left_us - dt : 0;
}

static int kickoff_command(int team) { return XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_YELLOW + team; }

static void stage_transitions(referee_t *r)
{
    if (r->stage == XB_REFEREE_T_STAGE_NORMAL_FIRST_HALF && r->stage_left_us <= 0) {
        r->stage = XB_REFEREE_T_STAGE_NORMAL_HALF_TIME;
        r->stage_left_us = (int64_t)(r->cfg.break_s * US);
        r->designated_valid = false;
        ref_command(r, XB_REFEREE_T_COMMAND_STOP, -1, XB_REFEREE_T_EVENT_HALF_END, -1, -1, "first half over");
    } else if (r->stage == XB_REFEREE_T_STAGE_NORMAL_HALF_TIME && r->stage_left_us <= 0) {
        r->stage = XB_REFEREE_T_STAGE_NORMAL_SECOND_HALF_PRE;
        r->stage_left_us = (int64_t)(r->cfg.half_s * US);
        r->designated_valid = true, r->dx = 0, r->dy = 0;
        int team = 1 - r->cfg.first_kickoff;
        ref_command(r, XB_REFEREE_T_COMMAND_STOP, kickoff_command(team), XB_REFEREE_T_EVENT_HALF_END, team, -1,
                    "second half: kick-off %s", ref_team_name(team));
    } else if (r->stage == XB_REFEREE_T_STAGE_NORMAL_SECOND_HALF && r->stage_left_us <= 0) {
        r->stage = XB_REFEREE_T_STAGE_POST_GAME;
        r->stage_left_us = 0;
        r->designated_valid = false;
        ref_command(r, XB_REFEREE_T_COMMAND_HALT, -1, XB_REFEREE_T_EVENT_HALF_END, -1, -1,
                    "match over %d:%d", r->score[0], r->score[1]);
    }
}

/* ---- readiness for the next command ---- */

static bool robots_clear_of(const referee_t *r, double x, double y, double dist, int except_team)
{
    for (int i = 0; i < r->num_robots; i++)
        if (r->robots[i].team != except_team && hypot(r->robots[i].x - x, r->robots[i].y - y) < dist - 0.05)
            return false;
    return true;
}

static bool ball_placed(const referee_t *r)
{
    return !r->designated_valid ||
           (r->ball_valid && hypot(r->bx - r->dx, r->by - r->dy) <= r->cfg.placement_tol &&
            hypot(r->bvx, r->bvy) < 0.1);
}

static bool kickoff_ready(const referee_t *r, int team)
{
    for (int i = 0; i < r->num_robots; i++) {
        const ref_robot_t *q = &r->robots[i];
        if (q->x * ref_side_of(r, q->team) < -r->cfg.robot_radius)
            return false; /* in the other half */
        if (q->team != team && hypot(q->x, q->y) < r->cfg.field.center_circle_radius)
            return false;
    }
    return true;
}

/* Penalty: everyone but one kicker and the keeper 0.4 m behind the ball. */
static bool penalty_ready(const referee_t *r, int team)
{
    int side = -ref_side_of(r, team); /* the goal attacked */
    int near = 0;
    for (int i = 0; i < r->num_robots; i++) {
        const ref_robot_t *q = &r->robots[i];
        if (q->team != team && q->id == r->cfg.keeper[q->team])
            continue;
        if ((r->dx - q->x) * side < 0.4)
            near++;
    }
    return near <= 1;
}

static void request_placement(referee_t *r)
{
    if (r->last_place_request && secs_since(r, r->last_place_request) < 1.0)
        return;
    r->place_ball = true, r->place_x = r->dx, r->place_y = r->dy;
    r->last_place_request = r->grace_utime = r->now;
}

static void run_stop(referee_t *r)
{
    ref_rules_stop(r);
    double t = secs_since(r, r->phase_utime);
    if (!ball_placed(r)) {
        int team = command_team(r->next_command);
        /* the team places the ball: by configuration for free kicks, or when the
         * simulator did not place it within stop_max (a simulator without
         * SIM_CONTROL, a real field); after a failed team placement the restart
         * goes on where the ball is */
        bool by_team = r->cfg.placement_by_team && is_free_kick(r->next_command);
        if (team >= 0 && !r->placement_failed && (by_team || t >= r->cfg.stop_max_s)) {
            ref_command(r, XB_REFEREE_T_COMMAND_BALL_PLACEMENT_YELLOW + team, r->next_command,
                        XB_REFEREE_T_EVENT_NONE, team, -1, "ball placement %s to (%.2f, %.2f)",
                        ref_team_name(team), r->dx, r->dy);
            return;
        }
        if (!(r->placement_failed && t >= r->cfg.stop_max_s)) {
            request_placement(r);
            return;
        }
    }
    if (r->next_command < 0)
        return; /* a person's STOP: wait for the person */
    bool clear = robots_clear_of(r, r->bx, r->by, r->cfg.stop_distance, -1);
    if (t >= r->cfg.stop_max_s || (t >= r->cfg.stop_min_s && clear)) {
        int next = r->next_command, team = command_team(next);
        ref_command(r, next, -1, XB_REFEREE_T_EVENT_NONE, team, -1, "%s%s", clear ? "" : "(robots not clear) ",
                    is_prepare(next) ? (next >= XB_REFEREE_T_COMMAND_PREPARE_PENALTY_YELLOW ? "prepare penalty"
                                                                                            : "prepare kick-off")
                                     : next == XB_REFEREE_T_COMMAND_FORCE_START ? "force start" : "free kick");
    }
}

static void run_placement(referee_t *r)
{
    ref_rules_stop(r);
    int team = r->placing_team;
    bool placed = r->ball_valid && hypot(r->bx - r->dx, r->by - r->dy) <= r->cfg.placement_tol &&
                  hypot(r->bvx, r->bvy) < 0.1;
    for (int i = 0; placed && i < r->num_robots; i++)
        if (r->robots[i].team == team &&
            hypot(r->robots[i].x - r->bx, r->robots[i].y - r->by) < r->cfg.robot_radius + 0.05)
            placed = false; /* the placer must let go */
    if (placed) {
        ref_command(r, XB_REFEREE_T_COMMAND_STOP, r->next_command, XB_REFEREE_T_EVENT_PLACEMENT_DONE, team, -1,
                    "ball placed by %s", ref_team_name(team));
    } else if (secs_since(r, r->phase_utime) >= r->cfg.placement_time_s) {
        r->fouls[team]++;
        r->placement_failed = true;
        ref_command(r, XB_REFEREE_T_COMMAND_STOP, r->next_command, XB_REFEREE_T_EVENT_RESTART_TIMEOUT, team, -1,
                    "%s failed to place the ball in %.0f s", ref_team_name(team), r->cfg.placement_time_s);
        request_placement(r);
    }
}

static void run_prepare(referee_t *r)
{
    ref_rules_stop(r);
    int team = command_team(r->command);
    bool penalty = r->command >= XB_REFEREE_T_COMMAND_PREPARE_PENALTY_YELLOW;
    double t = secs_since(r, r->phase_utime);
    bool ready = penalty ? penalty_ready(r, team) : kickoff_ready(r, team);
    if (t >= r->cfg.prepare_max_s || (t >= r->cfg.prepare_min_s && ready))
        ref_command(r, XB_REFEREE_T_COMMAND_NORMAL_START, -1, XB_REFEREE_T_EVENT_NONE, team, -1, "%s%s %s",
                    ready ? "" : "(not ready) ", penalty ? "penalty" : "kick-off", ref_team_name(team));
}

static void run_restart(referee_t *r)
{
    if (r->ball_valid && hypot(r->bx - r->cmd_bx, r->by - r->cmd_by) > 0.05) {
        r->in_play = true;
        r->action_left_us = -1;
        r->progress_utime = r->now, r->progress_x = r->bx, r->progress_y = r->by;
        r->changed = true;
        return;
    }
    if (is_free_kick(r->command))
        ref_rules_stop(r); /* the defenders keep their distance */
    if (secs_since(r, r->phase_utime) >= r->cfg.restart_time_s)
        ref_command(r, XB_REFEREE_T_COMMAND_FORCE_START, -1, XB_REFEREE_T_EVENT_RESTART_TIMEOUT,
                    command_team(r->restart_kind), -1, "restart not taken in %.0f s", r->cfg.restart_time_s);
}

int referee_frame(referee_t *r, const xb_objects_t *o)
{
    int64_t t = o->frame_utime > 0 ? o->frame_utime : o->utime;
    if (!r->started) {
        r->started = true;
        r->now = r->phase_utime = r->grace_utime = r->command_utime = t;
    }
    if (t < r->now)
        return 0; /* an older frame: the rules have moved on */
    int64_t dt = t - r->now;
    if (dt > 500000)
        dt = 500000; /* a stalled input does not jump the match clock */
    r->now = t;
    int dropped = take_world(r, o);
    advance_clocks(r, dt);
    stage_transitions(r);
    switch (r->command) {
    case XB_REFEREE_T_COMMAND_HALT:
        ref_rules_stop(r);
        if (r->stage == XB_REFEREE_T_STAGE_NORMAL_FIRST_HALF_PRE && r->resume_command < 0 &&
            secs_since(r, r->phase_utime) >= r->cfg.start_delay_s) {
            r->designated_valid = true, r->dx = 0, r->dy = 0;
            ref_command(r, XB_REFEREE_T_COMMAND_STOP, kickoff_command(r->cfg.first_kickoff),
                        XB_REFEREE_T_EVENT_NONE, r->cfg.first_kickoff, -1, "match start: kick-off %s",
                        ref_team_name(r->cfg.first_kickoff));
        }
        break;
    case XB_REFEREE_T_COMMAND_STOP:
        if (r->stage != XB_REFEREE_T_STAGE_NORMAL_HALF_TIME)
            run_stop(r);
        else
            ref_rules_stop(r);
        break;
    case XB_REFEREE_T_COMMAND_BALL_PLACEMENT_YELLOW:
    case XB_REFEREE_T_COMMAND_BALL_PLACEMENT_BLUE:
        run_placement(r);
        break;
    case XB_REFEREE_T_COMMAND_TIMEOUT_YELLOW:
    case XB_REFEREE_T_COMMAND_TIMEOUT_BLUE:
        break;
    default:
        if (is_prepare(r->command))
            run_prepare(r);
        else if (!r->in_play)
            run_restart(r);
        if (r->in_play)
            ref_rules_in_play(r);
        break;
    }
    return dropped;
}

void referee_message(const referee_t *r, xb_referee_t *m, xb_referee_team_t teams[2])
{
    memset(m, 0, sizeof *m);
    for (int k = 0; k < 2; k++) {
        teams[k] = (xb_referee_team_t){.name = (char *)r->cfg.team_name[k], .score = r->score[k],
                                       .goalkeeper = r->cfg.keeper[k], .foul_counter = r->fouls[k],
                                       .max_allowed_bots = r->cfg.max_bots};
    }
    m->stage = (int8_t)r->stage;
    m->stage_time_left = r->stage_left_us;
    m->command = (int8_t)r->command;
    m->command_counter = r->counter;
    m->command_utime = r->command_utime;
    m->yellow = teams[0];
    m->blue = teams[1];
    m->designated_valid = r->designated_valid;
    m->designated_x = r->dx;
    m->designated_y = r->dy;
    m->blue_on_positive_half = r->cfg.blue_on_positive;
    m->next_command = (int8_t)r->next_command;
    m->event = (int16_t)r->event;
    m->event_team = (int8_t)r->event_team;
    m->event_robot = (int8_t)r->event_robot;
    m->reason = (char *)r->reason;
    m->action_time_left = r->action_left_us;
    m->match_ms = (int32_t)(r->match_us / 1000);
}
