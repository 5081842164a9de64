/* The regie's decisions per frame: play choice, role assignment, actions. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hungarian.h"
#include "regie.h"
#include "xb_robot_action_t.h"

void regie_init(regie_t *g, const team_config_t *cfg, const xb_field_params_t *field, double robot_radius, int team)
{
    memset(g, 0, sizeof *g);
    g->cfg = cfg;
    g->field = *field;
    g->robot_radius = robot_radius;
    g->team = team;
    g->play = -1;
    g->last_open_y = NAN;
    g->command = g->prev_command = g->next_command = -1;
    g->blue_on_positive = true;
    g->keeper[0] = g->keeper[1] = cfg->keeper;
    for (int i = 0; i < REGIE_MAX_ROBOTS; i++)
        g->held_action[i] = -1;
    strategy_init(&g->strategy, cfg);
    snprintf(g->why, sizeof g->why, "no frame yet");
}

void regie_referee(regie_t *g, const xb_referee_t *m)
{
    regie_ref_msg_t *p = &g->pending;
    p->command = m->command, p->counter = m->command_counter, p->stage = m->stage;
    p->stage_left_us = m->stage_time_left;
    p->next_command = m->next_command;
    p->designated_valid = m->designated_valid && isfinite(m->designated_x) && isfinite(m->designated_y);
    p->dx = p->designated_valid ? m->designated_x : 0;
    p->dy = p->designated_valid ? m->designated_y : 0;
    p->blue_on_positive = m->blue_on_positive_half;
    p->score[0] = m->yellow.score, p->score[1] = m->blue.score;
    p->keeper[0] = m->yellow.goalkeeper >= 0 && m->yellow.goalkeeper < 16 ? m->yellow.goalkeeper : g->cfg->keeper;
    p->keeper[1] = m->blue.goalkeeper >= 0 && m->blue.goalkeeper < 16 ? m->blue.goalkeeper : g->cfg->keeper;
    g->ref_pending = true;
}

static void apply_referee(regie_t *g)
{
    const regie_ref_msg_t *p = &g->pending;
    g->ref_pending = false;
    if (!g->have_ref || p->counter != g->counter || p->command != g->command) {
        g->prev_command = g->have_ref ? g->command : -1;
        g->in_play = false;
        g->cmd_ball_set = false; /* this frame's ball is the restart spot */
    }
    g->have_ref = true;
    g->command = p->command, g->counter = p->counter, g->stage = p->stage;
    g->stage_left_us = p->stage_left_us;
    g->next_command = p->next_command;
    g->designated_valid = p->designated_valid, g->dx = p->dx, g->dy = p->dy;
    g->blue_on_positive = p->blue_on_positive;
    memcpy(g->score, p->score, sizeof g->score);
    memcpy(g->keeper, p->keeper, sizeof g->keeper);
}

int regie_user(regie_t *g, const xb_user_cmd_t *m, char *err, size_t errlen)
{
    if (m->kind != XB_USER_CMD_T_KIND_REGIE)
        return 0; /* meant for actions (targets, paths, formations) */
    if (m->team != g->team) {
        snprintf(err, errlen, "USER command for team %d on our channel", m->team);
        return -1;
    }
    if (!m->name[0] || !strcmp(m->name, "auto")) {
        g->pinned = false;
        g->play = -1; /* choose again */
        return 0;
    }
    int p = playbook_find(&g->cfg->book, m->name);
    if (p < 0) {
        snprintf(err, errlen, "no play named '%s'", m->name);
        return -1;
    }
    g->pinned = true;
    g->play = p;
    g->play_start = g->now;
    snprintf(g->why, sizeof g->why, "pinned by user");
    g->state_changed = true;
    return 0;
}

/* ---- play choice ---- */

static bool truth(const expr_t *e, const double *v) { return !expr_defined(e) || expr_eval(e, v) != 0; }

static bool play_fits(const regie_t *g, const play_t *p)
{
    return (p->games & (1u << g->game)) && (p->stances & (1u << g->strategy.stance)) && g->n_ours >= p->min_robots &&
           g->n_ours <= p->max_robots;
}

static bool play_goes_on(const regie_t *g, const play_t *p)
{
    if (!play_fits(g, p))
        return false;
    if (p->max_time > 0 && g->vals[V_play_time] >= p->max_time)
        return false;
    return expr_defined(&p->ends) ? expr_eval(&p->ends, g->vals) == 0 : truth(&p->applies, g->vals);
}

static void choose_play(regie_t *g)
{
    const playbook_t *b = &g->cfg->book;
    if (g->pinned || (g->play >= 0 && play_goes_on(g, &b->plays[g->play])))
        return;
    int best = -1;
    for (int i = 0; i < b->count; i++) {
        const play_t *p = &b->plays[i];
        if (play_fits(g, p) && truth(&p->applies, g->vals) && (best < 0 || p->priority > b->plays[best].priority))
            best = i;
    }
    if (best != g->play) {
        g->play = best;
        g->play_start = g->now;
        g->vals[V_play_time] = 0;
        g->state_changed = true;
    } else if (best >= 0) {
        g->play_start = g->now; /* the play ended and applies again: it starts over */
        g->vals[V_play_time] = 0;
    }
    if (best < 0)
        snprintf(g->why, sizeof g->why, "no play for %s", game_state_names[g->game]);
    else
        snprintf(g->why, sizeof g->why, "%s, %s: %s", game_state_names[g->game], stance_names[g->strategy.stance],
                 b->plays[best].applies_text[0] ? b->plays[best].applies_text : "applies");
}

/* ---- role assignment ---- */

typedef struct {
    int role, k, kn;
} slot_t;

static int fill_slots(const play_t *p, int robots, slot_t *slots)
{
    int n = 0;
    for (int r = 0; r < p->num_roles && n < robots; r++) {
        int first = n;
        for (int k = 0; k < p->roles[r].count && n < robots; k++)
            slots[n++] = (slot_t){r, k, 0};
        for (int i = first; i < n; i++)
            slots[i].kn = n - first;
    }
    return n;
}

static double slot_cost(regie_t *g, const play_role_t *role, const slot_t *s, const regie_robot_t *r)
{
    regie_set_me(g, r, s->k, s->kn);
    double c;
    if (expr_defined(&role->cost))
        c = expr_eval(&role->cost, g->vals);
    else if (role->has_position)
        c = hypot(r->x - expr_eval(&role->position[0], g->vals), r->y - expr_eval(&role->position[1], g->vals));
    else
        c = g->vals[V_me_ball];
    if (!strcmp(g->held_role[r->id], role->name) && g->held_k[r->id] == s->k)
        c -= g->cfg->hysteresis;
    return fmax(-1e6, fmin(1e6, c));
}

/* robot_of[slot] = index into ours, cost_of[slot] the cost paid. */
static int assign_roles(regie_t *g, const play_t *p, slot_t *slots, int *robot_of, double *cost_of)
{
    int n = fill_slots(p, g->n_ours, slots);
    bool taken[REGIE_MAX_ROBOTS] = {false};
    int keeper = g->keeper[g->team];
    int free_slots[REGIE_MAX_ROBOTS], nf = 0;
    for (int i = 0; i < n; i++) {
        robot_of[i] = -1;
        const play_role_t *role = &p->roles[slots[i].role];
        for (int j = 0; role->keeper && j < g->n_ours && robot_of[i] < 0; j++)
            if (g->ours[j].id == keeper && !taken[j]) {
                robot_of[i] = j, taken[j] = true, cost_of[i] = 0;
            }
        if (robot_of[i] < 0)
            free_slots[nf++] = i;
    }
    int cols[REGIE_MAX_ROBOTS], m = 0;
    for (int j = 0; j < g->n_ours; j++)
        if (!taken[j])
            cols[m++] = j;
    if (nf > 0) {
        double cost[REGIE_MAX_ROBOTS * REGIE_MAX_ROBOTS];
        for (int a = 0; a < nf; a++)
            for (int b = 0; b < m; b++)
                cost[a * m + b] = slot_cost(g, &p->roles[slots[free_slots[a]].role], &slots[free_slots[a]], &g->ours[cols[b]]);
        int col[REGIE_MAX_ROBOTS];
        hungarian_solve(nf, m, cost, col);
        for (int a = 0; a < nf; a++) {
            robot_of[free_slots[a]] = cols[col[a]];
            cost_of[free_slots[a]] = cost[a * m + col[a]];
        }
    }
    return n;
}

/* ---- actions ---- */

enum { FLAG_BALL_OBSTACLE = 1, FLAG_AREA = 2, FLAG_KEEP_DISTANCE = 4, FLAG_SLOW = 8, FLAG_NO_KICK = 16 };

static int rule_flags(const regie_t *g, const play_role_t *role, const play_rule_t *rule)
{
    int f = rule->ball_obstacle ? FLAG_BALL_OBSTACLE : 0;
    if (role->keeper)
        f |= FLAG_AREA;
    switch (g->game) {
    case GAME_STOP:
    case GAME_TIMEOUT:
    case GAME_PLACEMENT_THEIRS:
        f |= FLAG_KEEP_DISTANCE | FLAG_SLOW | FLAG_NO_KICK;
        break;
    case GAME_KICKOFF_THEIRS:
    case GAME_FREE_THEIRS:
    case GAME_PENALTY_THEIRS:
        f |= FLAG_KEEP_DISTANCE | FLAG_NO_KICK;
        break;
    case GAME_KICKOFF_OURS:
    case GAME_PENALTY_OURS:
        if (!g->vals[V_may_kick])
            f |= FLAG_NO_KICK;
        break;
    default:
        break;
    }
    return f;
}

/* The referenced object; false if it does not exist now (the rule is skipped). */
static bool resolve_ref(const regie_t *g, const play_rule_t *rule, const slot_t *slots, const int *robot_of, int n,
                        const play_t *p, int *team, int *id)
{
    *team = -1, *id = -1;
    int k;
    switch (rule->ref) {
    case REF_NONE:
    case REF_BALL:
        return true;
    case REF_ROLE:
        for (int i = 0; i < n; i++)
            if (!strcmp(p->roles[slots[i].role].name, rule->ref_role) && robot_of[i] >= 0) {
                *team = g->team, *id = g->ours[robot_of[i]].id;
                return true;
            }
        return false;
    case REF_THEIR_GOALIE:
        if (g->their_goalie < 0)
            return false;
        *team = 1 - g->team, *id = g->theirs[g->their_goalie].id;
        return true;
    default:
        k = rule->ref - REF_OPP1;
        if (k >= g->n_theirs)
            return false;
        *team = 1 - g->team, *id = g->theirs[g->opp_by_ball[k]].id;
        return true;
    }
}

static double param(const expr_t *e, const double *v) { return expr_defined(e) ? expr_eval(e, v) : 0; }

/* Fills the action of one robot from a rule (own frame -> field frame). */
static void build_action(regie_t *g, const play_role_t *role, const play_rule_t *rule, int ref_team, int ref_id,
                         xb_robot_action_t *a, double *pr)
{
    const double *v = g->vals, s = g->s;
    memset(pr, 0, sizeof(double) * REGIE_MAX_PARAMS);
    a->action = (int16_t)rule->action;
    a->ref_team = (int8_t)ref_team, a->ref_id = (int8_t)ref_id;
    double tx = v[V_me_x], ty = v[V_me_y];
    if (rule->has_target)
        tx = expr_eval(&rule->target[0], v), ty = expr_eval(&rule->target[1], v);
    double phi = rule->has_phi ? expr_eval(&rule->phi, v) : atan2(v[V_ball_y] - ty, v[V_ball_x] - tx);
    a->target_x = s * tx, a->target_y = s * ty;
    a->target_phi = remainder(s > 0 ? phi : phi + M_PI, 2 * M_PI);
    double line[4] = {0, 0, 0, 0};
    for (int i = 0; rule->has_line && i < 4; i++)
        line[i] = s * expr_eval(&rule->line[i], v);
    int flags = rule_flags(g, role, rule), n = 0;
    switch (rule->action) {
    case XB_ROBOT_ACTION_T_ACTION_GOTO:
        pr[0] = param(&rule->speed, v), pr[1] = param(&rule->tolerance, v), pr[3] = flags, n = 4;
        break;
    case XB_ROBOT_ACTION_T_ACTION_FOLLOW_OBJECT:
        pr[0] = param(&rule->distance, v), pr[3] = flags, n = 4;
        break;
    case XB_ROBOT_ACTION_T_ACTION_FIND_SPACE:
        memcpy(pr, line, sizeof line), pr[4] = param(&rule->width, v), pr[5] = flags, n = 6;
        break;
    case XB_ROBOT_ACTION_T_ACTION_SHOOT:
        pr[0] = param(&rule->speed, v), pr[3] = flags, n = 4;
        break;
    case XB_ROBOT_ACTION_T_ACTION_RECEIVE_PASS:
        pr[0] = rule->redirect, pr[3] = flags, n = 4;
        break;
    case XB_ROBOT_ACTION_T_ACTION_LINE_DEFENCE:
        memcpy(pr, line, sizeof line), pr[4] = flags, n = 5;
        break;
    case XB_ROBOT_ACTION_T_ACTION_FETCH_BALL:
        memcpy(pr, line, sizeof line), pr[4] = rule->bring, pr[5] = flags, n = 6;
        break;
    case XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH:
        pr[0] = 3, pr[1] = param(&rule->speed, v), pr[2] = param(&rule->tolerance, v), pr[3] = flags, n = 4;
        break;
    case XB_ROBOT_ACTION_T_ACTION_PASS:
        pr[0] = param(&rule->speed, v), pr[1] = rule->receive_point, pr[3] = flags, n = 4;
        break;
    default:
        break;
    }
    a->num_params = n;
    a->params = pr;
}

static void stop_action(xb_robot_action_t *a, double *pr)
{
    a->action = XB_ROBOT_ACTION_T_ACTION_STOP;
    a->ref_team = a->ref_id = -1;
    a->num_params = 0;
    a->params = pr;
}

static void give_actions(regie_t *g, const play_t *p, const slot_t *slots, const int *robot_of, const double *cost_of,
                         int n)
{
    bool halt = g->game == GAME_HALT;
    g->num_actions = g->n_ours;
    for (int j = 0; j < g->n_ours; j++) {
        xb_robot_action_t *a = &g->actions[j];
        memset(a, 0, sizeof *a);
        a->id = (int8_t)g->ours[j].id;
        stop_action(a, g->params[j]);
    }
    char held[REGIE_MAX_ROBOTS][24] = {{0}};
    int held_k[REGIE_MAX_ROBOTS] = {0};
    g->num_roles = 0;
    for (int i = 0; i < n; i++) {
        const play_role_t *role = &p->roles[slots[i].role];
        int j = robot_of[i];
        const regie_robot_t *r = &g->ours[j];
        xb_robot_action_t *a = &g->actions[j];
        regie_set_me(g, r, slots[i].k, slots[i].kn);
        for (int u = 0; !halt && u < role->num_rules; u++) {
            const play_rule_t *rule = &role->rules[u];
            int rt, rid;
            if (truth(&rule->when, g->vals) && resolve_ref(g, rule, slots, robot_of, n, p, &rt, &rid)) {
                build_action(g, role, rule, rt, rid, a, g->params[j]);
                break;
            }
        }
        snprintf(held[r->id], sizeof held[r->id], "%s", role->name);
        held_k[r->id] = slots[i].k;
        xb_regie_role_t *out = &g->roles[g->num_roles];
        snprintf(g->role_names[g->num_roles], sizeof g->role_names[0], role->count > 1 ? "%s%d" : "%s", role->name,
                 slots[i].k + 1);
        *out = (xb_regie_role_t){.role = g->role_names[g->num_roles], .id = (int8_t)r->id, .action = a->action,
                                 .cost = cost_of[i]};
        g->num_roles++;
    }
    for (int id = 0; id < REGIE_MAX_ROBOTS; id++)
        g->held_action[id] = -1;
    for (int j = 0; j < g->n_ours; j++)
        g->held_action[g->ours[j].id] = g->actions[j].action;
    for (int id = 0; id < REGIE_MAX_ROBOTS; id++) {
        if (strcmp(held[id], g->held_role[id]) || held_k[id] != g->held_k[id])
            g->state_changed = true;
        memcpy(g->held_role[id], held[id], sizeof held[id]);
        g->held_k[id] = held_k[id];
    }
}

int regie_frame(regie_t *g, const xb_objects_t *o)
{
    g->now = o->frame_utime > 0 ? o->frame_utime : o->utime;
    g->frame_utime = o->frame_utime;
    g->state_changed = false;
    if (g->ref_pending)
        apply_referee(g);
    int dropped = regie_world(g, o);
    if (strategy_frame(&g->strategy, g->cfg, g->vals, g->now)) {
        g->vals[V_stance] = g->strategy.stance;
        g->state_changed = true;
    }
    choose_play(g);
    slot_t slots[REGIE_MAX_ROBOTS];
    int robot_of[REGIE_MAX_ROBOTS];
    double cost_of[REGIE_MAX_ROBOTS];
    int n = 0;
    const play_t *p = g->play >= 0 ? &g->cfg->book.plays[g->play] : NULL;
    if (p)
        n = assign_roles(g, p, slots, robot_of, cost_of);
    give_actions(g, p, slots, robot_of, cost_of, p ? n : 0);
    return dropped;
}

void regie_action_msg(regie_t *g, xb_action_cmd_t *m)
{
    memset(m, 0, sizeof *m);
    m->team = (int8_t)g->team;
    m->frame_utime = g->frame_utime;
    m->num_actions = g->num_actions;
    m->actions = g->actions;
    m->source = (char *)"";
}

void regie_state_msg(regie_t *g, xb_regie_state_t *m)
{
    memset(m, 0, sizeof *m);
    m->team = (int8_t)g->team;
    m->frame_utime = g->frame_utime;
    m->stance = (int8_t)g->strategy.stance;
    m->play = g->play >= 0 ? (char *)g->cfg->book.plays[g->play].name : (char *)"none";
    m->why = g->why;
    m->pinned = g->pinned;
    m->num_roles = g->num_roles;
    m->roles = g->roles;
}

bool regie_actions_differ(const xb_robot_action_t *a, int na, const xb_robot_action_t *b, int nb)
{
    if (na != nb)
        return true;
    for (int i = 0; i < na; i++) {
        const xb_robot_action_t *x = &a[i], *y = &b[i];
        if (x->id != y->id || x->action != y->action || x->ref_team != y->ref_team || x->ref_id != y->ref_id ||
            x->num_params != y->num_params || hypot(x->target_x - y->target_x, x->target_y - y->target_y) > 0.02 ||
            fabs(remainder(x->target_phi - y->target_phi, 2 * M_PI)) > 0.05)
            return true;
        for (int k = 0; k < x->num_params; k++)
            if (fabs(x->params[k] - y->params[k]) > 0.02)
                return true;
    }
    return false;
}
