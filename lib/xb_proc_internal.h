/* What the harness's files (xb_proc.c, xb_proc_clock.c, xb_proc_lockstep.c,
 * xb_proc_inputs.c) share with each other and with nobody else. */
#ifndef XB_PROC_INTERNAL_H
#define XB_PROC_INTERNAL_H
#include "xb_proc.h"

int64_t xb_mono_utime(void);
/* A subscription; internal ones do not count in the input rate.  Returns its
 * index or -1. */
int xb_proc_add_sub(xb_proc_t *p, const char *channel, const xb_msg_type_t *t, xb_msg_fn fn, xb_raw_fn raw,
                    void *ctx, bool internal);

/* Clock: reads XB_CLOCK, subscribes CLOCK in sim mode (0 or -1). */
int xb_proc_clock_init(xb_proc_t *p);
/* The timers' clock now: CLOCK_MONOTONIC (wall mode) or the set's clock. */
int64_t xb_proc_timer_now(const xb_proc_t *p);
/* Wall microseconds until the timer clock reaches deadline; -1 = not
 * foreseeable (waits for the next CLOCK). */
int64_t xb_proc_clock_wait(const xb_proc_t *p, int64_t deadline);
/* Keeps xb_proc_now monotonic: call once per loop round. */
void xb_proc_clock_settle(xb_proc_t *p);
/* Every timer from now on: next = now + period (the clock began or restarted). */
void xb_proc_rephase_timers(xb_proc_t *p);

/* Lockstep: reads XB_LOCKSTEP; JOIN at the loop's start, again at the first
 * CLOCK and each status tick; LEAVE at the end. */
void xb_proc_lockstep_init(xb_proc_t *p);
void xb_proc_lockstep_send_join(xb_proc_t *p);
void xb_proc_lockstep_leave(xb_proc_t *p);
/* After a lockstep CLOCK was handled and the timers due by it ran: TICK. */
void xb_proc_lockstep_tick(xb_proc_t *p);

/* Inputs: notes one consumed message of a recording subscription. */
void xb_proc_inputs_note(xb_proc_t *p, const char *channel, const void *data, int len);
void xb_proc_inputs_free(xb_proc_t *p);
#endif
