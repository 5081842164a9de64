/* The process set's clock and the timers on it (xb_proc.h, docs/DEVELOPING.md
 * "Time").  Wall mode: xb_proc_now is CLOCK_REALTIME and timers run on
 * CLOCK_MONOTONIC.  Sim mode: the time is the newest CLOCK; a real-time
 * simulator's time runs on between its CLOCKs with the wall clock (at most
 * kMaxAheadUs, so a stalled simulator stalls the set), a lockstep one moves
 * only in the steps CLOCK announces, so every timer fires at the same
 * simulated instant in every run. */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "xb_clock_t.h"
#include "xb_msg_types.h"
#include "xb_proc_internal.h"

/* How far the time may run on past the newest CLOCK: 2.5 CLOCK periods. */
#define kMaxAheadUs 25000

static bool extrapolates(const xb_set_clock_t *c)
{
    return c->mode == XB_CLOCK_SIM && !c->lockstep && !c->paused && c->speed > 0;
}

static int64_t ahead_us(const xb_set_clock_t *c, int64_t mono)
{
    if (!extrapolates(c))
        return 0;
    int64_t a = (int64_t)((double)(mono - c->mono) * c->speed);
    return a < 0 ? 0 : (a > kMaxAheadUs ? kMaxAheadUs : a);
}

int64_t xb_proc_now(const xb_proc_t *p)
{
    const xb_set_clock_t *c = &p->clock;
    if (c->mode == XB_CLOCK_WALL)
        return xb_now_utime();
    if (!c->have)
        return 0;
    int64_t t = c->utime + ahead_us(c, xb_mono_utime());
    return t > c->floor ? t : c->floor;
}

bool xb_proc_clock_running(const xb_proc_t *p)
{
    return p->clock.mode == XB_CLOCK_WALL || p->clock.have;
}

int64_t xb_proc_timer_now(const xb_proc_t *p)
{
    return p->clock.mode == XB_CLOCK_WALL ? xb_mono_utime() : xb_proc_now(p);
}

int64_t xb_proc_clock_wait(const xb_proc_t *p, int64_t deadline)
{
    const xb_set_clock_t *c = &p->clock;
    int64_t now = xb_proc_timer_now(p);
    if (c->mode != XB_CLOCK_SIM || deadline <= now)
        return deadline <= now ? 0 : (c->mode == XB_CLOCK_WALL ? deadline - now : -1);
    if (!c->have || !extrapolates(c))
        return -1; /* only the next CLOCK moves the time */
    int64_t limit = c->utime + kMaxAheadUs;
    if (now >= limit)
        return -1;
    int64_t until = deadline < limit ? deadline : limit;
    int64_t w = (int64_t)((double)(until - now) / c->speed) + 1;
    return w < 100 ? 100 : w; /* never spin on rounding */
}

void xb_proc_clock_settle(xb_proc_t *p)
{
    if (p->clock.mode == XB_CLOCK_SIM && p->clock.have)
        p->clock.floor = xb_proc_now(p);
}

void xb_proc_rephase_timers(xb_proc_t *p)
{
    int64_t now = xb_proc_timer_now(p);
    for (int i = 0; i < p->num_timers; i++)
        if (p->timers[i].armed && p->timers[i].period_us > 0)
            p->timers[i].next_utime = now + p->timers[i].period_us;
    p->last_status_utime = 0;
}

/* A CLOCK smaller in seq, or far behind the time we have, comes from a new
 * simulator: the time starts again there. */
static bool restarted(const xb_set_clock_t *c, const xb_clock_t *m)
{
    return c->have && (m->seq < c->seq || m->utime < c->floor - 1000000);
}

static void on_clock(void *ctx, const char *channel, const void *msg, int64_t recv_utime)
{
    (void)channel, (void)recv_utime;
    xb_proc_t *p = ctx;
    const xb_clock_t *m = msg;
    xb_set_clock_t *c = &p->clock;
    if (c->mode != XB_CLOCK_SIM)
        return; /* the simulator hears its own CLOCK */
    /* Times in (0, 2^62) us, a speed a simulator can have: else not a clock. */
    if (m->utime <= 0 || m->utime >= ((int64_t)1 << 62) || !(m->speed >= 0 && m->speed <= 1e6)) {
        xb_proc_bad_input(p, "CLOCK: utime %lld, speed %g: not a clock, ignored", (long long)m->utime, m->speed);
        return;
    }
    bool first = !c->have, again = restarted(c, m);
    int64_t before = first ? 0 : xb_proc_now(p);
    c->utime = m->utime;
    c->mono = xb_mono_utime();
    c->seq = m->seq;
    c->speed = m->speed;
    c->lockstep = m->lockstep;
    c->paused = m->paused;
    c->have = true;
    /* The run-on beyond the previous CLOCK is not taken back. */
    c->floor = again || first || before < m->utime ? m->utime : before;
    if (again) {
        c->restarts++;
        fprintf(stderr, "%s: CLOCK started again at seq %lld (a new simulator?): timers re-phased\n", p->name,
                (long long)m->seq);
    }
    if (first || again) {
        xb_proc_rephase_timers(p);
        xb_proc_lockstep_send_join(p); /* now the simulator surely listens */
    }
    if (m->lockstep && !m->paused)
        p->ls.tick_due = m->utime; /* answered after this round's timers */
}

int xb_proc_clock_init(xb_proc_t *p)
{
    const char *mode = getenv("XB_CLOCK");
    p->clock.mode = XB_CLOCK_WALL;
    if (!mode || !*mode || !strcmp(mode, "wall"))
        return 0;
    if (strcmp(mode, "sim")) {
        fprintf(stderr, "%s: XB_CLOCK='%s' is neither wall nor sim\n", p->name, mode);
        return -1;
    }
    p->clock.mode = XB_CLOCK_SIM;
    return xb_proc_add_sub(p, "CLOCK", XB_MSG(clock_t), on_clock, NULL, p, true) < 0 ? -1 : 0;
}

void xb_proc_drive_clock(xb_proc_t *p, int64_t utime)
{
    xb_set_clock_t *c = &p->clock;
    bool first = !c->have || c->mode != XB_CLOCK_SOURCE;
    c->mode = XB_CLOCK_SOURCE;
    c->have = true;
    c->utime = c->floor = utime;
    if (first)
        xb_proc_rephase_timers(p);
}

static int add_timer(xb_proc_t *p, int64_t period_us, bool armed, xb_timer_fn fn, void *ctx)
{
    if (p->num_timers >= XB_MAX_TIMERS)
        return -1;
    xb_timer_t *t = &p->timers[p->num_timers];
    *t = (xb_timer_t){period_us, xb_proc_timer_now(p) + period_us, armed, fn, ctx};
    return p->num_timers++;
}

int xb_proc_add_timer(xb_proc_t *p, double period_s, xb_timer_fn fn, void *ctx)
{
    if (!(period_s > 0) || period_s * 1e6 < 1)
        return -1;
    return add_timer(p, (int64_t)(period_s * 1e6), true, fn, ctx);
}

int xb_proc_add_alarm(xb_proc_t *p, xb_timer_fn fn, void *ctx)
{
    return add_timer(p, 0, false, fn, ctx);
}

void xb_proc_alarm(xb_proc_t *p, int idx, int64_t utime)
{
    if (idx < 0 || idx >= p->num_timers || p->timers[idx].period_us > 0)
        return;
    xb_timer_t *t = &p->timers[idx];
    t->armed = utime != 0;
    /* Set-clock time -> timer clock (the same, except in wall mode). */
    t->next_utime = p->clock.mode == XB_CLOCK_WALL ? xb_mono_utime() + (utime - xb_now_utime()) : utime;
}
