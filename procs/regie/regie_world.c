/* The regie's view of a frame: the game state from the referee and the
 * ball's progress since its last command, and the variables of regie_vars.h
 * in the team's own frame. */
#include <math.h>
#include <string.h>

#include "aim.h"
#include "regie.h"
#include "xb_field.h"
#include "xb_sane.h"

static int team_of(int command) { return command >= 4 ? (command & 1) : -1; }

static int game_state(const regie_t *g)
{
    if (!g->have_ref)
        return GAME_RUNNING;
    int c = g->command, t = team_of(c), ours = t == g->team;
    if (g->stage == XB_REFEREE_T_STAGE_POST_GAME || c == XB_REFEREE_T_COMMAND_HALT)
        return GAME_HALT;
    switch (c) {
    case XB_REFEREE_T_COMMAND_STOP:
    case XB_REFEREE_T_COMMAND_GOAL_YELLOW:
    case XB_REFEREE_T_COMMAND_GOAL_BLUE:
        return GAME_STOP;
    case XB_REFEREE_T_COMMAND_TIMEOUT_YELLOW:
    case XB_REFEREE_T_COMMAND_TIMEOUT_BLUE:
        return GAME_TIMEOUT;
    case XB_REFEREE_T_COMMAND_FORCE_START:
        return GAME_RUNNING;
    case XB_REFEREE_T_COMMAND_BALL_PLACEMENT_YELLOW:
    case XB_REFEREE_T_COMMAND_BALL_PLACEMENT_BLUE:
        return ours ? GAME_PLACEMENT_OURS : GAME_PLACEMENT_THEIRS;
    case XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_YELLOW:
    case XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_BLUE:
        return ours ? GAME_KICKOFF_OURS : GAME_KICKOFF_THEIRS;
    case XB_REFEREE_T_COMMAND_PREPARE_PENALTY_YELLOW:
    case XB_REFEREE_T_COMMAND_PREPARE_PENALTY_BLUE:
        return ours ? GAME_PENALTY_OURS : GAME_PENALTY_THEIRS;
    case XB_REFEREE_T_COMMAND_NORMAL_START: {
        if (g->in_play)
            return GAME_RUNNING;
        int p = g->prev_command, pt = team_of(p);
        if (p == XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_YELLOW || p == XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_BLUE)
            return pt == g->team ? GAME_KICKOFF_OURS : GAME_KICKOFF_THEIRS;
        if (p == XB_REFEREE_T_COMMAND_PREPARE_PENALTY_YELLOW || p == XB_REFEREE_T_COMMAND_PREPARE_PENALTY_BLUE)
            return pt == g->team ? GAME_PENALTY_OURS : GAME_PENALTY_THEIRS;
        return GAME_RUNNING;
    }
    default:
        if (c >= XB_REFEREE_T_COMMAND_DIRECT_FREE_YELLOW && c <= XB_REFEREE_T_COMMAND_INDIRECT_FREE_BLUE)
            return g->in_play ? GAME_RUNNING : ours ? GAME_FREE_OURS : GAME_FREE_THEIRS;
        return GAME_STOP;
    }
}

/* The ball is in play after a restart once it moved 0.05 m (SSL rules). */
static void track_ball_in_play(regie_t *g, const xb_ball_state_t *b, bool ball_ok)
{
    if (!ball_ok)
        return;
    if (!g->cmd_ball_set) {
        g->cmd_ball_set = true;
        g->cmd_bx = b->x, g->cmd_by = b->y;
    } else if (hypot(b->x - g->cmd_bx, b->y - g->cmd_by) > 0.05) {
        g->in_play = true;
    }
}

static void sort_by_ball(regie_t *g, double bx, double by)
{
    for (int i = 0; i < g->n_theirs; i++)
        g->opp_by_ball[i] = i;
    for (int i = 1; i < g->n_theirs; i++) /* insertion sort: at most 16 */
        for (int j = i; j > 0; j--) {
            const regie_robot_t *a = &g->theirs[g->opp_by_ball[j - 1]], *b = &g->theirs[g->opp_by_ball[j]];
            if (hypot(a->x - bx, a->y - by) <= hypot(b->x - bx, b->y - by))
                break;
            int t = g->opp_by_ball[j];
            g->opp_by_ball[j] = g->opp_by_ball[j - 1];
            g->opp_by_ball[j - 1] = t;
        }
}

static void ball_vars(regie_t *g, const xb_ball_state_t *b, bool ok)
{
    double *v = g->vals, s = g->s;
    int our_side = (int)-s;
    v[V_ball_valid] = ok;
    v[V_ball_x] = ok ? s * b->x : 0, v[V_ball_y] = ok ? s * b->y : 0;
    v[V_ball_vx] = ok ? s * b->vx : 0, v[V_ball_vy] = ok ? s * b->vy : 0;
    v[V_ball_speed] = hypot(v[V_ball_vx], v[V_ball_vy]);
    v[V_ball_moving] = v[V_ball_speed] > 0.1;
    v[V_ball_out] = ok && !xb_field_inside(&g->field, b->x, b->y, -g->field.ball_radius);
    v[V_ball_in_our_area] = ok && xb_field_defense_distance(&g->field, our_side, b->x, b->y) < 0;
    v[V_ball_in_their_area] = ok && xb_field_defense_distance(&g->field, -our_side, b->x, b->y) < 0;
    v[V_ball_in_our_half] = v[V_ball_x] < 0;
    /* unit vector from the ball toward the centre of our goal */
    double gx = -g->field.length / 2 - v[V_ball_x], gy = -v[V_ball_y], gn = fmax(hypot(gx, gy), 1e-3);
    v[V_bg_x] = gx / gn, v[V_bg_y] = gy / gn;
    double d_ours = 1e3, d_theirs = 1e3;
    for (int i = 0; i < g->n_ours; i++)
        d_ours = fmin(d_ours, hypot(g->ours[i].x - v[V_ball_x], g->ours[i].y - v[V_ball_y]));
    for (int i = 0; i < g->n_theirs; i++)
        d_theirs = fmin(d_theirs, hypot(g->theirs[i].x - v[V_ball_x], g->theirs[i].y - v[V_ball_y]));
    v[V_our_near_ball] = d_ours, v[V_their_near_ball] = d_theirs;
    double reach = g->robot_radius + 0.1;
    v[V_possession] = !ok || fmin(d_ours, d_theirs) > reach ? 0 : d_ours <= d_theirs ? 1 : -1;
    v[V_held_by_us] = ok && b->held && b->last_touch_team == g->team;
}

static void opponent_vars(regie_t *g)
{
    double *v = g->vals, hl = g->field.length / 2;
    sort_by_ball(g, v[V_ball_x], v[V_ball_y]);
    const int xs[3] = {V_opp1_x, V_opp2_x, V_opp3_x}, ys[3] = {V_opp1_y, V_opp2_y, V_opp3_y};
    for (int k = 0; k < 3; k++) {
        bool have = k < g->n_theirs;
        /* a missing opponent is "marked" in front of our goal */
        v[xs[k]] = have ? g->theirs[g->opp_by_ball[k]].x : -hl / 2;
        v[ys[k]] = have ? g->theirs[g->opp_by_ball[k]].y : 0;
    }
    g->their_goalie = -1;
    double best = g->field.defense_radius + 0.4;
    for (int i = 0; i < g->n_theirs; i++) {
        double d = hypot(g->theirs[i].x - hl, g->theirs[i].y);
        if (d < best)
            best = d, g->their_goalie = i;
    }
    double gy = g->their_goalie >= 0 ? g->theirs[g->their_goalie].y : 0;
    v[V_opp_goalie_y] = gy;
    /* aim beside the goalie, into the larger gap, a ball and a margin inside the post */
    double post = g->field.goal_width / 2 - g->field.ball_radius - 0.05;
    v[V_aim_y] = g->their_goalie < 0 ? 0 : (gy >= 0 ? -post : post);
}

/* The open goal from (px, py): every robot but `skip` (an index into ours,
 * -1 none) and our robots at the ball (the shooter) is in the way; opponents
 * grown by their reach while the ball gets to them. */
static aim_open_t open_from(const regie_t *g, double px, double py, int skip, double prefer_y)
{
    const double br = g->field.ball_radius, r0 = g->robot_radius + br;
    aim_blocker_t b[2 * REGIE_MAX_ROBOTS];
    int n = 0;
    for (int i = 0; i < g->n_ours; i++) {
        const regie_robot_t *r = &g->ours[i];
        if (i != skip && hypot(r->x - g->vals[V_ball_x], r->y - g->vals[V_ball_y]) > 0.2)
            b[n++] = (aim_blocker_t){r->x, r->y, r0};
    }
    for (int i = 0; i < g->n_theirs; i++) {
        const regie_robot_t *r = &g->theirs[i];
        const double t = hypot(r->x - px, r->y - py) / aim_default_model.ball_speed;
        b[n++] = (aim_blocker_t){r->x, r->y, r0 + aim_reach(&aim_default_model, t)};
    }
    /* the ball centre passes a ball radius and 2 cm inside a post */
    return aim_open_goal(px, py, g->field.length / 2, g->field.goal_width / 2 - br - 0.02, b, n, prefer_y);
}

static void open_goal_vars(regie_t *g)
{
    double *v = g->vals;
    if (!v[V_ball_valid]) {
        v[V_open_y] = v[V_open_angle] = 0;
        g->last_open_y = NAN;
        return;
    }
    const aim_open_t o = open_from(g, v[V_ball_x], v[V_ball_y], -1, g->last_open_y);
    v[V_open_y] = o.y, v[V_open_angle] = o.angle;
    g->last_open_y = o.angle > 0 ? o.y : NAN;
}

static void match_vars(regie_t *g)
{
    double *v = g->vals, s = g->s;
    int us = g->team;
    v[V_our_score] = g->score[us], v[V_their_score] = g->score[1 - us];
    v[V_score_diff] = g->score[us] - g->score[1 - us];
    v[V_time_left] = g->have_ref ? g->stage_left_us / 1e6 : 300;
    v[V_half] = g->stage >= XB_REFEREE_T_STAGE_NORMAL_HALF_TIME ? 2 : 1;
    int gs = g->game;
    v[V_may_kick] = gs == GAME_RUNNING ||
                    (g->command == XB_REFEREE_T_COMMAND_NORMAL_START && (gs == GAME_KICKOFF_OURS || gs == GAME_PENALTY_OURS)) ||
                    gs == GAME_FREE_OURS;
    v[V_stop] = gs == GAME_STOP || gs == GAME_HALT || gs == GAME_TIMEOUT || gs == GAME_PLACEMENT_THEIRS;
    v[V_designated_valid] = g->designated_valid;
    v[V_designated_x] = s * g->dx, v[V_designated_y] = s * g->dy;
    v[V_n_ours] = g->n_ours, v[V_n_theirs] = g->n_theirs;
    v[V_stance] = g->strategy.stance;
    v[V_play_time] = g->play >= 0 ? (g->now - g->play_start) / 1e6 : 0;
    v[V_poss_avg] = g->strategy.poss_avg, v[V_ball_x_avg] = g->strategy.ball_x_avg;
}

static void field_vars(regie_t *g)
{
    double *v = g->vals;
    const xb_field_params_t *f = &g->field;
    v[V_hl] = f->length / 2, v[V_hw] = f->width / 2, v[V_gw] = f->goal_width, v[V_gd] = f->goal_depth;
    v[V_dr] = f->defense_radius, v[V_ds] = f->defense_stretch, v[V_cc] = f->center_circle_radius;
    v[V_rr] = g->robot_radius;
}

void regie_set_me(regie_t *g, const regie_robot_t *r, int k, int kn)
{
    double *v = g->vals;
    v[V_me_x] = r->x, v[V_me_y] = r->y, v[V_me_phi] = r->phi;
    v[V_me_ball] = hypot(r->x - v[V_ball_x], r->y - v[V_ball_y]);
    const int j = r >= g->ours && r < g->ours + g->n_ours ? (int)(r - g->ours) : -1;
    if (j < 0 || !g->me_open_known[j]) {
        const aim_open_t o = open_from(g, r->x, r->y, j, NAN);
        v[V_me_open_y] = o.y, v[V_me_open_angle] = o.angle;
        if (j >= 0)
            g->me_open_y[j] = o.y, g->me_open_angle[j] = o.angle, g->me_open_known[j] = true;
    } else {
        v[V_me_open_y] = g->me_open_y[j], v[V_me_open_angle] = g->me_open_angle[j];
    }
    v[V_me_id] = r->id;
    v[V_me_keeper] = r->id == (g->have_ref ? g->keeper[g->team] : g->cfg->keeper);
    v[V_me_action] = g->held_action[r->id];
    v[V_k] = k, v[V_kn] = kn;
}

int regie_world(regie_t *g, const xb_objects_t *o)
{
    int dropped = 0;
    int our_side = g->have_ref ? ((g->team == 1) == g->blue_on_positive ? 1 : -1) : (g->team == 1 ? 1 : -1);
    g->s = -our_side;
    g->n_ours = g->n_theirs = 0;
    for (int i = 0; i < o->num_robots; i++) {
        const xb_robot_state_t *r = &o->robots[i];
        /* finite is not enough: a robot at x = 1e300 is no one to mark (xb_sane.h) */
        if ((r->team != 0 && r->team != 1) || r->id < 0 || r->id >= REGIE_MAX_ROBOTS || !xb_sane_robot_state(r, NULL, 0)) {
            dropped++;
            continue;
        }
        if (r->track_state == XB_ROBOT_STATE_T_TRACK_INVISIBLE)
            continue;
        regie_robot_t rr = {r->team, r->id, g->s * r->x, g->s * r->y, g->s > 0 ? r->phi : r->phi + M_PI};
        if (r->team == g->team && g->n_ours < REGIE_MAX_ROBOTS)
            g->ours[g->n_ours++] = rr;
        else if (r->team != g->team && g->n_theirs < REGIE_MAX_ROBOTS)
            g->theirs[g->n_theirs++] = rr;
    }
    const xb_ball_state_t *b = &o->ball;
    bool ok = b->valid && xb_sane_ball_state(b, NULL, 0);
    if (b->valid && !ok)
        dropped++;
    track_ball_in_play(g, b, ok);
    g->game = game_state(g);
    field_vars(g);
    ball_vars(g, b, ok);
    opponent_vars(g);
    open_goal_vars(g);
    memset(g->me_open_known, 0, sizeof g->me_open_known);
    match_vars(g);
    return dropped;
}
