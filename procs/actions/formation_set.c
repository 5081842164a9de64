/* The formations of one actions process (formation_set.h). */
#include "formation_set.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "act_actions.h"
#include "formation_file.h"

static int refuse(fm_set_t *s, act_core_t *c, char *why, size_t len, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
static int refuse(fm_set_t *s, act_core_t *c, char *why, size_t len, const char *fmt, ...)
{
    char buf[200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (why && len)
        snprintf(why, len, "%s", buf);
    s->refused++;
    if (c && c->report) {
        char msg[240];
        snprintf(msg, sizeof msg, "FORMATION: %s: refused", buf);
        c->report(c->report_ctx, msg);
    }
    return -1;
}

void fm_set_init(fm_set_t *s, int team)
{
    memset(s, 0, sizeof *s);
    s->team = team;
}

void fm_set_free(fm_set_t *s)
{
    for (int k = 0; k < FM_SET_MAX; k++)
        act_path_free(&s->e[k].path);
}

fm_entry_t *fm_set_find(fm_set_t *s, int vid)
{
    for (int k = 0; k < FM_SET_MAX; k++)
        if (s->e[k].used && s->e[k].f.virtual_id == vid)
            return &s->e[k];
    return NULL;
}

fm_entry_t *fm_set_find_name(fm_set_t *s, const char *name)
{
    for (int k = 0; k < FM_SET_MAX; k++)
        if (s->e[k].used && name && strcmp(s->e[k].f.name, name) == 0)
            return &s->e[k];
    return NULL;
}

fm_entry_t *fm_set_of_member(fm_set_t *s, int id, int *index)
{
    for (int k = 0; k < FM_SET_MAX; k++) {
        const int i = s->e[k].used ? fm_member_index(&s->e[k].f, id) : -1;
        if (i >= 0) {
            if (index)
                *index = i;
            return &s->e[k];
        }
    }
    return NULL;
}

/* The robots of our team and the virtual objects (members of nested formations). */
static void robots_of(const fm_set_t *s, const act_core_t *c, fm_robots_t *r)
{
    memset(r->valid, 0, sizeof r->valid);
    for (int id = 0; id < 16; id++) {
        const act_body_t *b = &c->world.robot[c->team][id];
        r->valid[id] = b->valid;
        r->pose[id] = (fm_state_t){b->x, b->y, b->phi, b->vx, b->vy, b->omega};
    }
    for (int k = 0; k < FM_SET_MAX; k++)
        if (s->e[k].used) {
            r->valid[s->e[k].f.virtual_id] = true;
            r->pose[s->e[k].f.virtual_id] = s->e[k].m.virt;
        }
}

/* A member that is another formation's virtual object: it must exist, be no
 * line and belong to no other formation; only a block has such members. */
static int check_nested(fm_set_t *s, act_core_t *c, const fm_formation_t *f, int id, char *why, size_t len)
{
    const fm_entry_t *child = fm_set_find(s, id);
    if (!child)
        return refuse(s, c, why, len, "'%s': member %d is neither a robot nor a formation", f->name, id);
    if (f->structure != FM_BLOCK)
        return refuse(s, c, why, len, "'%s': only a block has formations as members", f->name);
    if (child->f.structure == FM_LINE)
        return refuse(s, c, why, len, "'%s': the line '%s' cannot be a member (its head leads it)", f->name,
                      child->f.name);
    return 0;
}

int fm_set_define(fm_set_t *s, act_core_t *c, const fm_formation_t *f, const fm_pose_t *virt, char *why,
                  size_t len)
{
    char r[160];
    if (fm_validate(f, r, sizeof r))
        return refuse(s, c, why, len, "'%s': %s", f->name, r);
    if (fm_set_find(s, f->virtual_id))
        return refuse(s, c, why, len, "'%s': virtual id %d is taken", f->name, f->virtual_id);
    fm_robots_t rob;
    robots_of(s, c, &rob);
    for (int i = 0; i < f->n; i++) {
        if (f->id[i] < 0 || f->id[i] >= FM_MAX_OBJECTS)
            return refuse(s, c, why, len, "'%s': member id %d out of range", f->name, f->id[i]);
        if (f->id[i] >= FM_VIRTUAL_ID0 ? check_nested(s, c, f, f->id[i], why, len) != 0
                                       : !(c->ids & (1u << f->id[i])))
            return f->id[i] >= FM_VIRTUAL_ID0 ? -1
                                              : refuse(s, c, why, len, "'%s': robot %d is not one of ours", f->name,
                                                       f->id[i]);
        const fm_entry_t *o = fm_set_of_member(s, f->id[i], NULL);
        if (o)
            return refuse(s, c, why, len, "'%s': robot %d is a member of formation '%s'", f->name, f->id[i],
                          o->f.name);
    }
    fm_entry_t *e = NULL;
    for (int k = 0; k < FM_SET_MAX && !e; k++)
        if (!s->e[k].used)
            e = &s->e[k];
    if (!e)
        return refuse(s, c, why, len, "'%s': already %d formations", f->name, FM_SET_MAX);
    act_path_free(&e->path);
    memset(e, 0, sizeof *e);
    e->used = true;
    e->parent = -1;
    e->f = *f;
    e->scale = 1;
    e->changed = true;
    e->t_last = c->world.t;
    double px = 0, py = 0;
    if (!virt && !fm_pivot(f, &rob, &px, &py) && f->structure != FM_LINE)
        px = py = 0;
    fm_pose_t v = virt ? *virt : (fm_pose_t){px, py, 0};
    fm_assign_places(&e->f, &v, &rob);
    f = &e->f;
    if (f->structure == FM_LINE) { /* the head is the virtual object */
        const int head = f->id[0];
        if (rob.valid[head])
            v = (fm_pose_t){rob.pose[head].x, rob.pose[head].y, rob.pose[head].phi};
        e->m.virt = (fm_state_t){v.x, v.y, v.phi, 0, 0, 0};
        fm_line_start(f, &v, &e->m);
    } else {
        e->m.virt = (fm_state_t){v.x, v.y, v.phi, 0, 0, 0};
        if (f->structure == FM_ROUT)
            fm_rout_start(f, &e->m);
        else
            fm_masks_from_bonds(f, &e->m.virt, &rob, e->m.mask);
        e->m.valid = true;
    }
    act_action_t a = {0};
    a.code = XB_ROBOT_ACTION_T_ACTION_FORMATION_MEMBER;
    a.ref_team = (int8_t)c->team;
    a.ref_id = (int8_t)f->virtual_id;
    for (int i = f->structure == FM_LINE ? 1 : 0; i < f->n; i++) {
        fm_entry_t *child = f->id[i] >= FM_VIRTUAL_ID0 ? fm_set_find(s, f->id[i]) : NULL;
        if (child) { /* it moves with its mask in this one */
            child->parent = f->virtual_id;
            child->move = FM_MOVE_NONE;
            child->changed = true;
        } else {
            act_core_set_action(c, f->id[i], &a, NULL);
        }
    }
    if (f->structure == FM_LINE) { /* the head holds its place until it gets a move */
        act_action_t g = {0};
        g.code = XB_ROBOT_ACTION_T_ACTION_GOTO;
        g.tx = v.x, g.ty = v.y, g.tphi = v.phi;
        g.ref_team = g.ref_id = -1;
        act_core_set_action(c, f->id[0], &g, NULL);
    }
    s->defined++;
    return 0;
}

static int next_virtual_id(const fm_set_t *s)
{
    for (int vid = FM_VIRTUAL_ID0;; vid++) {
        bool used = false;
        for (int k = 0; k < FM_SET_MAX; k++)
            used = used || (s->e[k].used && s->e[k].f.virtual_id == vid);
        if (!used)
            return vid;
    }
}

int fm_set_group(fm_set_t *s, act_core_t *c, const char *name, int structure, int tmpl, int n, const int *ids,
                 double spacing, char *why, size_t len)
{
    fm_formation_t f;
    fm_init(&f, name, structure, next_virtual_id(s));
    fm_robots_t rob;
    robots_of(s, c, &rob);
    char r[160];
    fm_pose_t virt, poses[FM_MAX_MEMBERS];
    if (n < FM_MIN_MEMBERS || n > FM_MAX_MEMBERS)
        return refuse(s, c, why, len, "'%s': a formation has 2..15 members, not %d", f.name, n);
    for (int i = 0; i < n; i++) {
        if (ids[i] < 0 || ids[i] >= FM_MAX_OBJECTS || !rob.valid[ids[i]])
            return refuse(s, c, why, len, "'%s': robot %d is not seen", f.name, ids[i]);
        poses[i] = (fm_pose_t){rob.pose[ids[i]].x, rob.pose[ids[i]].y, rob.pose[ids[i]].phi};
    }
    if (tmpl < 0) {
        if (fm_base_from_poses(&f, n, ids, poses, 0, &virt, r, sizeof r))
            return refuse(s, c, why, len, "'%s': %s", f.name, r);
    } else {
        if (fm_base_from_template(&f, tmpl, n, ids, spacing, r, sizeof r))
            return refuse(s, c, why, len, "'%s': %s", f.name, r);
        fm_robots_t seen = rob;
        fm_pivot(&f, &seen, &virt.x, &virt.y);
        virt.phi = 0;
    }
    fm_bonds_for_structure(&f);
    return fm_set_define(s, c, &f, &virt, why, len);
}

int fm_set_dissolve(fm_set_t *s, act_core_t *c, int vid)
{
    fm_entry_t *e = fm_set_find(s, vid);
    if (!e)
        return -1;
    for (int i = 0; i < e->f.n; i++)
        if (e->f.id[i] < FM_VIRTUAL_ID0)
            act_core_clear_action(c, e->f.id[i]);
    for (int k = 0; k < FM_SET_MAX; k++) /* its formations stand where they are */
        if (s->e[k].used && s->e[k].parent == vid) {
            s->e[k].parent = -1;
            s->e[k].m.virt.vx = s->e[k].m.virt.vy = s->e[k].m.virt.omega = 0;
            s->e[k].changed = true;
        }
    e->used = false;
    return 0;
}

int fm_set_move(fm_set_t *s, act_core_t *c, int vid, const act_action_t *a, const act_path_t *points, char *why,
                size_t len)
{
    fm_entry_t *e = fm_set_find(s, vid);
    if (!e)
        return refuse(s, c, why, len, "no formation with virtual id %d", vid);
    if (e->parent >= 0)
        return refuse(s, c, why, len, "'%s' moves with formation %d, of which it is a member", e->f.name, e->parent);
    if (a->code != XB_ROBOT_ACTION_T_ACTION_GOTO && a->code != XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH &&
        a->code != XB_ROBOT_ACTION_T_ACTION_STOP)
        return refuse(s, c, why, len, "'%s': the virtual object takes GOTO, FOLLOW_PATH and STOP, not %s", e->f.name,
                      act_action_name(a->code));
    if (a->code == XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH && (!points || points->n < 2))
        return refuse(s, c, why, len, "'%s': FOLLOW_PATH without points", e->f.name);
    e->changed = true;
    if (e->f.structure == FM_LINE) { /* the head's own action */
        act_core_set_action(c, e->f.id[0], a, points);
        return 0;
    }
    e->move = a->code == XB_ROBOT_ACTION_T_ACTION_GOTO ? FM_MOVE_GOTO
              : a->code == XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH ? FM_MOVE_PATH
                                                               : FM_MOVE_NONE;
    e->gx = a->tx, e->gy = a->ty, e->gphi = a->tphi;
    if (e->move == FM_MOVE_PATH) {
        act_path_set(&e->path, points->x, points->y, points->n, 0.05);
        e->path_s = act_path_project(&e->path, (act_xy_t){e->m.virt.x, e->m.virt.y}, 0, 0.5);
        e->path_v = 0;
        e->path_speed = act_param(a, 1, e->f.speed);
        e->gphi = e->m.virt.phi;
    }
    return 0;
}

int fm_set_on_action(fm_set_t *s, act_core_t *c, const xb_robot_action_t *r)
{
    act_action_t a = {0};
    a.code = r->action;
    a.tx = r->target_x, a.ty = r->target_y, a.tphi = r->target_phi;
    a.n_params = r->num_params < ACT_MAX_PARAMS ? r->num_params : ACT_MAX_PARAMS;
    if (a.n_params > 0 && r->params)
        memcpy(a.p, r->params, sizeof(double) * (size_t)a.n_params);
    act_path_t pts = {0};
    const act_path_t *points = NULL;
    if (r->action == XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH) {
        const int src = r->num_params > 0 && r->params ? (int)r->params[0] : 0;
        if (src == 2) {
            points = &c->drawn;
        } else if (src == 0 && r->num_params >= 8 && (r->num_params - 4) % 2 == 0) {
            const int n = (r->num_params - 4) / 2;
            double *x = malloc(sizeof(double) * (size_t)n), *y = malloc(sizeof(double) * (size_t)n);
            for (int i = 0; x && y && i < n; i++)
                x[i] = r->params[4 + 2 * i], y[i] = r->params[5 + 2 * i];
            if (x && y)
                act_path_set(&pts, x, y, n, 0);
            free(x);
            free(y);
            points = &pts;
        }
    }
    const int rc = fm_set_move(s, c, r->id, &a, points, NULL, 0);
    act_path_free(&pts);
    return rc ? 1 : 0;
}

static int structure_of(const char *name, int *tmpl)
{
    static const char *const st[] = {"block", "line", "rout"};
    static const char *const tp[] = {"line", "wedge", "circle", "grid"};
    *tmpl = -1;
    const char *colon = name ? strchr(name, ':') : NULL;
    const size_t n = name ? (colon ? (size_t)(colon - name) : strlen(name)) : 0;
    int structure = -1;
    for (int i = 0; i < 3; i++)
        if (n == strlen(st[i]) && strncasecmp(name, st[i], n) == 0)
            structure = i;
    if (colon) {
        for (int i = 0; i < 4; i++)
            if (strcasecmp(colon + 1, tp[i]) == 0)
                *tmpl = i;
        if (*tmpl < 0)
            return -1;
    }
    return structure;
}

/* The formation a KIND_FORMATION_MOVE means: by name, else by its first member. */
static fm_entry_t *move_target(fm_set_t *s, const xb_user_cmd_t *m)
{
    fm_entry_t *e = fm_set_find_name(s, m->name);
    for (int i = 0; !e && i < m->num_ids && m->ids; i++)
        e = m->ids[i] >= FM_VIRTUAL_ID0 ? fm_set_find(s, m->ids[i]) : fm_set_of_member(s, m->ids[i], NULL);
    return e;
}

/* KIND_FORMATION with a file's name: the stored formation, for the
 * selected robots (in its members' order) when as many are selected. */
static int from_file(fm_set_t *s, act_core_t *c, const xb_user_cmd_t *m)
{
    const char *name = m->name ? m->name : "";
    if (!s->dir[0] || !name[0] || strchr(name, '/') || name[0] == '.')
        return refuse(s, c, NULL, 0, "USER: unknown structure '%s' (block, line, rout[:template], or a file name)",
                      name) ? 1 : 0;
    char path[400], why[240];
    snprintf(path, sizeof path, "%s/%s.cfg", s->dir, name);
    fm_formation_t f;
    if (fm_file_load(path, &f, why, sizeof why))
        return refuse(s, c, NULL, 0, "USER: %s", why) ? 1 : 0;
    if (m->num_ids == f.n) { /* the selected robots take the stored places */
        int map[FM_MAX_OBJECTS];
        for (int i = 0; i < FM_MAX_OBJECTS; i++)
            map[i] = i;
        for (int i = 0; i < f.n; i++)
            map[f.id[i]] = m->ids[i] >= 0 ? m->ids[i] : f.id[i];
        for (int i = 0; i < f.n; i++) {
            f.id[i] = map[f.id[i]];
            if (f.bond[i].ref_kind != FM_REF_VIRTUAL)
                f.bond[i].ref_id = map[f.bond[i].ref_id];
        }
        if (f.pivot == FM_PIVOT_MEMBER)
            f.pivot_member = map[f.pivot_member];
    }
    for (int i = 0; i < f.n; i++) { /* the newer grouping wins */
        fm_entry_t *o = fm_set_of_member(s, f.id[i], NULL);
        if (o)
            fm_set_dissolve(s, c, o->f.virtual_id);
    }
    if (fm_set_find(s, f.virtual_id))
        f.virtual_id = next_virtual_id(s);
    return fm_set_define(s, c, &f, NULL, NULL, 0) ? 1 : 0;
}

int fm_set_on_user(fm_set_t *s, act_core_t *c, const xb_user_cmd_t *m)
{
    if (m->num_ids < 0 || m->num_ids > 32 || (m->num_ids > 0 && !m->ids))
        return refuse(s, c, NULL, 0, "USER: %d selected ids", m->num_ids) ? 1 : 0;
    if (!isfinite(m->target_x) || !isfinite(m->target_y) || !isfinite(m->target_phi))
        return refuse(s, c, NULL, 0, "USER: target not finite") ? 1 : 0;
    if (m->kind == XB_USER_CMD_T_KIND_FORMATION_MOVE) {
        fm_entry_t *e = move_target(s, m);
        if (!e)
            return refuse(s, c, NULL, 0, "USER: no formation '%s' of these robots to move", m->name ? m->name : "")
                       ? 1 : 0;
        act_action_t a = {0};
        a.code = XB_ROBOT_ACTION_T_ACTION_GOTO;
        a.tx = m->target_x, a.ty = m->target_y, a.tphi = m->target_phi;
        return fm_set_move(s, c, e->f.virtual_id, &a, NULL, NULL, 0) ? 1 : 0;
    }
    /* KIND_GROUP / KIND_FORMATION: these robots as a formation (a member of
     * another formation leaves it first: the newer grouping wins) */
    int tmpl = -1, structure = m->kind == XB_USER_CMD_T_KIND_GROUP ? FM_BLOCK : structure_of(m->name, &tmpl);
    if (structure < 0)
        return from_file(s, c, m);
    int ids[32];
    for (int i = 0; i < m->num_ids; i++) {
        ids[i] = m->ids[i];
        fm_entry_t *o = ids[i] >= 0 ? fm_set_of_member(s, ids[i], NULL) : NULL;
        if (o)
            fm_set_dissolve(s, c, o->f.virtual_id);
    }
    char name[32];
    snprintf(name, sizeof name, "%s-%d", structure == FM_BLOCK ? "block" : structure == FM_LINE ? "line" : "rout",
             next_virtual_id(s));
    return fm_set_group(s, c, name, structure, tmpl, m->num_ids, ids, 0.4, NULL, 0) ? 1 : 0;
}

/* Block and rout: the virtual object's own motion, dt of its time. */
static void virtual_step(fm_entry_t *e, double dt)
{
    fm_state_t *v = &e->m.virt;
    const fm_formation_t *f = &e->f;
    double rmax = 0.1;
    for (int i = 0; i < f->n; i++)
        rmax = fmax(rmax, hypot(f->base[i].x, f->base[i].y));
    const double vt = 0.6 * f->speed, wt = fmin(f->omega, 0.4 * f->speed / rmax); /* members within speed */
    double vx = 0, vy = 0;
    if (e->move == FM_MOVE_GOTO) {
        act_bb2_t b;
        act_xy_t p, vel;
        act_bb2_plan(&b, (act_xy_t){v->x, v->y}, (act_xy_t){v->vx, v->vy}, (act_xy_t){e->gx, e->gy}, vt, f->accel);
        act_bb2_state(&b, dt, &p, &vel);
        v->x = p.x, v->y = p.y, vx = vel.x, vy = vel.y;
    } else if (e->move == FM_MOVE_PATH) {
        const double left = e->path.n ? e->path.s[e->path.n - 1] - e->path_s : 0;
        const double vmax = fmin(e->path_speed, sqrt(2 * f->accel * fmax(left, 0)));
        e->path_v = fmin(e->path_v + f->accel * dt, vmax);
        e->path_s += e->path_v * dt;
        act_xy_t p, tan;
        act_path_at(&e->path, e->path_s, &p, &tan);
        vx = (p.x - v->x) / fmax(dt, 1e-3), vy = (p.y - v->y) / fmax(dt, 1e-3);
        v->x = p.x, v->y = p.y;
        if (left <= 1e-3 && e->path_v < 1e-3)
            e->move = FM_MOVE_NONE;
    }
    double phi = v->phi, w = 0;
    if (e->move == FM_MOVE_GOTO) {
        act_bb1_t r;
        const double target = v->phi + fm_wrap(e->gphi - v->phi);
        act_bb1_plan(&r, v->phi, v->omega, target, wt, 2 * wt);
        act_bb1_state(&r, dt, &phi, &w);
    }
    v->phi = fm_wrap(phi);
    v->vx = vx, v->vy = vy, v->omega = w;
}

/* The leash: how far the members are behind their masks sets the virtual
 * object's time rate (members not seen do not hold it). */
static double leash(const fm_entry_t *e, const fm_robots_t *r)
{
    double worst = 0;
    for (int i = 0; i < e->f.n; i++) {
        const int id = e->f.id[i];
        if (r->valid[id])
            worst = fmax(worst, hypot(r->pose[id].x - e->m.mask[i].x, r->pose[id].y - e->m.mask[i].y));
    }
    return fmin(fmax((0.25 - worst) / (0.25 - 0.08), 0), 1);
}

static int obstacles_of(const act_core_t *c, const fm_entry_t *e, fm_obstacle_t *obs)
{
    int n = 0;
    for (int team = 0; team < ACT_TEAMS; team++)
        for (int id = 0; id < ACT_IDS; id++) {
            const act_body_t *b = &c->world.robot[team][id];
            if (!b->valid || (team == c->team && fm_member_index(&e->f, id) >= 0))
                continue;
            obs[n++] = (fm_obstacle_t){b->x, b->y, b->vx, b->vy, c->cfg.robot.radius};
        }
    return n;
}

/* The slowest robot of e and of the formations in it holds e's virtual object. */
static double tree_leash(const fm_set_t *s, const fm_entry_t *e, const fm_robots_t *r, int depth)
{
    double k = leash(e, r);
    for (int j = 0; depth < FM_SET_MAX && j < FM_SET_MAX; j++)
        if (s->e[j].used && s->e[j].parent == e->f.virtual_id)
            k = fmin(k, tree_leash(s, &s->e[j], r, depth + 1));
    return k;
}

/* One formation's frame: its virtual object (its own motion, its head, or
 * its mask in the parent), then its masks. */
static void frame_of(fm_set_t *s, act_core_t *c, fm_entry_t *e, const fm_robots_t *rob)
{
    const double dt = fmin(fmax((c->world.t - e->t_last) * 1e-6, 0), 0.1);
    e->t_last = c->world.t;
    if (e->f.structure == FM_LINE) {
        const int head = e->f.id[0];
        if (rob->valid[head]) /* the head missing: the line stands where it is */
            e->m.virt = rob->pose[head];
        fm_line_masks(&e->f, &e->m, dt);
        return;
    }
    const fm_entry_t *parent = e->parent >= 0 ? fm_set_find(s, e->parent) : NULL;
    const int in_parent = parent ? fm_member_index(&parent->f, e->f.virtual_id) : -1;
    if (in_parent >= 0) {
        e->m.virt = parent->m.mask[in_parent]; /* Abb. 4.13: the formation is the parent's member */
    } else {
        const int prev_move = e->move;
        e->scale = tree_leash(s, e, rob, 0);
        virtual_step(e, dt * e->scale);
        e->m.virt.vx *= e->scale, e->m.virt.vy *= e->scale, e->m.virt.omega *= e->scale;
        if (e->move == FM_MOVE_GOTO && hypot(e->m.virt.x - e->gx, e->m.virt.y - e->gy) < 1e-4 &&
            fabs(fm_wrap(e->m.virt.phi - e->gphi)) < 1e-4 && hypot(e->m.virt.vx, e->m.virt.vy) < 1e-4)
            e->move = FM_MOVE_NONE;
        if (e->move != prev_move)
            e->changed = true;
    }
    if (e->f.structure == FM_ROUT) {
        fm_obstacle_t obs[2 * ACT_IDS];
        const int n = obstacles_of(c, e, obs);
        fm_rout_step(&e->f, &e->m, rob, obs, n, c->cfg.robot.radius, dt);
    } else {
        fm_masks_from_bonds(&e->f, &e->m.virt, rob, e->m.mask);
    }
}

void fm_set_frame(fm_set_t *s, act_core_t *c)
{
    fm_robots_t rob;
    robots_of(s, c, &rob);
    bool done[FM_SET_MAX] = {false};
    /* the outermost formations first, then the ones in them */
    for (int pass = 0; pass < FM_SET_MAX; pass++)
        for (int k = 0; k < FM_SET_MAX; k++) {
            fm_entry_t *e = &s->e[k];
            if (!e->used || done[k])
                continue;
            bool parent_done = e->parent < 0;
            for (int j = 0; j < FM_SET_MAX && !parent_done; j++)
                parent_done = s->e[j].used && s->e[j].f.virtual_id == e->parent && done[j];
            if (!parent_done && fm_set_find(s, e->parent))
                continue;
            frame_of(s, c, e, &rob);
            done[k] = true;
        }
}

bool fm_set_mask(const fm_set_t *s, int id, fm_state_t *mask, uint16_t *mates)
{
    fm_entry_t *e = fm_set_of_member((fm_set_t *)s, id, NULL);
    if (!e || !e->m.valid)
        return false;
    const int i = fm_member_index(&e->f, id);
    *mask = e->m.mask[i];
    *mates = 0;
    for (int j = 0; j < e->f.n; j++)
        if (j != i)
            *mates |= (uint16_t)(1u << e->f.id[j]);
    return true;
}

bool fm_set_message(fm_set_t *s, int k, int64_t now, bool force, xb_formation_t *msg)
{
    fm_entry_t *e = &s->e[k];
    if (!e->used || !(force || e->changed || now - e->pub_t >= 100000))
        return false;
    e->changed = false;
    e->pub_t = now;
    for (int i = 0; i < e->f.n; i++) {
        const fm_bond_t *b = &e->f.bond[e->f.structure == FM_ROUT ? e->m.place[i] : i];
        const fm_state_t *m = &e->m.mask[i];
        s->bonds[i] = (xb_formation_bond_t){
            .id = (int8_t)e->f.id[i],
            .ref_id = (int8_t)(b->ref_kind == FM_REF_VIRTUAL ? -1 : b->ref_id),
            .angle = b->angle,
            .distance = b->distance,
            .orientation = b->orientation,
            .free_mask = (int8_t)(b->free | (b->ref_kind == FM_REF_MEMBER ? 8 : 0)),
            .mask_x = m->x,
            .mask_y = m->y,
            .mask_phi = m->phi};
    }
    *msg = (xb_formation_t){.utime = now,
                            .seq = s->seq++,
                            .team = (int8_t)s->team,
                            .name = e->f.name,
                            .structure = (int8_t)e->f.structure,
                            .parent_id = (int8_t)e->parent,
                            .virtual_id = (int8_t)e->f.virtual_id,
                            .x = e->m.virt.x,
                            .y = e->m.virt.y,
                            .phi = e->m.virt.phi,
                            .num_bonds = e->f.n,
                            .bonds = s->bonds};
    return true;
}
