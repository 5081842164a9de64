/* The rules the referee enforces: in play (goal, ball out, ball speed, crash,
 * defence areas, no progress) and outside play (STOP distance and speed,
 * motion in HALT, distance of the defenders at a free kick). */
#include <math.h>
#include <stdio.h>

#include "referee.h"
#include "xb_field.h"

#define US 1000000.0

static int team_defending(const referee_t *r, int side) { return ref_side_of(r, 1) == side ? 1 : 0; }
static int free_kick(int team) { return XB_REFEREE_T_COMMAND_DIRECT_FREE_YELLOW + team; }

static const ref_robot_t *find_robot(const referee_t *r, int team, int id)
{
    for (int i = 0; i < r->num_robots; i++)
        if (r->robots[i].team == team && r->robots[i].id == id)
            return &r->robots[i];
    return NULL;
}

void referee_contact(referee_t *r, int team_a, int id_a, int team_b, int id_b, double rel_speed, double x, double y)
{
    const referee_config_t *c = &r->cfg;
    if (team_a == team_b || !isfinite(rel_speed) || fabs(rel_speed) <= c->crash_speed || !isfinite(x) || !isfinite(y))
        return;
    const ref_robot_t *a = find_robot(r, team_a, id_a), *b = find_robot(r, team_b, id_b);
    if (!a || !b)
        return;
    /* each robot's speed toward the other: the faster one caused the crash */
    double nx = b->x - a->x, ny = b->y - a->y, n = hypot(nx, ny);
    if (n < 1e-6)
        return;
    nx /= n, ny /= n;
    double va = a->vx * nx + a->vy * ny, vb = -(b->vx * nx + b->vy * ny);
    if (fabs(va - vb) < c->crash_fault_diff) {
        r->fouls[0]++, r->fouls[1]++;
        r->event = XB_REFEREE_T_EVENT_BOT_CRASH, r->event_team = -1, r->event_robot = -1;
        snprintf(r->reason, sizeof r->reason, "crash drawn: yellow and blue at %.2f m/s", fabs(rel_speed));
        r->changed = true;
        return;
    }
    const ref_robot_t *f = va > vb ? a : b;
    if (!r->in_play) {
        r->fouls[f->team]++;
        r->event = XB_REFEREE_T_EVENT_BOT_CRASH, r->event_team = f->team, r->event_robot = f->id;
        snprintf(r->reason, sizeof r->reason, "%s %d crashed at %.2f m/s", ref_team_name(f->team), f->id,
                 fabs(rel_speed));
        r->changed = true;
        return;
    }
    ref_foul_restart(r, XB_REFEREE_T_EVENT_BOT_CRASH, f->team, f->id, free_kick(1 - f->team), x, y,
                     "%s %d crashed into %s %d at %.2f m/s", ref_team_name(f->team), f->id,
                     ref_team_name(1 - f->team), f == a ? b->id : a->id, fabs(rel_speed));
}

static bool check_goal_and_out(referee_t *r)
{
    const xb_field_params_t *f = &r->cfg.field;
    double hl = f->length / 2, hw = f->width / 2, br = f->ball_radius, m = r->cfg.line_margin;
    double sy = r->by >= 0 ? 1 : -1;
    if (fabs(r->bx) > hl + br) {
        int side = r->bx > 0 ? 1 : -1, defender = team_defending(r, side), attacker = 1 - defender;
        if (fabs(r->by) < f->goal_width / 2) {
            r->score[attacker]++;
            r->designated_valid = true, r->dx = 0, r->dy = 0;
            ref_command(r, XB_REFEREE_T_COMMAND_STOP, XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_YELLOW + defender,
                        XB_REFEREE_T_EVENT_GOAL, attacker, r->touch_team == attacker ? r->touch_id : -1,
                        "goal for %s (%d:%d)", ref_team_name(attacker), r->score[0], r->score[1]);
            return true;
        }
        bool corner = r->touch_team == defender;
        int to = corner ? attacker : defender;
        double x = side * (hl - (corner ? m : r->cfg.goal_kick_distance));
        ref_foul_restart(r, XB_REFEREE_T_EVENT_BALL_LEFT_GOAL_LINE, -1, r->touch_id, free_kick(to), x, sy * (hw - m),
                         "ball over the goal line (last touch %s): %s kick for %s", ref_team_name(r->touch_team),
                         corner ? "corner" : "goal", ref_team_name(to));
        r->event_team = r->touch_team;
        return true;
    }
    if (fabs(r->by) > hw + br) {
        /* unknown last touch: the team defending that half gets the ball */
        int to = r->touch_team >= 0 ? 1 - r->touch_team : team_defending(r, r->bx >= 0 ? 1 : -1);
        ref_foul_restart(r, XB_REFEREE_T_EVENT_BALL_LEFT_TOUCH_LINE, -1, r->touch_id, free_kick(to), r->bx,
                         sy * (hw - m), "ball over the touch line (last touch %s): free kick %s",
                         ref_team_name(r->touch_team), ref_team_name(to));
        r->event_team = r->touch_team;
        return true;
    }
    return false;
}

static bool check_ball_speed(referee_t *r)
{
    double v = fmax(hypot(r->bvx, r->bvy), r->kick_speed_now);
    if (v <= r->cfg.ball_speed_max || r->touch_team < 0)
        return false;
    int t = r->touch_team;
    ref_foul_restart(r, XB_REFEREE_T_EVENT_BALL_TOO_FAST, t, r->touch_id, free_kick(1 - t), r->touch_x, r->touch_y,
                     "%s %d kicked the ball at %.2f m/s (limit %.1f)", ref_team_name(t), r->touch_id, v,
                     r->cfg.ball_speed_max);
    return true;
}

static bool check_areas(referee_t *r)
{
    const xb_field_params_t *f = &r->cfg.field;
    for (int team = 0; team < 2; team++) {
        for (int id = 0; id < REF_MAX_ROBOTS; id++) {
            if (!(r->touching[team] & (1u << id)))
                continue;
            int own = ref_side_of(r, team);
            const ref_robot_t *q = find_robot(r, team, id);
            /* the ball in the area and the robot at least partly inside it */
            double rr = r->cfg.robot_radius;
            bool in_theirs = xb_field_defense_distance(f, -own, r->bx, r->by) < 0 &&
                             (!q || xb_field_defense_distance(f, -own, q->x, q->y) < rr);
            bool in_ours = xb_field_defense_distance(f, own, r->bx, r->by) < 0 &&
                           (!q || xb_field_defense_distance(f, own, q->x, q->y) < rr);
            if (in_theirs) {
                ref_foul_restart(r, XB_REFEREE_T_EVENT_KEEPER_AREA, team, id, free_kick(1 - team), r->bx, r->by,
                                 "%s %d touched the ball in the opponent's defence area", ref_team_name(team), id);
                return true;
            }
            if (id != r->cfg.keeper[team] && in_ours) {
                r->fouls[team]++;
                r->designated_valid = true;
                r->dx = own * (f->length / 2 - r->cfg.penalty_distance), r->dy = 0;
                ref_command(r, XB_REFEREE_T_COMMAND_STOP, XB_REFEREE_T_COMMAND_PREPARE_PENALTY_YELLOW + (1 - team),
                            XB_REFEREE_T_EVENT_DEFENDER_IN_AREA, team, id,
                            "%s %d (not the keeper) touched the ball in its defence area: penalty %s",
                            ref_team_name(team), id, ref_team_name(1 - team));
                return true;
            }
        }
    }
    return false;
}

static bool check_progress(referee_t *r)
{
    if (hypot(r->bx - r->progress_x, r->by - r->progress_y) > 0.05) {
        r->progress_utime = r->now, r->progress_x = r->bx, r->progress_y = r->by;
        return false;
    }
    if ((r->now - r->progress_utime) / US < r->cfg.no_progress_s)
        return false;
    ref_foul_restart(r, XB_REFEREE_T_EVENT_NO_PROGRESS, -1, -1, XB_REFEREE_T_COMMAND_FORCE_START, r->bx, r->by,
                     "no progress for %.0f s", r->cfg.no_progress_s);
    return true;
}

void ref_rules_in_play(referee_t *r)
{
    if (!r->ball_valid)
        return;
    if (check_goal_and_out(r) || check_ball_speed(r) || check_areas(r))
        return;
    check_progress(r);
}

/* One foul per robot and STOP/HALT phase, so a robot that stays too close is
 * one foul; and only a breach that lasts stop_persist_s (a vision glitch of
 * one frame is no foul). */
static void stop_foul(referee_t *r, const ref_robot_t *q, int event, const char *what, double value)
{
    int64_t *since = &r->breach_since[q->team][q->id];
    r->breached[q->team] |= 1u << q->id;
    if (!*since)
        *since = r->now;
    if ((r->now - *since) / US < r->cfg.stop_persist_s || (r->fouled[q->team] & (1u << q->id)))
        return;
    r->fouled[q->team] |= 1u << q->id;
    r->fouls[q->team]++;
    r->event = event, r->event_team = q->team, r->event_robot = q->id;
    snprintf(r->reason, sizeof r->reason, "%s %d %s (%.2f)", ref_team_name(q->team), q->id, what, value);
    r->changed = true;
}

static void check_robot(referee_t *r, const ref_robot_t *q, bool halt, bool stop, int free_team)
{
    const referee_config_t *c = &r->cfg;
    double v = hypot(q->vx, q->vy), d = hypot(q->x - r->bx, q->y - r->by);
    if (halt) {
        if (v > c->halt_speed)
            stop_foul(r, q, XB_REFEREE_T_EVENT_STOP_TOO_FAST, "moved in HALT, m/s", v);
        return;
    }
    bool keeps_distance = stop || (r->placing_team >= 0 && q->team != r->placing_team) ||
                          (free_team >= 0 && q->team != free_team);
    if ((stop || r->placing_team >= 0) && q->team != r->placing_team && v > c->stop_speed + 0.05)
        stop_foul(r, q, XB_REFEREE_T_EVENT_STOP_TOO_FAST, "too fast in STOP, m/s", v);
    else if (keeps_distance && r->ball_valid && d < c->stop_distance - 0.05)
        stop_foul(r, q, XB_REFEREE_T_EVENT_STOP_TOO_CLOSE, "too close to the ball, m", d);
}

void ref_rules_stop(referee_t *r)
{
    r->breached[0] = r->breached[1] = 0;
    if ((r->now - r->grace_utime) / US >= r->cfg.stop_grace_s) {
        bool halt = r->command == XB_REFEREE_T_COMMAND_HALT;
        bool stop = r->command == XB_REFEREE_T_COMMAND_STOP;
        int free_team = r->command >= XB_REFEREE_T_COMMAND_DIRECT_FREE_YELLOW &&
                                r->command <= XB_REFEREE_T_COMMAND_INDIRECT_FREE_BLUE
                            ? (r->command & 1)
                            : -1;
        for (int i = 0; i < r->num_robots; i++)
            check_robot(r, &r->robots[i], halt, stop, free_team);
    }
    for (int t = 0; t < 2; t++) /* a breach that ended starts afresh */
        for (int id = 0; id < REF_MAX_ROBOTS; id++)
            if (!(r->breached[t] & (1u << id)))
                r->breach_since[t][id] = 0;
}
