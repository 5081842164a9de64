/* Paths as point lists with arc lengths (act_core.h): resampling every
 * 50 mm (Tab. 4.2), interpolation and projection. */
#include <math.h>
#include <stdlib.h>

#include "act_core.h"

static int reserve(act_path_t *p, int n)
{
    if (n <= p->cap)
        return 0;
    double *x = realloc(p->x, sizeof(double) * n), *y = x ? realloc(p->y, sizeof(double) * n) : NULL;
    double *s = y ? realloc(p->s, sizeof(double) * n) : NULL;
    if (x)
        p->x = x;
    if (y)
        p->y = y;
    if (s)
        p->s = s;
    if (!s)
        return -1;
    p->cap = n;
    return 0;
}

static void push(act_path_t *p, double x, double y)
{
    const double s = p->n ? p->s[p->n - 1] + hypot(x - p->x[p->n - 1], y - p->y[p->n - 1]) : 0;
    p->x[p->n] = x;
    p->y[p->n] = y;
    p->s[p->n] = s;
    p->n++;
}

int act_path_set(act_path_t *p, const double *x, const double *y, int n, double spacing)
{
    p->n = 0;
    if (n <= 0)
        return 0;
    double len = 0;
    for (int i = 1; i < n; i++)
        len += hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
    const int want = spacing > 0 ? (int)ceil(len / spacing) + 2 : n;
    if (reserve(p, want))
        return -1;
    if (spacing <= 0) {
        for (int i = 0; i < n; i++)
            if (i == 0 || x[i] != x[i - 1] || y[i] != y[i - 1])
                push(p, x[i], y[i]);
        return 0;
    }
    push(p, x[0], y[0]);
    double next = spacing, acc = 0;
    for (int i = 1; i < n; i++) {
        const double seg = hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
        while (seg > 0 && next <= acc + seg && p->n < want - 1) {
            const double u = (next - acc) / seg;
            push(p, x[i - 1] + u * (x[i] - x[i - 1]), y[i - 1] + u * (y[i] - y[i - 1]));
            next += spacing;
        }
        acc += seg;
    }
    if (p->n == 1 || hypot(x[n - 1] - p->x[p->n - 1], y[n - 1] - p->y[p->n - 1]) > 1e-9)
        push(p, x[n - 1], y[n - 1]);
    return 0;
}

void act_path_free(act_path_t *p)
{
    free(p->x);
    free(p->y);
    free(p->s);
    p->x = p->y = p->s = NULL;
    p->n = p->cap = 0;
}

void act_path_at(const act_path_t *p, double s, act_xy_t *pt, act_xy_t *tangent)
{
    if (p->n == 0) {
        *pt = (act_xy_t){0, 0};
        *tangent = (act_xy_t){1, 0};
        return;
    }
    if (p->n == 1) {
        *pt = (act_xy_t){p->x[0], p->y[0]};
        *tangent = (act_xy_t){1, 0};
        return;
    }
    s = fmin(fmax(s, 0), p->s[p->n - 1]);
    int lo = 0, hi = p->n - 1;
    while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        if (p->s[mid] <= s)
            lo = mid;
        else
            hi = mid;
    }
    const double seg = p->s[hi] - p->s[lo];
    const double u = seg > 0 ? fmin(fmax((s - p->s[lo]) / seg, 0), 1) : 0;
    pt->x = p->x[lo] + u * (p->x[hi] - p->x[lo]);
    pt->y = p->y[lo] + u * (p->y[hi] - p->y[lo]);
    const double dx = p->x[hi] - p->x[lo], dy = p->y[hi] - p->y[lo], d = hypot(dx, dy);
    *tangent = d > 0 ? (act_xy_t){dx / d, dy / d} : (act_xy_t){1, 0};
}

double act_path_project(const act_path_t *p, act_xy_t q, double s_from, double window)
{
    if (p->n < 2)
        return 0;
    double best = INFINITY, best_s = s_from;
    for (int i = 0; i + 1 < p->n; i++) {
        if (p->s[i + 1] < s_from)
            continue;
        if (p->s[i] > s_from + window)
            break;
        const double dx = p->x[i + 1] - p->x[i], dy = p->y[i + 1] - p->y[i], l2 = dx * dx + dy * dy;
        double u = l2 > 0 ? ((q.x - p->x[i]) * dx + (q.y - p->y[i]) * dy) / l2 : 0;
        u = fmin(fmax(u, 0), 1);
        const double s = p->s[i] + u * (p->s[i + 1] - p->s[i]);
        if (s < s_from)
            continue;
        const double ex = p->x[i] + u * dx - q.x, ey = p->y[i] + u * dy - q.y, d = ex * ex + ey * ey;
        if (d < best) {
            best = d;
            best_s = s;
        }
    }
    return best_s;
}
