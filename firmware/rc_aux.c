#include "rc_aux.h"

#include <math.h>
#include <string.h>

/* Chosen: dribbler keeps spinning this long after the ball left the barrier. */
#define RC_DRIBBLE_HOLD_MS 300u
/* Chosen: no second kick sooner, whatever the capacitor reading says. */
#define RC_KICK_LOCKOUT_MS 200u
#define RC_KICK_V_LO 25.0f
#define RC_KICK_V_HI 160.0f

void rc_aux_init(rc_aux_t *a) { memset(a, 0, sizeof *a); }

void rc_aux_command(rc_aux_t *a, const xb_aux_params_t *cmd) { a->cmd = *cmd; }

float rc_kick_pulse_ms(const rc_params_t *p, float speed, float v)
{
    float full;
    if (v >= RC_KICK_V_LO)
        full = p->kick_speed_lo + (p->kick_speed_hi - p->kick_speed_lo) * (v - RC_KICK_V_LO) / (RC_KICK_V_HI - RC_KICK_V_LO);
    else
        full = p->kick_speed_lo * v / RC_KICK_V_LO;
    if (speed <= 0.0f || full <= 0.0f || speed >= full)
        return p->kick_pulse_max_ms;
    float r = speed / full;
    return p->kick_pulse_max_ms * r * r;
}

static void fire(rc_aux_t *a, const rc_params_t *p, const rc_hal_t *hal, float v, uint32_t now_ms)
{
    a->last_kick_ms = now_ms;
    a->last_pulse_ms = rc_kick_pulse_ms(p, a->cmd.kick_speed, v);
    hal->kicker_fire(hal->ctx, a->last_pulse_ms);
    a->kicks++;
    a->ready = false;
    if (a->cmd.kick_mode == XB_KICK_NOW)
        a->cmd.kick_mode = XB_KICK_OFF; /* once */
    a->shot_armed = false;
}

bool rc_aux_step(rc_aux_t *a, const rc_params_t *p, const rc_hal_t *hal, uint32_t now_ms)
{
    bool ball = hal->light_barrier(hal->ctx);
    a->ball_edge = ball && !a->ball;
    a->ball = ball;
    if (ball)
        a->ball_seen_ms = now_ms;

    float v = hal->kicker_voltage(hal->ctx);
    if (v >= p->kicker_voltage)
        a->charging = false;
    else if (v < 0.97f * p->kicker_voltage)
        a->charging = true;
    hal->kicker_charge(hal->ctx, a->charging);
    a->ready = v >= 0.9f * p->kicker_voltage && (a->kicks == 0 || now_ms - a->last_kick_ms >= RC_KICK_LOCKOUT_MS);

    if (a->ready) {
        bool barrier_shot = ball && (a->cmd.kick_mode == XB_KICK_ON_BARRIER || a->shot_armed);
        if (a->cmd.kick_mode == XB_KICK_NOW || barrier_shot)
            fire(a, p, hal, v, now_ms);
    }

    bool on = a->cmd.dribbler == XB_DRIBBLER_ON || a->dribble_forced;
    if (a->cmd.dribbler == XB_DRIBBLER_AUTO)
        on = on || ball || (a->ball_seen_ms != 0 && now_ms - a->ball_seen_ms < RC_DRIBBLE_HOLD_MS);
    a->dribbling = on;
    hal->dribbler(hal->ctx, on ? 1.0f : 0.0f);
    return a->ball_edge;
}
