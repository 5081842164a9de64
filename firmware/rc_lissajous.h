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
 * heading while the path stays in the start frame. */
#ifndef RC_LISSAJOUS_H
#define RC_LISSAJOUS_H
#include <stdbool.h>
#include <stdint.h>

#include "xb_protocol.h"

typedef struct {
    xb_lissajous_params_t p;  /* windows resolved */
    uint16_t xt, yt;          /* XTakt, YTakt */
    uint16_t periods_left;    /* Periode */
    bool forever, running;
    float phase_tab;          /* Phase of Tab. 3.3 */
    float x_start, y_start;   /* XStart, YStart */
    float x, y;               /* Xglobal, Yglobal, m */
    float phi;                /* superimposed rotation so far, rad */
    uint32_t ticks;
} rc_liss_t;

/* false (generator idle) if the windows are inconsistent. */
bool rc_liss_start(rc_liss_t *g, const xb_lissajous_params_t *p);
/* One 20 ms tick: true if a new set-point was produced (the last one
 * included), false once the figure is complete. */
bool rc_liss_tick(rc_liss_t *g);
#endif
