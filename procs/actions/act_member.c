/* FORMATION_MEMBER (§4.7.4): keep the mask pose the formation gives. */
#include <stdio.h>

#include "act_actions.h"

void act_run_formation_member(const act_ctx_t *c, act_slot_t *s, act_out_t *o)
{
    o->mode = ACT_OUT_BRAKE;
    act_phase(s, c->w->t, 0, "no formation", XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING);
    snprintf(s->reason, sizeof s->reason, "formation object %d is not defined", s->a.ref_id);
}
