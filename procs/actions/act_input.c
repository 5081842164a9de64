/* The inputs of actions: ACTIONS_<team> from regie, USER_<team> from the
 * viewer, PATHS from the tracker.  Every entry is checked before it is
 * taken (docs/actions.md "Bad input"). */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "act_actions.h"
#include "formation_set.h"

static const char *const names[ACT_NUM_ACTIONS] = {"STOP", "GOTO", "FOLLOW_OBJECT", "FIND_SPACE", "SHOOT",
                                                   "RECEIVE_PASS", "LINE_DEFENCE", "FETCH_BALL", "FOLLOW_PATH",
                                                   "FORMATION_MEMBER", "PASS"};

const char *act_action_name(int code) { return code >= 0 && code < ACT_NUM_ACTIONS ? names[code] : "UNKNOWN"; }

int act_action_code(const char *name)
{
    char buf[32];
    size_t n = 0;
    for (; name[n] && n + 1 < sizeof buf; n++)
        buf[n] = name[n] == '-' ? '_' : (char)toupper((unsigned char)name[n]);
    buf[n] = 0;
    for (int i = 0; i < ACT_NUM_ACTIONS; i++)
        if (strcmp(buf, names[i]) == 0)
            return i;
    return -1;
}

static void report(act_core_t *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void report(act_core_t *c, const char *fmt, ...)
{
    char buf[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (c->report)
        c->report(c->report_ctx, buf);
}

int act_core_init(act_core_t *c, const act_config_t *cfg, int team, uint16_t ids, const char *source,
                  act_report_fn rep, void *ctx)
{
    memset(c, 0, sizeof *c);
    c->cfg = *cfg;
    c->team = team;
    c->ids = ids;
    snprintf(c->source, sizeof c->source, "%s", source ? source : "actions");
    c->report = rep;
    c->report_ctx = ctx;
    for (int i = 0; i < ACT_IDS; i++) {
        act_plan_memory_init(&c->slot[i].mem, (uint64_t)(team * 16 + i + 1));
        c->slot[i].space_s = -1;
    }
    return 0;
}

void act_core_free(act_core_t *c)
{
    for (int i = 0; i < ACT_IDS; i++) {
        act_path_free(&c->slot[i].regie_path);
        act_path_free(&c->slot[i].user_path);
        act_path_free(&c->slot[i].follow);
    }
    for (int t = 0; t < ACT_TEAMS; t++)
        for (int i = 0; i < ACT_IDS; i++)
            act_path_free(&c->recorded[t][i]);
    act_path_free(&c->drawn);
}

static bool all_finite(const double *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return false;
    return true;
}

/* Checks one robot_action_t; returns NULL or why it is refused.  *bucket
 * says which counter it belongs to. */
static const char *check_action(act_core_t *c, const xb_robot_action_t *r, int64_t **bucket)
{
    *bucket = &c->st.bad_value;
    if (r->action < 0 || r->action >= ACT_NUM_ACTIONS) {
        *bucket = &c->st.unknown_code;
        return "unknown action code";
    }
    if (!isfinite(r->target_x) || !isfinite(r->target_y) || !isfinite(r->target_phi))
        return "target not finite";
    if (fabs(r->target_x) > 20 || fabs(r->target_y) > 20)
        return "target far off the field";
    if (r->num_params < 0 || (r->num_params > 0 && !r->params))
        return "bad parameter count";
    if (!all_finite(r->params, r->num_params))
        return "a parameter is not finite";
    if (!((r->ref_team == -1 && r->ref_id == -1) || (r->ref_team >= 0 && r->ref_team < ACT_TEAMS && r->ref_id >= 0 &&
                                                    r->ref_id < ACT_IDS) ||
          (r->action == XB_ROBOT_ACTION_T_ACTION_FORMATION_MEMBER && r->ref_id >= 0)))
        return "reference object out of range";
    if (r->action == XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH) {
        const int src = r->num_params > 0 ? (int)r->params[0] : 0;
        if (src < 0 || src > 3 || r->params[0] != src)
            return "FOLLOW_PATH source is not 0..3";
        if (src == 0) {
            const int pts = r->num_params > 4 ? (r->num_params - 4) / 2 : 0;
            *bucket = &c->st.bad_path;
            if (pts < 2 || (r->num_params - 4) % 2)
                return "FOLLOW_PATH path has fewer than 2 points (x, y pairs from params[4])";
            if (pts > c->cfg.max_path_points)
                return "FOLLOW_PATH path has more points than max_path_points";
            for (int i = 4; i < r->num_params; i++)
                if (fabs(r->params[i]) > 20)
                    return "FOLLOW_PATH point far off the field";
        }
    } else if (r->num_params > ACT_MAX_PARAMS) {
        return "more than 16 parameters";
    }
    for (int i = 0; i < r->num_params && i < 3; i++)
        if (r->params[i] < 0 && r->action != XB_ROBOT_ACTION_T_ACTION_FIND_SPACE &&
            r->action != XB_ROBOT_ACTION_T_ACTION_LINE_DEFENCE && r->action != XB_ROBOT_ACTION_T_ACTION_FETCH_BALL)
            return "negative speed or tolerance";
    return NULL;
}

static void copy_action(act_action_t *a, const xb_robot_action_t *r)
{
    memset(a, 0, sizeof *a);
    a->code = r->action;
    a->tx = r->target_x;
    a->ty = r->target_y;
    a->tphi = r->target_phi;
    a->ref_team = r->ref_team;
    a->ref_id = r->ref_id;
    a->n_params = r->num_params < ACT_MAX_PARAMS ? r->num_params : ACT_MAX_PARAMS;
    if (a->n_params > 0) /* params is NULL for none: memcpy from NULL is undefined even for 0 bytes */
        memcpy(a->p, r->params, sizeof(double) * (size_t)a->n_params);
}

/* Same action with other numbers (a moving target) keeps its phase. */
static bool same_kind(const act_action_t *a, const act_action_t *b)
{
    return a->code == b->code && a->ref_team == b->ref_team && a->ref_id == b->ref_id &&
           (a->code != XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH || memcmp(a->p, b->p, sizeof a->p) == 0);
}

/* Starts (or keeps, if it is the same kind) the action in force. */
static void take(act_slot_t *s, const act_action_t *a, const act_path_t *points)
{
    const bool keep = s->running && same_kind(&s->a, a);
    const bool moved = hypot(a->tx - s->a.tx, a->ty - s->a.ty) > 0.01 || fabs(a->tphi - s->a.tphi) > 0.01;
    s->a = *a;
    s->points = points;
    if (keep) {
        if (moved && s->status == XB_ROBOT_ACTION_STATE_T_STATUS_DONE)
            s->status = XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING; /* until the next frame says otherwise */
        return;
    }
    s->running = true;
    s->phase = -1;
    s->phase_name = "start";
    s->status = XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING;
    s->reason[0] = 0;
    s->t_start = s->t_phase = 0; /* set on the first frame */
    s->latched = false;
    s->cat_latched = false;
    s->follow.n = 0;
    s->follow_index = 0;
    s->follow_s = 0;
    s->follow_source_seq = -1;
    s->side = 0;
    s->space_s = -1;
    s->have_plan = false;
    s->mem.have_sub = false;
}

void act_core_set_action(act_core_t *c, int id, const act_action_t *a, const act_path_t *points)
{
    act_slot_t *s = &c->slot[id];
    s->regie = *a;
    s->has_regie = true;
    if (points)
        act_path_set(&s->regie_path, points->x, points->y, points->n, 0);
    if (!s->manual)
        take(s, &s->regie, &s->regie_path);
}

void act_core_clear_action(act_core_t *c, int id)
{
    act_slot_t *s = &c->slot[id];
    s->has_regie = false;
    if (!s->manual)
        s->running = false;
}

int act_core_on_actions(act_core_t *c, const xb_action_cmd_t *m)
{
    c->st.actions_in++;
    if (m->team != c->team) {
        c->st.foreign_team++;
        c->st.refused += m->num_actions > 0 ? m->num_actions : 1;
        report(c, "ACTIONS: message for team %d from '%s' on our channel (team %d): refused", m->team,
               m->source ? m->source : "?", c->team);
        return m->num_actions > 0 ? m->num_actions : 1;
    }
    int refused = 0;
    for (int i = 0; i < m->num_actions; i++) {
        const xb_robot_action_t *r = &m->actions[i];
        if (r->id >= FM_VIRTUAL_ID0 && c->formations) { /* a virtual formation object */
            refused += fm_set_on_action(c->formations, c, r);
            continue;
        }
        if (r->id < 0 || r->id >= ACT_IDS) {
            c->st.bad_value++;
            refused++;
            report(c, "ACTIONS: entry %d: robot id %d out of range", i, r->id);
            continue;
        }
        if (!(c->ids & (1u << r->id)))
            continue; /* another actions process's robot */
        int64_t *bucket;
        const char *why = check_action(c, r, &bucket);
        act_slot_t *s = &c->slot[r->id];
        if (why) {
            (*bucket)++;
            refused++;
            report(c, "ACTIONS: robot %d, %s (%d): %s; %s", r->id, act_action_name(r->action), r->action, why,
                   s->has_regie ? "it keeps its last valid action" : "it stays idle");
            continue;
        }
        act_action_t a;
        copy_action(&a, r);
        if (r->action == XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH && (r->num_params > 0 ? (int)r->params[0] : 0) == 0) {
            const int pts = (r->num_params - 4) / 2;
            if (pts < 2)
                continue; /* checked above */
            double *x = malloc(sizeof(double) * (size_t)pts), *y = malloc(sizeof(double) * (size_t)pts);
            if (!x || !y) {
                free(x);
                free(y);
                continue;
            }
            for (int k = 0; k < pts; k++)
                x[k] = r->params[4 + 2 * k], y[k] = r->params[5 + 2 * k];
            const bool changed = !(s->has_regie && same_kind(&s->regie, &a) && s->regie_path.n > 0);
            if (changed || s->regie_path.n == 0)
                act_path_set(&s->regie_path, x, y, pts, 0);
            free(x);
            free(y);
        }
        s->regie = a;
        s->has_regie = true;
        if (!s->manual)
            take(s, &s->regie, &s->regie_path);
    }
    c->st.refused += refused;
    return refused;
}

static int user_ids(act_core_t *c, const xb_user_cmd_t *m, uint16_t *mask)
{
    *mask = 0;
    if (m->num_ids < 0 || (m->num_ids > 0 && !m->ids))
        return -1;
    for (int i = 0; i < m->num_ids; i++) {
        if (m->ids[i] < 0 || m->ids[i] >= ACT_IDS)
            return -1;
        *mask |= (uint16_t)(1u << m->ids[i]);
    }
    *mask &= c->ids;
    return 0;
}

int act_core_on_user(act_core_t *c, const xb_user_cmd_t *m)
{
    c->st.user_in++;
    uint16_t mask;
    if (m->team != c->team) {
        c->st.foreign_team++;
        report(c, "USER: command for team %d on our channel (team %d): refused", m->team, c->team);
        return 1;
    }
    if (c->formations && (m->kind == XB_USER_CMD_T_KIND_GROUP || m->kind == XB_USER_CMD_T_KIND_FORMATION ||
                          m->kind == XB_USER_CMD_T_KIND_FORMATION_MOVE))
        return fm_set_on_user(c->formations, c, m);
    if (user_ids(c, m, &mask)) {
        c->st.bad_value++;
        report(c, "USER: a selected robot id is out of range: refused");
        return 1;
    }
    if (!isfinite(m->target_x) || !isfinite(m->target_y) || !isfinite(m->target_phi)) {
        c->st.bad_value++;
        report(c, "USER: target not finite: refused");
        return 1;
    }
    act_action_t a = {0};
    a.tx = m->target_x;
    a.ty = m->target_y;
    a.tphi = m->target_phi;
    a.ref_team = a.ref_id = -1;
    switch (m->kind) {
    case XB_USER_CMD_T_KIND_TARGET:
        a.code = XB_ROBOT_ACTION_T_ACTION_GOTO;
        break;
    case XB_USER_CMD_T_KIND_PATH: {
        if (m->num_points < 2 || m->num_points > c->cfg.max_path_points || !m->path_x || !m->path_y ||
            !all_finite(m->path_x, m->num_points) || !all_finite(m->path_y, m->num_points)) {
            c->st.bad_path++;
            report(c, "USER: drawn path of %d points (2..%d finite points): refused", m->num_points,
                   c->cfg.max_path_points);
            return 1;
        }
        act_path_set(&c->drawn, m->path_x, m->path_y, m->num_points, 0);
        c->drawn_seq++;
        a.code = XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH;
        a.n_params = 1;
        a.p[0] = 2;
        break;
    }
    case XB_USER_CMD_T_KIND_ACTION:
        if (m->action < 0 || m->action >= ACT_NUM_ACTIONS) {
            c->st.unknown_code++;
            report(c, "USER: unknown action code %d: refused", m->action);
            return 1;
        }
        a.code = m->action;
        break;
    case XB_USER_CMD_T_KIND_RELEASE:
        for (int i = 0; i < ACT_IDS; i++)
            if (mask & (1u << i)) {
                act_slot_t *s = &c->slot[i];
                s->manual = false;
                if (s->has_regie)
                    take(s, &s->regie, &s->regie_path);
                else
                    s->running = false;
            }
        return 0;
    default:
        return 0; /* kinds for regie, the referee or formations */
    }
    for (int i = 0; i < ACT_IDS; i++)
        if (mask & (1u << i)) {
            act_slot_t *s = &c->slot[i];
            s->user = a;
            s->manual = true;
            take(s, &s->user, &s->user_path);
        }
    return 0;
}

void act_core_on_paths(act_core_t *c, const xb_paths_t *m)
{
    for (int i = 0; i < m->num_paths; i++) {
        const xb_path_t *p = &m->paths[i];
        if (p->kind != XB_PATH_T_KIND_RECORDED || p->object != XB_PATH_T_OBJECT_ROBOT)
            continue;
        if (p->team < 0 || p->team >= ACT_TEAMS || p->id < 0 || p->id >= ACT_IDS || p->num_points < 0 ||
            p->num_points > 100000 || (p->num_points > 0 && (!p->x || !p->y)) || !all_finite(p->x, p->num_points) ||
            !all_finite(p->y, p->num_points)) {
            c->st.bad_path++;
            report(c, "PATHS: path %d (team %d id %d, %d points) out of range or not finite", i, p->team, p->id,
                   p->num_points);
            continue;
        }
        act_path_set(&c->recorded[p->team][p->id], p->x, p->y, p->num_points, 0);
        c->recorded_seq[p->team][p->id]++;
    }
}
