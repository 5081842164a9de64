#include "pose_seq.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void pose_seq_default_limits(pose_seq_limits_t *l)
{
    *l = (pose_seq_limits_t){.v_max = 1.5, .a_brake = 2.0, .k_lin = 3.0, .w_max = 4.0, .alpha_brake = 8.0,
                             .k_phi = 4.0, .pos_tol = 0.01, .phi_tol = 1.5 * M_PI / 180, .settle_time = 0.3};
}

int pose_seq_init(pose_seq_t *s, const pose_seq_limits_t *lim, const xb_pose_t *targets, int n)
{
    if (n < 1 || n > POSE_SEQ_MAX)
        return -1;
    memset(s, 0, sizeof *s);
    s->lim = *lim;
    memcpy(s->target, targets, sizeof *targets * (size_t)n);
    s->n = n;
    return 0;
}

bool pose_seq_done(const pose_seq_t *s) { return s->current >= s->n; }

/* Speed toward a goal d away: the smaller of braking, linear and limit. */
static double approach_speed(double d, double brake, double k, double vmax)
{
    double v = fmin(sqrt(2 * brake * d), k * d);
    return fmin(v, vmax);
}

int pose_seq_step(pose_seq_t *s, xb_pose_t robot, int64_t utime, double *vx, double *vy, double *omega)
{
    *vx = *vy = *omega = 0;
    if (pose_seq_done(s))
        return -1;
    xb_pose_t t = s->target[s->current];
    double ex = t.x - robot.x, ey = t.y - robot.y, d = hypot(ex, ey);
    double ephi = xb_angle_diff(t.phi, robot.phi);
    if (d <= s->lim.pos_tol && fabs(ephi) <= s->lim.phi_tol) {
        if (!s->within_since)
            s->within_since = utime;
        if ((double)(utime - s->within_since) * 1e-6 >= s->lim.settle_time) {
            s->current++;
            s->within_since = 0;
            return pose_seq_done(s) ? -1 : s->current;
        }
    } else {
        s->within_since = 0;
    }
    double v = d > 1e-9 ? approach_speed(d, s->lim.a_brake, s->lim.k_lin, s->lim.v_max) : 0;
    xb_vec2_t local = xb_rotate((xb_vec2_t){d > 1e-9 ? ex / d * v : 0, d > 1e-9 ? ey / d * v : 0}, -robot.phi);
    *vx = local.x;
    *vy = local.y;
    *omega = copysign(approach_speed(fabs(ephi), s->lim.alpha_brake, s->lim.k_phi, s->lim.w_max), ephi);
    return s->current;
}

int pose_parse(const char *text, xb_pose_t *out)
{
    double x, y, deg;
    char tail;
    if (sscanf(text, "%lf,%lf,%lf%c", &x, &y, &deg, &tail) != 3 || !isfinite(x) || !isfinite(y) || !isfinite(deg))
        return -1;
    *out = (xb_pose_t){x, y, xb_wrap_angle(deg * M_PI / 180)};
    return 0;
}
