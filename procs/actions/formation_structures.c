/* Line and rout masks (formation_structures.h). */
#include "formation_structures.h"

#include <math.h>
#include <string.h>

static void set_velocity(fm_state_t *m, double x, double y, double phi, double dt)
{
    /* low-passed finite difference: the masks move smoothly, the trace is noisy */
    if (dt > 1e-4) {
        const double k = 0.5;
        m->vx += k * ((x - m->x) / dt - m->vx);
        m->vy += k * ((y - m->y) / dt - m->vy);
        m->omega += k * (fm_wrap(phi - m->phi) / dt - m->omega);
    }
    m->x = x, m->y = y, m->phi = phi;
}

void fm_trace_push(fm_trace_t *t, double x, double y)
{
    if (t->n > 0) {
        const double d = hypot(x - t->x[t->n - 1], y - t->y[t->n - 1]);
        if (d < FM_TRACE_STEP)
            return;
        if (t->n == FM_PATH_MAX) {
            const int keep = FM_PATH_MAX / 2;
            memmove(t->x, t->x + t->n - keep, sizeof(double) * keep);
            memmove(t->y, t->y + t->n - keep, sizeof(double) * keep);
            memmove(t->s, t->s + t->n - keep, sizeof(double) * keep);
            t->n = keep;
        }
        t->s[t->n] = t->s[t->n - 1] + d;
    } else {
        t->s[0] = 0;
    }
    t->x[t->n] = x, t->y[t->n] = y;
    t->n++;
}

void fm_trace_at(const fm_trace_t *t, double s, double *x, double *y, double *phi)
{
    if (t->n == 0) {
        *x = *y = *phi = 0;
        return;
    }
    int i = 1;
    while (i < t->n - 1 && t->s[i] < s)
        i++;
    if (t->n == 1) {
        *x = t->x[0], *y = t->y[0], *phi = 0;
        return;
    }
    const double ds = t->s[i] - t->s[i - 1];
    double u = ds > 1e-9 ? (s - t->s[i - 1]) / ds : 1;
    u = fmin(fmax(u, 0), 1);
    *x = t->x[i - 1] + u * (t->x[i] - t->x[i - 1]);
    *y = t->y[i - 1] + u * (t->y[i] - t->y[i - 1]);
    /* heading over ~60 mm of trace, so one noisy point does not turn the mask */
    int a = i - 1, b = i;
    while (a > 0 && t->s[i - 1] - t->s[a] < 0.03)
        a--;
    while (b < t->n - 1 && t->s[b] - t->s[i] < 0.03)
        b++;
    *phi = atan2(t->y[b] - t->y[a], t->x[b] - t->x[a]);
}

void fm_line_start(const fm_formation_t *f, const fm_pose_t *head, fm_masks_t *m)
{
    memset(&m->trace, 0, sizeof m->trace);
    const double c = cos(head->phi), s = sin(head->phi);
    /* from the tail to the head, resampled every step */
    for (int i = f->n - 1; i > 0; i--) {
        const fm_pose_t *a = &f->base[i], *b = &f->base[i - 1];
        const double len = hypot(b->x - a->x, b->y - a->y);
        const int k = (int)ceil(len / FM_TRACE_STEP);
        for (int j = 0; j < k; j++) {
            const double u = (double)j / k, lx = a->x + u * (b->x - a->x), ly = a->y + u * (b->y - a->y);
            fm_trace_push(&m->trace, head->x + c * lx - s * ly, head->y + s * lx + c * ly);
        }
    }
    fm_trace_push(&m->trace, head->x, head->y);
    m->mask[0] = (fm_state_t){head->x, head->y, head->phi, 0, 0, 0};
    m->trace_s[f->n - 1] = 0; /* arc lengths of the places along the seeded trace */
    for (int i = f->n - 1; i > 0; i--)
        m->trace_s[i - 1] = m->trace_s[i] + hypot(f->base[i - 1].x - f->base[i].x, f->base[i - 1].y - f->base[i].y);
    for (int i = 1; i < f->n; i++) {
        const fm_pose_t *p = &f->base[i];
        m->mask[i] = (fm_state_t){head->x + c * p->x - s * p->y, head->y + s * p->x + c * p->y,
                                  fm_wrap(head->phi + p->phi), 0, 0, 0};
        m->trace_v[i] = 0;
    }
    m->valid = true;
}

/* Arc length on the trace, searched back from s_from, where the straight
 * distance to (px, py) first reaches d; -1 if the trace is not long enough. */
static double back_along(const fm_trace_t *t, double s_from, double px, double py, double d)
{
    int i = t->n - 1;
    while (i > 0 && t->s[i] > s_from)
        i--;
    for (; i > 0; i--) {
        const double d1 = hypot(t->x[i - 1] - px, t->y[i - 1] - py);
        if (d1 >= d) {
            const double d0 = hypot(t->x[i] - px, t->y[i] - py);
            const double u = d1 > d0 ? (d - d0) / (d1 - d0) : 1;
            return t->s[i] - u * (t->s[i] - t->s[i - 1]);
        }
    }
    return -1;
}

void fm_line_masks(const fm_formation_t *f, fm_masks_t *m, double dt)
{
    fm_trace_push(&m->trace, m->virt.x, m->virt.y);
    m->mask[0] = m->virt;
    m->trace_s[0] = m->trace.s[m->trace.n - 1];
    for (int i = 1; i < f->n; i++) {
        const fm_state_t *pre = &m->mask[i - 1];
        const double s = back_along(&m->trace, m->trace_s[i - 1], pre->x, pre->y, f->bond[i].distance);
        if (s < 0)
            continue; /* Tab. 4.4 line 09: the head's path is not long enough yet: the mask stays */
        double x, y, phi, ax, ay, aphi;
        fm_trace_at(&m->trace, s, &x, &y, &phi);
        if (dt > 1e-4)
            m->trace_v[i] += 0.5 * (fmax(s - m->trace_s[i], 0) / dt - m->trace_v[i]);
        m->trace_s[i] = s;
        /* the way ahead is known (the head drove it): the velocity is along
         * the trace where the mask will be after the robot's response time */
        fm_trace_at(&m->trace, s + m->trace_v[i] * FM_LINE_LEAD, &ax, &ay, &aphi);
        m->mask[i].omega = dt > 1e-4 ? fm_wrap(phi - m->mask[i].phi) / dt : 0;
        m->mask[i] = (fm_state_t){x, y, phi, m->trace_v[i] * cos(aphi), m->trace_v[i] * sin(aphi), m->mask[i].omega};
    }
}

fm_state_t fm_place(const fm_formation_t *f, const fm_state_t *virt, int k)
{
    fm_bond_t b = f->bond[k];
    b.free = 0; /* the stored place: the rout drifts back to the fixed values */
    return fm_bond_apply(&b, virt, NULL);
}

void fm_rout_start(const fm_formation_t *f, fm_masks_t *m)
{
    for (int i = 0; i < f->n; i++) {
        m->place[i] = i;
        m->mask[i] = fm_place(f, &m->virt, i);
        m->rel[i][0] = f->base[i].x, m->rel[i][1] = f->base[i].y;
    }
    m->valid = true;
}

/* Drift toward the place; where an obstacle near the mask stands in the
 * straight way, along its rim on the side nearer the place (20-21: the
 * shortest way round), so a mask whose place lies behind it does not rest
 * in front of it. */
static void drift(double *x, double *y, double px, double py, double step, const fm_obstacle_t *obs, int n,
                  double r)
{
    double dx = px - *x, dy = py - *y;
    const double d = hypot(dx, dy);
    if (d < 1e-9)
        return;
    dx /= d, dy /= d;
    for (int j = 0; j < n; j++) {
        const double R = r + obs[j].radius, ox = obs[j].x - *x, oy = obs[j].y - *y, od = hypot(ox, oy);
        const double along = ox * dx + oy * dy, off = fabs(ox * dy - oy * dx);
        if (od > R + 0.1 || along <= 0 || along > d + R || off >= R)
            continue; /* not near, behind the mask, beyond the place, or beside the way */
        double tx = -oy / od, ty = ox / od; /* the rim's tangent, toward the place's side */
        if (tx * dx + ty * dy < 0 || (fabs(tx * dx + ty * dy) < 1e-9 && ox * dy - oy * dx > 0))
            tx = -tx, ty = -ty;
        dx = tx, dy = ty;
        break;
    }
    if (step > d)
        step = d;
    *x += dx * step, *y += dy * step;
}

/* Out of every obstacle (its position and where it is in 0.5 s) by the shortest way. */
static void leave_obstacles(double *x, double *y, double px, double py, const fm_obstacle_t *obs, int n, double r,
                            double clearance)
{
    for (int pass = 0; pass < 2; pass++)
        for (int j = 0; j < n; j++) {
            const fm_obstacle_t *o = &obs[j];
            const double ex = o->vx * 0.5, ey = o->vy * 0.5, L2 = ex * ex + ey * ey;
            double u = L2 > 1e-9 ? ((*x - o->x) * ex + (*y - o->y) * ey) / L2 : 0;
            u = fmin(fmax(u, 0), 1);
            const double qx = o->x + u * ex, qy = o->y + u * ey, R = r + o->radius + clearance;
            double dx = *x - qx, dy = *y - qy, d = hypot(dx, dy);
            if (d >= R)
                continue;
            if (d < 1e-6) { /* on the centre: aside toward the side of the place */
                dx = -(py - qy), dy = px - qx, d = hypot(dx, dy);
                if (d < 1e-6)
                    dx = 1, dy = 0, d = 1;
            }
            *x = qx + dx * R / d, *y = qy + dy * R / d;
        }
}

void fm_rout_step(const fm_formation_t *f, fm_masks_t *m, const fm_robots_t *r, const fm_obstacle_t *obs, int n_obs,
                  double radius, double dt)
{
    const fm_state_t *v = &m->virt;
    const double c = cos(v->phi), s = sin(v->phi);
    double x[FM_MAX_MEMBERS], y[FM_MAX_MEMBERS];
    fm_state_t place[FM_MAX_MEMBERS];
    for (int i = 0; i < f->n; i++) { /* carried along with the virtual object */
        x[i] = v->x + c * m->rel[i][0] - s * m->rel[i][1];
        y[i] = v->y + s * m->rel[i][0] + c * m->rel[i][1];
    }
    /* 16-19, 25-26: swap places when that shortens both ways (by the robots where seen) */
    for (int i = 0; i < f->n; i++)
        for (int j = i + 1; j < f->n; j++) {
            const fm_state_t pi = fm_place(f, v, m->place[i]), pj = fm_place(f, v, m->place[j]);
            const int a = f->id[i], b = f->id[j];
            const double ax = r->valid[a] ? r->pose[a].x : x[i], ay = r->valid[a] ? r->pose[a].y : y[i];
            const double bx = r->valid[b] ? r->pose[b].x : x[j], by = r->valid[b] ? r->pose[b].y : y[j];
            const double now = hypot(ax - pi.x, ay - pi.y) + hypot(bx - pj.x, by - pj.y);
            const double swapped = hypot(ax - pj.x, ay - pj.y) + hypot(bx - pi.x, by - pi.y);
            if (swapped < now - 0.15) {
                const int t = m->place[i];
                m->place[i] = m->place[j], m->place[j] = t;
            }
        }
    for (int i = 0; i < f->n; i++) {
        place[i] = fm_place(f, v, m->place[i]);
        drift(&x[i], &y[i], place[i].x, place[i].y, f->drift_speed * dt, obs, n_obs, radius + f->clearance); /* 12-13 */
        const int id = f->id[i];
        if (r->valid[id]) { /* 14-15: wait for the robot */
            const double dx = x[i] - r->pose[id].x, dy = y[i] - r->pose[id].y, d = hypot(dx, dy);
            if (d > f->lag)
                x[i] = r->pose[id].x + dx * f->lag / d, y[i] = r->pose[id].y + dy * f->lag / d;
        }
        const double dx = x[i] - place[i].x, dy = y[i] - place[i].y, d = hypot(dx, dy);
        if (d > f->limit) /* 28-29 */
            x[i] = place[i].x + dx * f->limit / d, y[i] = place[i].y + dy * f->limit / d;
        leave_obstacles(&x[i], &y[i], place[i].x, place[i].y, obs, n_obs, radius, f->clearance); /* 20-21 */
    }
    /* 22-24: of two masks that touch, the later one (lower priority) gives way */
    const double gap = 2 * radius + 0.12;
    for (int i = 0; i < f->n; i++)
        for (int j = i + 1; j < f->n; j++) {
            double dx = x[j] - x[i], dy = y[j] - y[i], d = hypot(dx, dy);
            if (d >= gap)
                continue;
            if (d < 1e-6)
                dx = -s, dy = c, d = 1;
            x[j] = x[i] + dx * gap / d, y[j] = y[i] + dy * gap / d;
            leave_obstacles(&x[j], &y[j], place[j].x, place[j].y, obs, n_obs, radius, f->clearance);
        }
    for (int i = 0; i < f->n; i++) {
        const double dx = x[i] - v->x, dy = y[i] - v->y;
        m->rel[i][0] = c * dx + s * dy, m->rel[i][1] = -s * dx + c * dy;
        set_velocity(&m->mask[i], x[i], y[i], place[i].phi, dt);
    }
}
