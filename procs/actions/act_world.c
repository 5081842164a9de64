#include "act_world.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static bool finite6(const xb_robot_state_t *r)
{
    return isfinite(r->x) && isfinite(r->y) && isfinite(r->phi) && isfinite(r->vx) && isfinite(r->vy) &&
           isfinite(r->omega);
}

/* Positions beyond this are no field position (a corrupt track). */
#define ACT_FAR 50.0
#define ACT_FAST 20.0

int act_world_from_objects(act_world_t *w, const xb_objects_t *m, char *why, size_t whylen)
{
    memset(w, 0, sizeof *w);
    w->t = m->predict_utime ? m->predict_utime : m->utime;
    w->frame_utime = m->frame_utime;
    int bad = 0;
    for (int i = 0; i < m->num_robots; i++) {
        const xb_robot_state_t *r = &m->robots[i];
        if (r->team < 0 || r->team >= ACT_TEAMS || r->id < 0 || r->id >= ACT_IDS || !finite6(r) ||
            fabs(r->x) > ACT_FAR || fabs(r->y) > ACT_FAR || hypot(r->vx, r->vy) > ACT_FAST) {
            snprintf(why, whylen, "OBJECTS: robot entry %d (team %d id %d) out of range or not finite", i, r->team,
                     r->id);
            bad++;
            continue;
        }
        if (r->track_state == XB_ROBOT_STATE_T_TRACK_INVISIBLE)
            continue;
        act_body_t *b = &w->robot[r->team][r->id];
        *b = (act_body_t){true, r->x, r->y, r->phi, r->vx, r->vy, r->omega, 0, 0, false};
        b->measured = r->track_state == XB_ROBOT_STATE_T_TRACK_CONFIRMED && r->last_seen_utime == m->frame_utime;
        if (isfinite(r->ax) && isfinite(r->ay) && hypot(r->ax, r->ay) < 50)
            b->ax = r->ax, b->ay = r->ay;
    }
    const xb_ball_state_t *bs = &m->ball;
    if (bs->valid) {
        if (!isfinite(bs->x) || !isfinite(bs->y) || !isfinite(bs->vx) || !isfinite(bs->vy) || fabs(bs->x) > ACT_FAR ||
            fabs(bs->y) > ACT_FAR || hypot(bs->vx, bs->vy) > ACT_FAST) {
            snprintf(why, whylen, "OBJECTS: ball out of range or not finite");
            bad++;
        } else {
            w->ball = (act_ball_t){true, bs->moving, bs->held, bs->x, bs->y, bs->vx, bs->vy,
                                   bs->last_touch_team, bs->last_touch_id, bs->kick_utime};
        }
    }
    return bad;
}

void act_ball_predict(const act_ball_t *b, double decel, double t, act_xy_t *p, act_xy_t *v)
{
    const double sp = hypot(b->vx, b->vy);
    if (sp < 1e-9 || t <= 0) {
        *p = (act_xy_t){b->x, b->y};
        *v = (act_xy_t){t <= 0 ? b->vx : 0, t <= 0 ? b->vy : 0};
        return;
    }
    const double ts = fmin(t, sp / decel);
    const double s = sp * ts - 0.5 * decel * ts * ts, now = sp - decel * ts;
    *p = (act_xy_t){b->x + b->vx / sp * s, b->y + b->vy / sp * s};
    *v = (act_xy_t){b->vx / sp * now, b->vy / sp * now};
}

act_xy_t act_ball_rest(const act_ball_t *b, double decel)
{
    act_xy_t p, v;
    act_ball_predict(b, decel, 1e3, &p, &v);
    return p;
}

double act_ball_speed_after(double v0, double d, double slide, double roll)
{
    const double vr = v0 * 5.0 / 7.0;
    const double d_slide = (v0 * v0 - vr * vr) / (2 * slide);
    if (d <= d_slide)
        return sqrt(fmax(v0 * v0 - 2 * slide * d, 0));
    return sqrt(fmax(vr * vr - 2 * roll * (d - d_slide), 0));
}

double act_kick_speed_for(double d, double v_end, double slide, double roll)
{
    double lo = 0, hi = 20;
    for (int i = 0; i < 50; i++) {
        const double mid = 0.5 * (lo + hi);
        if (act_ball_speed_after(mid, d, slide, roll) < v_end)
            lo = mid;
        else
            hi = mid;
    }
    return hi;
}

act_xy_t act_goal_centre(const xb_field_params_t *f, int side)
{
    return (act_xy_t){side ? f->length / 2 : -f->length / 2, 0};
}
