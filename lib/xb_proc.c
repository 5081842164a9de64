/* The harness core: init, checked subscriptions, publishing, bad-input and
 * seq counting, PROC_STATUS and the loop (xb_proc.h).  The clock, lockstep
 * and input recording live in xb_proc_clock.c, xb_proc_lockstep.c and
 * xb_proc_inputs.c. */
#define _GNU_SOURCE
#include "xb_proc.h"

#include <errno.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <time.h>
#include <unistd.h>

#include "xb_auth.h"
#include "xb_msg_types.h"
#include "xb_proc_internal.h"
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

int64_t xb_mono_utime(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

/* Time sanity (docs/robustness.md): $XB_MAX_SKEW seconds (0 = off); by
 * default on with the simulated clock, where every message of the set is
 * stamped on the one CLOCK, and off on the wall clock, where a replayed log
 * or another machine's clock may carry other times (launch's live profile
 * turns it on). */
#define XB_SIM_MAX_SKEW_US 2000000

/* -1 (after a one-line error naming the variable) when $XB_MAX_SKEW is set
 * but not a number of seconds: a typo must not silently leave the check at
 * its default (docs/robustness.md, options are errors, exit 1). */
static int64_t default_max_skew(const char *name)
{
    const char *env = getenv("XB_MAX_SKEW");
    if (env && *env) {
        char *end;
        double s = strtod(env, &end);
        if (!*end && s >= 0 && s < 1e9)
            return (int64_t)(s * 1e6);
        fprintf(stderr, "%s: XB_MAX_SKEW '%s' is not a number of seconds (0 = off)\n", name, env);
        return -1;
    }
    const char *clock = getenv("XB_CLOCK");
    return clock && !strcmp(clock, "sim") ? XB_SIM_MAX_SKEW_US : 0;
}

static int load_keys(xb_proc_t *p)
{
    const char *dir = getenv("XB_AUTH_KEYS");
    if (!dir || !*dir)
        return 0;
    char err[512];
    p->auth = malloc(sizeof *p->auth);
    if (!p->auth || xb_auth_load_dir(p->auth, dir, err, sizeof err)) {
        fprintf(stderr, "%s: %s\n", p->name, p->auth ? err : "out of memory for the keys");
        free(p->auth);
        p->auth = NULL;
        return -1;
    }
    return 0;
}

static void status_tick(void *ctx, int64_t now)
{
    xb_proc_t *p = ctx;
    xb_proc_publish_status(p, now);
    /* A simulator or radio that started after us learns of us within a second. */
    xb_proc_lockstep_send_join(p);
}

int xb_proc_init(xb_proc_t *p, const char *name, const char *lcm_url)
{
    memset(p, 0, sizeof *p);
    p->extra_fd = -1;
    snprintf(p->name, sizeof p->name, "%s", name);
    p->max_skew_us = default_max_skew(p->name);
    if (p->max_skew_us < 0 || load_keys(p))
        return -1;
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
    if (xb_proc_clock_init(p)) {
        xb_proc_destroy(p);
        return -1;
    }
    xb_proc_lockstep_init(p);
    p->status_timer = xb_proc_add_timer(p, 1.0, status_tick, p);
    return 0;
}

void xb_proc_destroy(xb_proc_t *p)
{
    if (p->lcm)
        xb_proc_lockstep_leave(p);
    /* Released here, never from inside a handler (DESIGN.md §7). */
    for (int i = 0; i < p->num_subs; i++)
        if (p->subs[i].lcm_sub)
            lcm_unsubscribe(p->lcm, p->subs[i].lcm_sub);
    p->num_subs = 0;
    if (p->lcm)
        lcm_destroy(p->lcm);
    p->lcm = NULL;
    free(p->auth);
    p->auth = NULL;
    xb_proc_inputs_free(p);
}

int xb_proc_time_option(int c, const char *arg)
{
    if (c == XB_OPT_LOCKSTEP) {
        setenv("XB_LOCKSTEP", "1", 1);
        return 1;
    }
    if (c != XB_OPT_CLOCK)
        return 0;
    if (strcmp(arg, "wall") && strcmp(arg, "sim")) {
        fprintf(stderr, "--clock: '%s' is neither wall nor sim\n", arg);
        return -1;
    }
    setenv("XB_CLOCK", arg, 1);
    return 1;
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

static int64_t count_gaps(xb_proc_t *p, xb_seq_t *s, int64_t seq)
{
    int64_t missed = 0;
    /* Unsigned: a seq of 2^63-1 after a negative one must not overflow.  A
     * jump beyond XB_SEQ_MAX_GAP is a corrupt or foreign seq, not that many
     * messages lost (those would have shown as bad input or silence). */
    uint64_t step = (uint64_t)seq - (uint64_t)s->last;
    if (s->seen && seq > s->last && step > 1 && step - 1 <= XB_SEQ_MAX_GAP)
        missed = (int64_t)(step - 1);
    /* A restarted publisher begins again at 0: not a gap. */
    s->last = seq;
    s->seen = true;
    p->seq_gaps += missed;
    return missed;
}

int64_t xb_proc_seq(xb_proc_t *p, xb_seq_t *s, int64_t seq)
{
    p->messages_in++;
    p->window_in++;
    return count_gaps(p, s, seq);
}

/* The seq record of one sender on one channel; a full table recycles its
 * entries in turn, so a flood of invented sender names cannot grow it. */
static xb_seq_t *seq_of(xb_proc_t *p, const char *channel, const char *source)
{
    char key[sizeof p->seqs[0].key];
    snprintf(key, sizeof key, "%s/%s", channel, source);
    for (int i = 0; i < p->num_seqs; i++)
        if (!strcmp(p->seqs[i].key, key))
            return &p->seqs[i].seq;
    xb_seq_key_t *k;
    if (p->num_seqs < XB_MAX_SEQ_KEYS) {
        k = &p->seqs[p->num_seqs++];
    } else {
        k = &p->seqs[p->next_seq_evict];
        p->next_seq_evict = (p->next_seq_evict + 1) % XB_MAX_SEQ_KEYS;
    }
    memset(k, 0, sizeof *k);
    snprintf(k->key, sizeof k->key, "%s", key);
    return &k->seq;
}

/* Checks, counts and times one message; false if it must not be used. */
static bool accept_message(xb_proc_t *p, const xb_proc_sub_t *s, const char *channel, const void *data, int len)
{
    const xb_msg_type_t *t = s->type;
    char why[256];
    if (xb_msg_check_values(t, data, len, why, sizeof why) < 0) {
        xb_proc_bad_input(p, "%s: %s", channel, why);
        return false;
    }
    p->messages_in++;
    if (!s->internal)
        p->window_in++;
    if (t->seq_at >= 0) {
        char source[64];
        xb_msg_sender(t, data, len, source, sizeof source);
        count_gaps(p, seq_of(p, channel, source), xb_msg_peek_i64(data, len, t->seq_at));
    }
    /* CLOCK and LOCKSTEP have their own time rules (a new simulator starts far back; a member
     * joins before its clock runs, stamping 0), also where a process subscribes to them itself. */
    if (p->max_skew_us > 0 && t->utime_at >= 0 && !s->internal && t != XB_MSG(lockstep_t) &&
        t != XB_MSG(clock_t) && xb_proc_clock_running(p)) {
        int64_t now = xb_proc_now(p), utime = xb_msg_peek_i64(data, len, t->utime_at);
        /* compared without a difference: utime may be anything, now and the limit are sane */
        if (utime > now + p->max_skew_us || utime < now - p->max_skew_us) {
            xb_proc_bad_input(p, "%s: utime %.3f s from the clock (limit %.3f s)", channel,
                              ((double)utime - (double)now) * 1e-6, (double)p->max_skew_us * 1e-6);
            return false;
        }
    }
    return true;
}

/* With keys on: the signature, time window and freshness of a command
 * (xb_auth.h); the decoded message is kept for a decoding subscriber. */
static bool authentic(xb_proc_t *p, const xb_proc_sub_t *s, const char *channel, const void *msg)
{
    const xb_auth_key_t *k = xb_auth_key_for(p->auth, channel);
    char why[256];
    if (!k || xb_auth_verify(p->auth, k, channel, s->type, msg, xb_proc_now(p), why, sizeof why) == 0)
        return true;
    xb_proc_bad_input(p, "%s", why);
    return false;
}

static void on_lcm_message(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    xb_proc_sub_t *s = user;
    xb_proc_t *p = s->proc;
    if (!accept_message(p, s, channel, rb->data, (int)rb->data_size))
        return;
    bool check_auth = p->auth && xb_auth_type(s->type) && xb_auth_key_for(p->auth, channel);
    if (s->raw && !check_auth) {
        if (s->record)
            xb_proc_inputs_note(p, channel, rb->data, (int)rb->data_size);
        s->raw(s->ctx, channel, rb->data, (int)rb->data_size, rb->recv_utime);
        return;
    }
    void *msg = calloc(1, s->type->c_size);
    if (!msg) {
        xb_proc_bad_input(p, "%s: out of memory for a %s", channel, s->type->name);
        return;
    }
    if (s->type->c_decode(rb->data, 0, (int)rb->data_size, msg) == (int)rb->data_size) {
        if (!check_auth || authentic(p, s, channel, msg)) {
            if (s->record) /* what was consumed: never a refused command */
                xb_proc_inputs_note(p, channel, rb->data, (int)rb->data_size);
            if (s->raw)
                s->raw(s->ctx, channel, rb->data, (int)rb->data_size, rb->recv_utime);
            else
                s->fn(s->ctx, channel, msg, rb->recv_utime);
        }
        s->type->c_cleanup(msg);
    } else {
        xb_proc_bad_input(p, "%s: %s decoder disagrees with the schema", channel, s->type->name);
    }
    free(msg);
}

int xb_proc_add_sub(xb_proc_t *p, const char *channel, const xb_msg_type_t *t, xb_msg_fn fn, xb_raw_fn raw,
                    void *ctx, bool internal)
{
    if (p->num_subs >= XB_MAX_SUBS) {
        fprintf(stderr, "%s: more than %d subscriptions\n", p->name, XB_MAX_SUBS);
        return -1;
    }
    xb_proc_sub_t *s = &p->subs[p->num_subs];
    *s = (xb_proc_sub_t){p, t, fn, raw, ctx, NULL, internal, false};
    s->lcm_sub = lcm_subscribe(p->lcm, channel, on_lcm_message, s);
    if (!s->lcm_sub) {
        fprintf(stderr, "%s: cannot subscribe to %s\n", p->name, channel);
        return -1;
    }
    /* LCM's default of 30 queued messages loses input whenever the machine
     * holds a process back for a few ms at full speed; frames set 1-2. */
    lcm_subscription_set_queue_capacity(s->lcm_sub, XB_QUEUE_DEFAULT);
    return p->num_subs++;
}

int xb_proc_subscribe(xb_proc_t *p, const char *channel, const xb_msg_type_t *t, xb_msg_fn fn, void *ctx)
{
    return xb_proc_add_sub(p, channel, t, fn, NULL, ctx, false) < 0 ? -1 : 0;
}

int xb_proc_subscribe_raw(xb_proc_t *p, const char *channel, const xb_msg_type_t *t, xb_raw_fn fn, void *ctx)
{
    return xb_proc_add_sub(p, channel, t, NULL, fn, ctx, false) < 0 ? -1 : 0;
}

void xb_proc_queue_capacity(xb_proc_t *p, int n)
{
    if (p->num_subs > 0)
        lcm_subscription_set_queue_capacity(p->subs[p->num_subs - 1].lcm_sub, n);
}

static int publish_bytes(xb_proc_t *p, const char *channel, const void *data, int len)
{
    int rc = lcm_publish(p->lcm, channel, data, (unsigned)len);
    if (rc == 0)
        p->messages_out++;
    else
        fprintf(stderr, "%s: cannot publish %d bytes on %s\n", p->name, len, channel);
    return rc;
}

int xb_proc_publish_raw(xb_proc_t *p, const char *channel, const void *data, int len)
{
    /* Keys on: a command encoded by a C++ agent is signed like any other. */
    const xb_msg_type_t *t = p->auth ? xb_msg_type_of(data, len) : NULL;
    if (!t || !xb_auth_type(t) || !xb_auth_key_for(p->auth, channel))
        return publish_bytes(p, channel, data, len);
    void *msg = calloc(1, t->c_size);
    char why[256];
    int rc = -1;
    if (msg && xb_msg_decode(t, data, len, msg, why, sizeof why) == 0) {
        rc = xb_proc_publish(p, channel, t, msg);
        xb_msg_free(t, msg);
    } else {
        fprintf(stderr, "%s: cannot sign a malformed %s on %s\n", p->name, t->name, channel);
    }
    free(msg);
    return rc;
}

int xb_proc_publish(xb_proc_t *p, const char *channel, const xb_msg_type_t *t, const void *msg)
{
    /* Keys on: a shallow copy carries the signature (xb_auth.h). */
    const xb_auth_key_t *k = p->auth && xb_auth_type(t) ? xb_auth_key_for(p->auth, channel) : NULL;
    _Alignas(16) uint8_t copy[512];
    uint8_t mac[XB_AUTH_MAC_LEN];
    if (k) {
        if (t->c_size > sizeof copy || (memcpy(copy, msg, t->c_size), xb_auth_sign(k, channel, t, copy, mac))) {
            fprintf(stderr, "%s: cannot sign a %s on %s\n", p->name, t->name, channel);
            return -1;
        }
        msg = copy;
    }
    int n = t->c_encoded_size(msg);
    void *buf = malloc((size_t)n);
    int rc = -1;
    if (buf && t->c_encode(buf, 0, n, msg) == n)
        rc = publish_bytes(p, channel, buf, n);
    else
        fprintf(stderr, "%s: cannot encode a %s for %s\n", p->name, t->name, channel);
    free(buf);
    return rc;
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
    xb_proc_publish(p, "PROC_STATUS", XB_MSG(proc_status_t), &st);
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

/* Wall microseconds until the next timer falls due; -1 = none foreseeable. */
static int64_t next_wait(const xb_proc_t *p)
{
    int64_t best = -1;
    for (int i = 0; i < p->num_timers; i++) {
        if (!p->timers[i].armed)
            continue;
        int64_t w = xb_proc_clock_wait(p, p->timers[i].next_utime);
        if (w >= 0 && (best < 0 || w < best))
            best = w;
    }
    return best;
}

static void run_due_timers(xb_proc_t *p)
{
    if (!xb_proc_clock_running(p))
        return; /* before the first CLOCK nothing time-driven runs */
    for (int i = 0; i < p->num_timers; i++) {
        xb_timer_t *t = &p->timers[i];
        int64_t tnow = xb_proc_timer_now(p);
        if (!t->armed || tnow < t->next_utime)
            continue;
        if (t->period_us > 0) {
            /* Keep the phase; skip missed ticks rather than bursting. */
            t->next_utime += t->period_us;
            if (t->next_utime <= tnow)
                t->next_utime = tnow + t->period_us;
        } else {
            t->armed = false;
        }
        t->fn(t->ctx, xb_proc_now(p));
    }
}

static void handle_lcm(xb_proc_t *p)
{
    int64_t t0 = xb_mono_utime();
    lcm_handle(p->lcm);
    double busy = (double)(xb_mono_utime() - t0) * 1e-6;
    p->busy_sum += busy;
    if (busy > p->busy_max)
        p->busy_max = busy;
}

/* Before the set's clock runs, a process still wakes now and then: signals,
 * and the JOIN it repeats until a simulator hears it. */
#define XB_IDLE_WAIT_US 500000

int xb_proc_poll(xb_proc_t *p, int64_t max_wait_us)
{
    if (!p->started) {
        p->started = true;
        xb_proc_lockstep_send_join(p);
    }
    int fd = lcm_get_fileno(p->lcm);
    int64_t wait = next_wait(p);
    if (wait < 0 || wait > XB_IDLE_WAIT_US)
        wait = XB_IDLE_WAIT_US;
    if (max_wait_us >= 0 && wait > max_wait_us)
        wait = max_wait_us;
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
    bool handled = rc > 0 && FD_ISSET(fd, &fds);
    if (handled)
        handle_lcm(p);
    if (rc > 0 && p->extra_fd >= 0 && FD_ISSET(p->extra_fd, &fds))
        p->extra_fn(p->extra_ctx, p->extra_fd);
    xb_proc_clock_settle(p);
    run_due_timers(p);
    xb_proc_lockstep_tick(p);
    return handled ? 1 : 0;
}

int xb_proc_run(xb_proc_t *p)
{
    while (!g_stop)
        if (xb_proc_poll(p, -1) < 0)
            return -1;
    return 0;
}
