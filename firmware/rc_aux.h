/* Kicker, dribbler and light-barrier automatics (§3.2.2-3.2.3).
 *   charger   on below 97 % of the target voltage, off at the target;
 *             ready at >= 90 % (a full charge takes the recharge time)
 *   kick      NOW fires once when ready; ON_BARRIER fires when ready and
 *             the ball breaks the light barrier; the pulse length sets the
 *             strength: the ball speed of a full pulse grows with the
 *             capacitor voltage (1.8 m/s at 25 V, 3.7 m/s at 160 V, linear
 *             between), and the pulse scales with the square of the
 *             requested speed (kinetic energy), capped at the full pulse
 *   dribbler ON, OFF, or AUTO: on while the ball is in the barrier and for
 *             a hold time after it left
 *   stop_on_ball  the caller stops the motion when the barrier breaks. */
#ifndef RC_AUX_H
#define RC_AUX_H
#include <stdbool.h>
#include <stdint.h>

#include "hal/hal.h"
#include "rc_params.h"
#include "xb_protocol.h"

typedef struct {
    xb_aux_params_t cmd;      /* last AUX command */
    bool shot_armed;          /* set by a SHOT track element: fire on the barrier */
    bool dribble_forced;      /* set by a DRIBBLE track element */
    bool charging, ready, ball, ball_edge;
    bool dribbling;
    uint32_t ball_seen_ms;
    uint32_t kicks, last_kick_ms;
    float last_pulse_ms;
} rc_aux_t;

void rc_aux_init(rc_aux_t *a);
void rc_aux_command(rc_aux_t *a, const xb_aux_params_t *cmd);
/* Pulse length (ms) for a ball speed (m/s, 0 = full) at capacitor voltage v. */
float rc_kick_pulse_ms(const rc_params_t *p, float speed, float v);
/* One control cycle: reads the barrier and the capacitor, drives charger,
 * kicker and dribbler.  Returns true on the cycle the ball entered the barrier. */
bool rc_aux_step(rc_aux_t *a, const rc_params_t *p, const rc_hal_t *hal, uint32_t now_ms);
#endif
