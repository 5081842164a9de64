#define _GNU_SOURCE
#include "xb_proc.h"

#include <errno.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <sys/select.h>
#include <time.h>
#include <unistd.h>

#include "xb_proc_status_t.h"

/* The one piece of global state: a signal handler can reach nothing else. */
static volatile sig_atomic_t g_stop;

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
}

void xb_proc_stop(void) { g_stop = 1; }
bool xb_proc_stopping(void) { return g_stop != 0; }

int64_t xb_now_utime(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

static int64_t mono_utime(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

int xb_proc_init(xb_proc_t *p, const char *name, const char *lcm_url)
{
    memset(p, 0, sizeof *p);
    p->extra_fd = -1;
    snprintf(p->name, sizeof p->name, "%s", name);
    p->lcm = lcm_create(lcm_url);
    if (!p->lcm) {
        fprintf(stderr, "%s: cannot open LCM at '%s'\n", name, lcm_url ? lcm_url : "(LCM_DEFAULT_URL)");
        return -1;
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    signal(SIGPIPE, SIG_IGN);
    return 0;
}

void xb_proc_destroy(xb_proc_t *p)
{
    if (p->lcm)
        lcm_destroy(p->lcm);
    p->lcm = NULL;
}

void xb_proc_bad_input(xb_proc_t *p, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(p->last_error, sizeof p->last_error, fmt, ap);
    va_end(ap);
    p->bad_input++;
    fprintf(stderr, "%s: %s\n", p->name, p->last_error);
}

int64_t xb_proc_seq(xb_proc_t *p, xb_seq_t *s, int64_t seq)
{
    int64_t missed = 0;
    if (s->seen && seq > s->last + 1)
        missed = seq - s->last - 1;
    /* A restarted publisher begins again at 0: not a gap. */
    s->last = seq;
    s->seen = true;
    p->seq_gaps += missed;
    p->messages_in++;
    p->window_in++;
    return missed;
}

int xb_proc_add_timer(xb_proc_t *p, double period_s, xb_timer_fn fn, void *ctx)
{
    if (p->num_timers >= XB_MAX_TIMERS || period_s <= 0)
        return -1;
    xb_timer_t *t = &p->timers[p->num_timers++];
    t->period_us = (int64_t)(period_s * 1e6);
    t->next_utime = mono_utime() + t->period_us;
    t->fn = fn;
    t->ctx = ctx;
    return 0;
}

void xb_proc_publish_status(xb_proc_t *p, int64_t now)
{
    xb_proc_status_t st;
    memset(&st, 0, sizeof st);
    double window = p->last_status_utime ? (double)(now - p->last_status_utime) * 1e-6 : 1.0;
    st.utime = now;
    st.seq = p->status_seq++;
    st.name = p->name;
    st.pid = (int32_t)getpid();
    st.loop_time = p->window_in ? p->busy_sum / (double)p->window_in : 0.0;
    st.loop_time_max = p->busy_max;
    st.rate = window > 0 ? (double)p->window_in / window : 0.0;
    st.messages_in = p->messages_in;
    st.messages_out = p->messages_out;
    st.bad_input = p->bad_input;
    st.seq_gaps = p->seq_gaps;
    st.last_error = p->last_error;
    xb_proc_status_t_publish(p->lcm, "PROC_STATUS", &st);
    p->busy_sum = p->busy_max = 0;
    p->window_in = 0;
    p->last_status_utime = now;
}

void xb_proc_watch_fd(xb_proc_t *p, int fd, xb_fd_fn fn, void *ctx)
{
    p->extra_fd = fd;
    p->extra_fn = fn;
    p->extra_ctx = ctx;
}

static int64_t next_deadline(const xb_proc_t *p, int64_t status_due)
{
    int64_t d = status_due;
    for (int i = 0; i < p->num_timers; i++)
        if (p->timers[i].next_utime < d)
            d = p->timers[i].next_utime;
    return d;
}

static void run_due_timers(xb_proc_t *p, int64_t mono)
{
    for (int i = 0; i < p->num_timers; i++) {
        xb_timer_t *t = &p->timers[i];
        if (mono < t->next_utime)
            continue;
        t->fn(t->ctx, xb_now_utime());
        /* Keep the phase; skip missed ticks rather than bursting. */
        t->next_utime += t->period_us;
        if (t->next_utime <= mono)
            t->next_utime = mono + t->period_us;
    }
}

static void handle_lcm(xb_proc_t *p)
{
    int64_t t0 = mono_utime();
    lcm_handle(p->lcm);
    double busy = (double)(mono_utime() - t0) * 1e-6;
    p->busy_sum += busy;
    if (busy > p->busy_max)
        p->busy_max = busy;
}

int xb_proc_run(xb_proc_t *p)
{
    int fd = lcm_get_fileno(p->lcm);
    int64_t status_due = mono_utime() + 1000000;
    while (!g_stop) {
        int64_t now = mono_utime();
        int64_t wait = next_deadline(p, status_due) - now;
        if (wait < 0)
            wait = 0;
        fd_set fds;
        FD_ZERO(&fds);
        FD_SET(fd, &fds);
        int maxfd = fd;
        if (p->extra_fd >= 0) {
            FD_SET(p->extra_fd, &fds);
            maxfd = p->extra_fd > fd ? p->extra_fd : fd;
        }
        struct timeval tv = {(time_t)(wait / 1000000), (suseconds_t)(wait % 1000000)};
        int rc = select(maxfd + 1, &fds, NULL, NULL, &tv);
        if (rc < 0 && errno != EINTR) {
            fprintf(stderr, "%s: select: %s\n", p->name, strerror(errno));
            return -1;
        }
        if (rc > 0 && FD_ISSET(fd, &fds))
            handle_lcm(p);
        if (rc > 0 && p->extra_fd >= 0 && FD_ISSET(p->extra_fd, &fds))
            p->extra_fn(p->extra_ctx, p->extra_fd);
        now = mono_utime();
        run_due_timers(p, now);
        if (now >= status_due) {
            xb_proc_publish_status(p, xb_now_utime());
            status_due += 1000000;
            if (status_due <= now)
                status_due = now + 1000000;
        }
    }
    return 0;
}
