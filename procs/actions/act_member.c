/* FORMATION_MEMBER (§4.7.4): keep the mask pose the formation gives
 * (formation_set.h), collision-checked by the core.  Far from the mask
 * (> 0.5 m) or with the mask at rest, the robot plans to the mask pose as
 * GOTO does (the planner's precision at rest); near a moving mask it
 * steers with the mask's velocity plus a correction of its error, which
 * the core checks against every robot (mates of the formation as going on
 * as they do, since they move with it) and plans around when unsafe. */
#include <math.h>
#include <stdio.h>

#include "act_actions.h"
#include "formation_set.h"

enum { PH_NONE = 0, PH_TO_MASK = 1, PH_KEEP = 2, PH_HOLD = 3 };
#define FAR 0.5      /* m: farther from a moving mask, the member plans its way there */
#define CATCH_UP 0.4 /* m/s: at most this faster than the mask to close the error */

void act_run_formation_member(const act_ctx_t *c, act_slot_t *s, act_out_t *o)
{
    fm_state_t m;
    uint16_t mates = 0;
    if (!c->core->formations || !fm_set_mask(c->core->formations, c->id, &m, &mates)) {
        o->mode = ACT_OUT_BRAKE;
        act_phase(s, c->w->t, PH_NONE, "no formation", XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING);
        snprintf(s->reason, sizeof s->reason, "formation object %d is not defined", s->a.ref_id);
        return;
    }
    o->mates_along = mates;
    s->reason[0] = 0; /* the core's note of this frame only */
    const double ex = m.x - c->me->x, ey = m.y - c->me->y, e = hypot(ex, ey);
    const double ephi = remainder(m.phi - c->me->phi, 2 * M_PI);
    const bool moving = hypot(m.vx, m.vy) > 0.03 || fabs(m.omega) > 0.05;
    o->gx = m.x, o->gy = m.y, o->gphi = m.phi;
    if (e > FAR || !moving) {
        o->mode = ACT_OUT_PLAN;
        const bool there = e < c->cfg->pos_tolerance && fabs(ephi) < c->cfg->angle_tolerance;
        act_phase(s, c->w->t, e > FAR ? PH_TO_MASK : PH_HOLD, e > FAR ? "to mask" : "hold mask",
                  there ? XB_ROBOT_ACTION_STATE_T_STATUS_DONE : XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING);
        return;
    }
    /* the mask's velocity, and its error closed at the core's gains, the
     * correction at most CATCH_UP (a member far behind does not rush into
     * the one in front) */
    const double kp = c->cfg->pos_gain, ka = c->cfg->angle_gain;
    const double k = kp * e > CATCH_UP ? CATCH_UP / e : kp;
    o->mode = ACT_OUT_VELOCITY;
    o->vx = m.vx + k * ex;
    o->vy = m.vy + k * ey;
    o->omega = m.omega + ka * ephi;
    act_phase(s, c->w->t, PH_KEEP, "keep mask", XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING);
}
