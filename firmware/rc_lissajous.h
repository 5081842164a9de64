/* Lissajous path control, §3.5.6, the generator of Tab. 3.3.
 *
 * Every 20 ms generator tick XTakt and YTakt advance inside their windows
 * [XMinTakt, XMaxTakt], [YMinTakt, YMaxTakt] and wrap to the window start; a
 * wrap of the slower oscillation (X when the durations are equal) counts one
 * period, and the control ends when the requested periods are done
 * (periods = 0: until replaced).  Set-points, in the robot frame at the start:
 *   Xglobal = XAmpl cos(2 pi XTakt/XDauer + Phase) - XStart
 *   Yglobal = YAmpl sin(2 pi YTakt/YDauer)         - YStart
 * with XStart, YStart the values at the window starts, so the figure begins
 * where the robot stands.  The wire `phase` is delta of Abb. 3.27,
 * x(t) = A sin(a t + delta), i.e. Phase = delta - pi/2 (a circle is delta =
 * 90 degrees with equal amplitudes and durations).  Tab. 3.3 prints the window
 * test as "XTakt > XMaxTakt -> increment", which could never advance; it is
 * read as "XTakt < XMaxTakt".  x_max = 0 (or beyond the duration) means the
 * full period, dur - 1.  The pirouette's rotation adds rotation * t to the
 * heading while the path stays in the start frame.
 *
 * The figure's clock (Takt, in ticks, fractional) advances by a speed
 * factor sigma <= 1 per tick.  rc_liss_start alone gives sigma = 1 from the
 * first tick: Tab. 3.3 exactly, the figure at full speed from rest.
 * rc_liss_profile then bounds sigma and ramps it up at the start and down
 * to 0 at the end (a trapezoid on the clock): the path stays the same, only
 * slower, where the robot could not follow it at full speed ("track
 * fidelity first, even if the motion is slower", §3.5.5). */
#ifndef RC_LISSAJOUS_H
#define RC_LISSAJOUS_H
#include <stdbool.h>
#include <stdint.h>

#include "xb_protocol.h"

typedef struct {
    xb_lissajous_params_t p;  /* windows resolved */
    uint32_t clock;           /* figure time since the start, whole ticks ... */
    float clock_frac;         /* ... and the fraction of the next one */
    uint32_t total;           /* clock at the end (periods done); 0 = forever */
    float sigma, sigma_max;   /* clock advance per tick, its bound */
    float ramp;               /* sigma change per tick (0: no ramp, sigma = sigma_max) */
    bool forever, running;
    float phase_tab;          /* Phase of Tab. 3.3 */
    float x_start, y_start;   /* XStart, YStart */
    float x, y;               /* Xglobal, Yglobal, m */
    float phi;                /* superimposed rotation so far, rad */
    uint32_t ticks;           /* generator ticks run */
} rc_liss_t;

/* false (generator idle) if the windows are inconsistent. */
bool rc_liss_start(rc_liss_t *g, const xb_lissajous_params_t *p);
/* Speed profile: sigma <= sigma_max (0 < sigma_max <= 1), changing by at
 * most `ramp` per tick, from 0 at the start to 0 at the end. */
void rc_liss_profile(rc_liss_t *g, float sigma_max, float ramp);
/* One 20 ms tick: true if a new set-point was produced (the last one
 * included), false once the figure is complete. */
bool rc_liss_tick(rc_liss_t *g);
/* The figure at clock c (ticks), start frame, at full speed (sigma = 1):
 * position (m), velocity (m/s) and acceleration (m/s^2) of the path. */
void rc_liss_eval(const rc_liss_t *g, float c, float pos[2], float vel[2], float acc[2]);
/* Clock length of one period of the counting (slower) oscillation, ticks. */
float rc_liss_period_ticks(const rc_liss_t *g);
#endif
