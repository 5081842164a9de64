/* The open goal: shadows of circles cut out of the angle between the posts. */
#include "aim.h"

#include <math.h>
#include <stdlib.h>

#include "regie.h"

/* A shot of the kicker (1.8 m/s) plus the robot's run-up slides and rolls at
 * about 2.2 m/s on its first metres; a robot of this system sees a kick a
 * camera frame and a decision late and reaches 3 m/s² of its 4 in practice. */
const aim_model_t aim_default_model = {2.2, 0.15, 3.0, 2.0};

double aim_reach(const aim_model_t *m, double t)
{
    const double u = t - m->react;
    if (u <= 0)
        return 0;
    const double t_acc = m->vmax / m->accel;
    if (u <= t_acc)
        return 0.5 * m->accel * u * u;
    return 0.5 * m->accel * t_acc * t_acc + m->vmax * (u - t_acc);
}

typedef struct {
    double lo, hi;
} span_t;

static int by_lo(const void *a, const void *b)
{
    const double x = ((const span_t *)a)->lo, y = ((const span_t *)b)->lo;
    return (x > y) - (x < y);
}

aim_open_t aim_open_goal(double px, double py, double goal_x, double half_w, const aim_blocker_t *b, int n,
                         double prefer_y)
{
    const aim_open_t closed = {0, 0};
    const double dx = goal_x - px;
    if (!(dx > 1e-6) || !(half_w > 0))
        return closed;
    const double lo = atan2(-half_w - py, dx), hi = atan2(half_w - py, dx);
    span_t s[2 * REGIE_MAX_ROBOTS];
    int m = 0;
    for (int i = 0; i < n && m < 2 * REGIE_MAX_ROBOTS; i++) {
        const double cx = b[i].x - px, cy = b[i].y - py, d = hypot(cx, cy);
        if (cx < -b[i].r || b[i].x > goal_x + b[i].r)
            continue; /* behind the shot, or behind the goal line */
        if (d <= b[i].r)
            return closed; /* on the ball */
        const double c = atan2(cy, cx), w = asin(b[i].r / d);
        s[m++] = (span_t){c - w, c + w};
    }
    qsort(s, (size_t)m, sizeof s[0], by_lo);
    const double want = isfinite(prefer_y) ? atan2(prefer_y - py, dx) : NAN;
    double cur = lo, best_score = 0;
    span_t best = {0, 0};
    for (int i = 0; i <= m; i++) {
        const double end = i < m ? fmin(s[i].lo, hi) : hi;
        if (end > cur) {
            const double score = (end - cur) * (want >= cur && want <= end ? 1.25 : 1.0);
            if (score > best_score)
                best_score = score, best = (span_t){cur, end};
        }
        if (i < m)
            cur = fmax(cur, s[i].hi);
        if (cur >= hi)
            break;
    }
    if (best_score <= 0)
        return closed;
    const double mid = 0.5 * (best.lo + best.hi);
    return (aim_open_t){py + dx * tan(mid), best.hi - best.lo};
}
