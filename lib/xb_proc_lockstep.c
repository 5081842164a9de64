/* A process's side of the lockstep protocol (xb_proc.h, docs/DEVELOPING.md
 * "Lockstep"): JOIN when the loop starts, again at the first CLOCK (then the
 * simulator surely listens) and with every PROC_STATUS (so a simulator or
 * radio started later learns of it); TICK after each lockstep CLOCK, once
 * the timers due by it have run (what they publish then reaches everyone
 * before the frame); ANSWER per frame; LEAVE at the end. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "xb_lockstep_t.h"
#include "xb_msg_types.h"
#include "xb_proc_internal.h"

void xb_proc_lockstep_init(xb_proc_t *p)
{
    const char *ls = getenv("XB_LOCKSTEP");
    p->ls.on = ls && !strcmp(ls, "1");
}

bool xb_proc_lockstep(const xb_proc_t *p) { return p->ls.on; }

void xb_proc_lockstep_join(xb_proc_t *p, const char *answers, const char *publishes)
{
    p->ls.declared = true;
    snprintf(p->ls.answers, sizeof p->ls.answers, "%s", answers ? answers : "");
    snprintf(p->ls.publishes, sizeof p->ls.publishes, "%s", publishes ? publishes : "");
}

static void send(xb_proc_t *p, int8_t kind, int64_t frame_utime)
{
    xb_lockstep_t m;
    memset(&m, 0, sizeof m);
    m.utime = xb_proc_now(p);
    m.seq = p->ls.seq++;
    m.source = p->name;
    m.pid = (int32_t)getpid();
    m.kind = kind;
    m.frame_utime = frame_utime;
    m.answers = p->ls.answers;
    m.publishes = p->ls.publishes;
    m.num_members = 0;
    m.members = NULL;
    xb_proc_publish(p, "LOCKSTEP", XB_MSG(lockstep_t), &m);
}

void xb_proc_lockstep_send_join(xb_proc_t *p)
{
    /* The simulator drives the clock: it is the one others join. */
    if (!p->ls.on || p->clock.mode == XB_CLOCK_SOURCE)
        return;
    send(p, XB_LOCKSTEP_T_KIND_JOIN, 0);
    p->ls.joins++;
}

void xb_proc_answered(xb_proc_t *p, int64_t frame_utime)
{
    if (p->ls.on && p->ls.declared && p->clock.mode != XB_CLOCK_SOURCE)
        send(p, XB_LOCKSTEP_T_KIND_ANSWER, frame_utime);
}

void xb_proc_lockstep_tick(xb_proc_t *p)
{
    int64_t t = p->ls.tick_due;
    p->ls.tick_due = 0;
    if (t && p->ls.on && p->ls.declared && p->clock.mode == XB_CLOCK_SIM)
        send(p, XB_LOCKSTEP_T_KIND_TICK, t);
}

void xb_proc_lockstep_leave(xb_proc_t *p)
{
    if (p->ls.on && p->started && p->clock.mode != XB_CLOCK_SOURCE)
        send(p, XB_LOCKSTEP_T_KIND_LEAVE, 0);
}
