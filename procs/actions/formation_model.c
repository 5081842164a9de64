/* The formation model (formation_model.h): base constellations, bonds,
 * pivot, validation and the masks of bond-based structures. */
#include "formation_model.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846

double fm_wrap(double a) { return remainder(a, 2 * PI); }

static int fail(char *why, size_t len, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int fail(char *why, size_t len, const char *fmt, ...)
{
    if (why && len) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(why, len, fmt, ap);
        va_end(ap);
    }
    return -1;
}

void fm_init(fm_formation_t *f, const char *name, int structure, int virtual_id)
{
    memset(f, 0, sizeof *f);
    snprintf(f->name, sizeof f->name, "%s", name ? name : "formation");
    f->structure = structure;
    f->virtual_id = virtual_id;
    f->pivot = FM_PIVOT_CENTROID;
    f->pivot_member = -1;
    f->tmpl = -1;
    f->spacing = 0.4;
    f->drift_speed = 0.6;
    f->limit = 0.8;
    f->clearance = 0.15;
    f->lag = 0.25;
    f->speed = 1.0;
    f->accel = 1.5;
    f->omega = 1.5;
}

int fm_member_index(const fm_formation_t *f, int id)
{
    for (int i = 0; i < f->n; i++)
        if (f->id[i] == id)
            return i;
    return -1;
}

static int check_ids(const fm_formation_t *f, int n, const int *ids, char *why, size_t len)
{
    (void)f;
    if (n < FM_MIN_MEMBERS || n > FM_MAX_MEMBERS)
        return fail(why, len, "a formation has 2..15 members, not %d", n);
    for (int i = 0; i < n; i++) {
        if (ids[i] < 0 || ids[i] >= FM_MAX_OBJECTS)
            return fail(why, len, "member id %d out of range 0..127 (16.. virtual objects)", ids[i]);
        for (int j = 0; j < i; j++)
            if (ids[j] == ids[i])
                return fail(why, len, "robot %d is named twice", ids[i]);
    }
    return 0;
}

/* Pivot of n points (x, y) by the formation's rule. */
static void pivot_of(const fm_formation_t *f, int n, const int *ids, const double *x, const double *y, double *px,
                     double *py)
{
    double sx = 0, sy = 0, x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int i = 0; i < n; i++) {
        if (f->pivot == FM_PIVOT_MEMBER && ids[i] == f->pivot_member) {
            *px = x[i], *py = y[i];
            return;
        }
        sx += x[i], sy += y[i]; /* eq. 4.3: the arithmetic mean */
        x0 = fmin(x0, x[i]), x1 = fmax(x1, x[i]), y0 = fmin(y0, y[i]), y1 = fmax(y1, y[i]);
    }
    if (f->pivot == FM_PIVOT_BBOX && n > 0) {
        *px = 0.5 * (x0 + x1), *py = 0.5 * (y0 + y1);
    } else {
        *px = n ? sx / n : 0, *py = n ? sy / n : 0;
    }
}

int fm_base_from_poses(fm_formation_t *f, int n, const int *ids, const fm_pose_t *poses, double phi, fm_pose_t *virt,
                       char *why, size_t whylen)
{
    if (check_ids(f, n, ids, why, whylen))
        return -1;
    double x[FM_MAX_MEMBERS] = {0}, y[FM_MAX_MEMBERS] = {0}, px, py;
    for (int i = 0; i < n; i++) {
        if (!isfinite(poses[i].x) || !isfinite(poses[i].y) || !isfinite(poses[i].phi))
            return fail(why, whylen, "robot %d: pose not finite", ids[i]);
        x[i] = poses[i].x, y[i] = poses[i].y;
    }
    if (f->pivot == FM_PIVOT_MEMBER) {
        bool found = false;
        for (int i = 0; i < n; i++)
            found = found || ids[i] == f->pivot_member;
        if (!found)
            return fail(why, whylen, "pivot robot %d is not a member", f->pivot_member);
    }
    pivot_of(f, n, ids, x, y, &px, &py);
    const double c = cos(phi), s = sin(phi);
    f->n = n;
    for (int i = 0; i < n; i++) {
        const double dx = x[i] - px, dy = y[i] - py;
        f->id[i] = ids[i];
        f->base[i] = (fm_pose_t){c * dx + s * dy, -s * dx + c * dy, fm_wrap(poses[i].phi - phi)};
    }
    *virt = (fm_pose_t){px, py, phi};
    return 0;
}

int fm_base_from_template(fm_formation_t *f, int tmpl, int n, const int *ids, double spacing, char *why,
                          size_t whylen)
{
    if (check_ids(f, n, ids, why, whylen))
        return -1;
    if (!(spacing > 0.2) || spacing > 3)
        return fail(why, whylen, "template spacing %.3f m: 0.2..3 m", spacing);
    double x[FM_MAX_MEMBERS], y[FM_MAX_MEMBERS];
    const int cols = (int)ceil(sqrt((double)n));
    for (int i = 0; i < n; i++) {
        switch (tmpl) {
        case FM_TEMPLATE_LINE:
            x[i] = -i * spacing, y[i] = 0;
            break;
        case FM_TEMPLATE_WEDGE: { /* head in front, then left and right behind on 45 degree arms */
            const int row = (i + 1) / 2, side = i % 2 ? 1 : -1;
            x[i] = -row * spacing * M_SQRT1_2, y[i] = side * row * spacing * M_SQRT1_2;
            break;
        }
        case FM_TEMPLATE_CIRCLE: { /* neighbours `spacing` apart on the circle */
            const double r = spacing / (2 * sin(PI / n)), a = 2 * PI * i / n;
            x[i] = r * cos(a), y[i] = r * sin(a);
            break;
        }
        case FM_TEMPLATE_GRID:
            x[i] = -(i / cols) * spacing, y[i] = (i % cols) * spacing;
            break;
        default:
            return fail(why, whylen, "unknown template %d", tmpl);
        }
    }
    double px, py;
    pivot_of(f, n, ids, x, y, &px, &py);
    f->n = n;
    for (int i = 0; i < n; i++) {
        f->id[i] = ids[i];
        f->base[i] = (fm_pose_t){x[i] - px, y[i] - py, 0};
    }
    if (tmpl == FM_TEMPLATE_LINE)
        f->spacing = spacing;
    f->tmpl = tmpl;
    return 0;
}

/* Squared way of the robot id to base place k. */
static double way2(const fm_formation_t *f, const fm_pose_t *v, const fm_robots_t *r, int id, int k)
{
    if (!r->valid[id])
        return 0;
    const double c = cos(v->phi), s = sin(v->phi);
    const double x = v->x + c * f->base[k].x - s * f->base[k].y, y = v->y + s * f->base[k].x + c * f->base[k].y;
    return (r->pose[id].x - x) * (r->pose[id].x - x) + (r->pose[id].y - y) * (r->pose[id].y - y);
}

void fm_assign_places(fm_formation_t *f, const fm_pose_t *virt, const fm_robots_t *r)
{
    if (f->tmpl < 0 || f->structure == FM_LINE)
        return;
    for (int i = 0; i < f->n; i++)
        if (f->bond[i].ref_kind != FM_REF_VIRTUAL || f->id[i] >= FM_MAX_OBJECTS)
            return;
    for (bool better = true; better;) {
        better = false;
        for (int i = 0; i < f->n; i++)
            for (int j = i + 1; j < f->n; j++) {
                const double now = way2(f, virt, r, f->id[i], i) + way2(f, virt, r, f->id[j], j);
                const double swapped = way2(f, virt, r, f->id[j], i) + way2(f, virt, r, f->id[i], j);
                if (swapped < now - 1e-9) {
                    const int t = f->id[i];
                    f->id[i] = f->id[j], f->id[j] = t;
                    better = true;
                }
            }
    }
}

static void bond_to(fm_bond_t *b, int kind, int ref_id, double rx, double ry, double rphi, const fm_pose_t *p,
                    unsigned free_bits)
{
    const double dx = p->x - rx, dy = p->y - ry;
    b->ref_kind = kind;
    b->ref_id = ref_id;
    b->distance = hypot(dx, dy);
    b->angle = b->distance > 1e-9 ? fm_wrap(atan2(dy, dx) - rphi) : 0;
    b->orientation = fm_wrap(p->phi - rphi);
    b->free = free_bits;
}

void fm_bonds_for_structure(fm_formation_t *f)
{
    if (f->structure == FM_LINE && f->n > 0) {
        /* the head leads: it is the virtual object (Tab. 4.3 "Einzelobjekt") */
        const fm_pose_t head = f->base[0];
        for (int i = 0; i < f->n; i++)
            f->base[i].x -= head.x, f->base[i].y -= head.y;
        f->pivot = FM_PIVOT_MEMBER;
        f->pivot_member = f->id[0];
        bond_to(&f->bond[0], FM_REF_VIRTUAL, -1, 0, 0, 0, &f->base[0], 0);
        for (int i = 1; i < f->n; i++) {
            const fm_pose_t *p = &f->base[i - 1];
            bond_to(&f->bond[i], FM_REF_MASK, f->id[i - 1], p->x, p->y, p->phi, &f->base[i],
                    FM_FREE_ANGLE | FM_FREE_ORIENTATION);
            f->spacing = f->bond[i].distance; /* the last: the file's or template's spacing */
        }
        return;
    }
    const unsigned free_bits = f->structure == FM_ROUT ? FM_FREE_ANGLE | FM_FREE_DISTANCE | FM_FREE_ORIENTATION : 0;
    for (int i = 0; i < f->n; i++)
        bond_to(&f->bond[i], FM_REF_VIRTUAL, -1, 0, 0, 0, &f->base[i], free_bits);
}

int fm_bond_order(const fm_formation_t *f, int *order)
{
    int state[FM_MAX_MEMBERS] = {0}, k = 0; /* 0 open, 2 placed */
    for (int pass = 0; pass < f->n && k < f->n; pass++)
        for (int i = 0; i < f->n; i++) {
            if (state[i])
                continue;
            const fm_bond_t *b = &f->bond[i];
            const int r = b->ref_kind == FM_REF_VIRTUAL ? -1 : fm_member_index(f, b->ref_id);
            if (b->ref_kind != FM_REF_VIRTUAL && r < 0)
                return -1;
            if (r < 0 || state[r]) {
                state[i] = 2;
                order[k++] = i;
            }
        }
    return k == f->n ? 0 : -1;
}

int fm_validate(const fm_formation_t *f, char *why, size_t len)
{
    if (check_ids(f, f->n, f->id, why, len))
        return -1;
    if (f->virtual_id < FM_VIRTUAL_ID0 || f->virtual_id > 127)
        return fail(why, len, "virtual id %d: 16..127 (0..15 are robots)", f->virtual_id);
    if (fm_member_index(f, f->virtual_id) >= 0)
        return fail(why, len, "formation %d is a member of itself", f->virtual_id);
    if (f->structure < FM_BLOCK || f->structure > FM_ROUT)
        return fail(why, len, "unknown structure %d", f->structure);
    if (f->pivot < FM_PIVOT_CENTROID || f->pivot > FM_PIVOT_MEMBER ||
        (f->pivot == FM_PIVOT_MEMBER && fm_member_index(f, f->pivot_member) < 0))
        return fail(why, len, "pivot robot %d is not a member", f->pivot_member);
    const double params[] = {f->spacing, f->drift_speed, f->limit, f->lag, f->speed, f->accel, f->omega};
    for (size_t i = 0; i < sizeof params / sizeof params[0]; i++)
        if (!(params[i] > 0) || params[i] > 10)
            return fail(why, len, "parameter %zu (spacing, drift, limit, lag, speed, accel, omega) %.3f: 0..10", i,
                        params[i]);
    if (!(f->clearance >= 0) || f->clearance > 1)
        return fail(why, len, "clearance %.3f m: 0..1", f->clearance);
    for (int i = 0; i < f->n; i++) {
        const fm_bond_t *b = &f->bond[i];
        const fm_pose_t *p = &f->base[i];
        if (!isfinite(p->x) || !isfinite(p->y) || !isfinite(p->phi) || fabs(p->x) > 20 || fabs(p->y) > 20)
            return fail(why, len, "robot %d: base place not finite or off the field", f->id[i]);
        if (!isfinite(b->angle) || !isfinite(b->orientation) || !(b->distance >= 0) || b->distance > 20 ||
            b->free > 7)
            return fail(why, len, "robot %d: bond values out of range", f->id[i]);
        if (b->ref_kind < FM_REF_VIRTUAL || b->ref_kind > FM_REF_MASK)
            return fail(why, len, "robot %d: unknown reference kind %d", f->id[i], b->ref_kind);
        if (b->ref_kind != FM_REF_VIRTUAL) {
            if (b->ref_id == f->id[i])
                return fail(why, len, "robot %d is bound to itself", f->id[i]);
            if (fm_member_index(f, b->ref_id) < 0)
                return fail(why, len, "robot %d: bond to robot %d, which is not a member", f->id[i], b->ref_id);
        }
    }
    int order[FM_MAX_MEMBERS];
    if (fm_bond_order(f, order))
        return fail(why, len, "the bonds' references form a cycle");
    return 0;
}

bool fm_pivot(const fm_formation_t *f, const fm_robots_t *r, double *x, double *y)
{
    double px[FM_MAX_MEMBERS], py[FM_MAX_MEMBERS];
    int ids[FM_MAX_MEMBERS], n = 0;
    for (int i = 0; i < f->n; i++) {
        const int id = f->id[i];
        if (id < 0 || id >= FM_MAX_OBJECTS || !r->valid[id])
            continue;
        if (f->pivot == FM_PIVOT_MEMBER && id != f->pivot_member)
            continue;
        ids[n] = id, px[n] = r->pose[id].x, py[n] = r->pose[id].y;
        n++;
    }
    if (!n)
        return false;
    pivot_of(f, n, ids, px, py, x, y);
    return true;
}

fm_state_t fm_bond_apply(const fm_bond_t *b, const fm_state_t *ref, const fm_state_t *now)
{
    double angle = b->angle, dist = b->distance, orient = b->orientation;
    if (now) {
        const double dx = now->x - ref->x, dy = now->y - ref->y;
        if (b->free & FM_FREE_ANGLE && hypot(dx, dy) > 1e-6)
            angle = atan2(dy, dx) - ref->phi;
        if (b->free & FM_FREE_DISTANCE)
            dist = hypot(dx, dy);
        if (b->free & FM_FREE_ORIENTATION)
            orient = now->phi - ref->phi;
    }
    const double a = ref->phi + angle, ox = dist * cos(a), oy = dist * sin(a);
    /* rigid with the reference: v = v_ref + omega x r */
    return (fm_state_t){ref->x + ox,           ref->y + oy,           fm_wrap(ref->phi + orient),
                        ref->vx - ref->omega * oy, ref->vy + ref->omega * ox, ref->omega};
}

void fm_masks_from_bonds(const fm_formation_t *f, const fm_state_t *virt, const fm_robots_t *r, fm_state_t *mask)
{
    int order[FM_MAX_MEMBERS];
    if (fm_bond_order(f, order))
        return; /* refused by fm_validate before it gets here */
    for (int k = 0; k < f->n; k++) {
        const int i = order[k];
        const fm_bond_t *b = &f->bond[i];
        const int j = b->ref_kind == FM_REF_VIRTUAL ? -1 : fm_member_index(f, b->ref_id);
        const fm_state_t *ref = virt;
        if (b->ref_kind == FM_REF_MASK)
            ref = &mask[j];
        else if (b->ref_kind == FM_REF_MEMBER)
            ref = r->valid[f->id[j]] ? &r->pose[f->id[j]] : &mask[j]; /* not seen: its mask stands in */
        const fm_state_t *now = r->valid[f->id[i]] ? &r->pose[f->id[i]] : NULL;
        mask[i] = fm_bond_apply(b, ref, now);
    }
}
