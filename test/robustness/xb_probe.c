/* xb-probe TARGET: the probe suite's driver (docs/robustness.md).  For every
 * channel the running process TARGET subscribes to it publishes every probe
 * of probe_gen.h, each followed by one valid input that TARGET answers with
 * a message naming that input (probe_targets.h).  Then it checks:
 *   - every probe is counted: TARGET's PROC_STATUS bad_input grew by at
 *     least the number of probes;
 *   - TARGET answered the valid input after every probe; the answer's delay
 *     is measured between the follow-up's send and the answer's arrival on
 *     this driver's clock and printed (median, 99th percentile, maximum);
 *   - no message took TARGET longer than 100 ms to handle: its own handler
 *     time (PROC_STATUS loop_time_max, every report during the run) — the
 *     process's measurement, so a loaded test machine delaying this driver
 *     cannot fail the test and a process stalled by a probe cannot pass it.
 * Prints one RESULT line; exit 0, or 1 naming what failed.
 *   xb-probe TARGET [--max-truncations N] [--seed S] [--answer-timeout S] */
#define _GNU_SOURCE
#include <getopt.h>
#include <lcm/lcm.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "probe_gen.h"
#include "probe_targets.h"
#include "xb_msg_types.h"
#include "xb_opt.h"
#include "xb_proc_status_t.h"

#define MAX_HANDLER_S 0.1

typedef struct {
    const probe_target_t *t;
    lcm_t *lcm;
    bool have_status;
    int64_t bad_input, bad_base;
    double loop_max;
    char last_error[256];
    int64_t want;     /* follow-up waiting for its answer, -1 = none */
    bool answered;
    int64_t answer_bad; /* answer-channel messages that failed checked decoding (a bug in TARGET) */
} driver_t;

static int64_t mono_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

static int64_t wall_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

static void on_status(const lcm_recv_buf_t *rb, const char *ch, void *ctx)
{
    (void)ch;
    driver_t *d = ctx;
    xb_proc_status_t st;
    if (xb_msg_decode(XB_MSG(proc_status_t), rb->data, (int)rb->data_size, &st, NULL, 0) < 0)
        return;
    if (!strcmp(st.name, d->t->name)) {
        if (!d->have_status)
            d->bad_base = st.bad_input;
        d->have_status = true;
        d->bad_input = st.bad_input;
        if (st.loop_time_max > d->loop_max)
            d->loop_max = st.loop_time_max;
        snprintf(d->last_error, sizeof d->last_error, "%s", st.last_error);
    }
    xb_msg_free(XB_MSG(proc_status_t), &st);
}

static void on_answer(const lcm_recv_buf_t *rb, const char *ch, void *ctx)
{
    (void)ch;
    driver_t *d = ctx;
    void *m = calloc(1, d->t->answer_type->c_size);
    if (xb_msg_decode(d->t->answer_type, rb->data, (int)rb->data_size, m, NULL, 0) < 0) {
        d->answer_bad++;
    } else {
        if (d->want >= 0 && d->t->answers(m, d->want))
            d->answered = true;
        xb_msg_free(d->t->answer_type, m);
    }
    free(m);
}

/* Handles LCM until done() or the deadline; true if done. */
static bool pump(driver_t *d, int64_t timeout_us, bool (*done)(const driver_t *))
{
    int64_t end = mono_us() + timeout_us;
    while (!done(d)) {
        int64_t left = end - mono_us();
        if (left <= 0)
            return false;
        lcm_handle_timeout(d->lcm, (int)(left / 1000 + 1));
    }
    return true;
}

static bool got_status(const driver_t *d) { return d->have_status; }
static bool got_answer(const driver_t *d) { return d->answered; }

static int64_t g_need;
static bool counted(const driver_t *d) { return d->bad_input - d->bad_base >= g_need; }

static uint8_t g_buf[1 << 22];

/* Publishes follow-up i and waits for its answer; the delay in us, or -1. */
static int64_t follow_up(driver_t *d, int64_t i, int64_t timeout_us)
{
    static int64_t last_sent;
    while (mono_us() - last_sent < d->t->min_gap_us)
        lcm_handle_timeout(d->lcm, 1);
    last_sent = mono_us();
    const char *ch;
    int n = d->t->follow(i, wall_us(), g_buf, sizeof g_buf, &ch);
    d->want = i;
    d->answered = false;
    int64_t t0 = mono_us();
    lcm_publish(d->lcm, ch, g_buf, (unsigned)n);
    bool ok = pump(d, timeout_us, got_answer);
    d->want = -1;
    return ok ? mono_us() - t0 : -1;
}

/* Probes are made from one base message but sent over seconds: their utime
 * moves with the clock, so that only the time probes are off it. */
static void restamp(const xb_msg_type_t *t, uint8_t *b, int len, int64_t delta)
{
    if (t->utime_at < 0 || len < t->utime_at + 8 || len < 8 || xb_msg_type_of(b, len) != t)
        return;
    uint64_t v = 0;
    for (int i = 0; i < 8; i++)
        v = v << 8 | b[t->utime_at + i];
    v += (uint64_t)delta;
    for (int i = 7; i >= 0; i--, v >>= 8)
        b[t->utime_at + i] = (uint8_t)v;
}

static int cmp64(const void *a, const void *b)
{
    int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    static const struct option lo[] = {{"max-truncations", required_argument, 0, 'm'},
                                       {"seed", required_argument, 0, 's'},
                                       {"answer-timeout", required_argument, 0, 'a'},
                                       {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    int max_trunc = 600, seed = 1;
    double answer_timeout = 2.0;
    for (int c; (c = getopt_long(argc, argv, "", lo, NULL)) != -1;) {
        if ((c == 'm' && xb_opt_int("xb-probe", "--max-truncations", optarg, 16, 1 << 24, &max_trunc)) ||
            (c == 's' && xb_opt_int("xb-probe", "--seed", optarg, 0, 1 << 30, &seed)) ||
            (c == 'a' && xb_opt_double("xb-probe", "--answer-timeout", optarg, 0.01, 60, &answer_timeout)))
            return 1;
        if (c == 'h' || c == '?') {
            fprintf(c == 'h' ? stdout : stderr, "usage: xb-probe TARGET [--max-truncations N] [--seed S]\n"
                    "  TARGET: %s\n", probe_target_names());
            return c == 'h' ? 0 : 2;
        }
    }
    setvbuf(stdout, NULL, _IOLBF, 0);
    bool verbose = getenv("XB_PROBE_VERBOSE") != NULL;
    const char *only = getenv("XB_PROBE_ONLY"); /* one channel, to find an uncounted probe */
    driver_t d = {.want = -1};
    if (optind != argc - 1 || !(d.t = probe_target(argv[optind]))) {
        fprintf(stderr, "xb-probe: name one TARGET of: %s\n", probe_target_names());
        return 2;
    }
    d.lcm = lcm_create(NULL);
    if (!d.lcm) {
        fprintf(stderr, "xb-probe: cannot open LCM\n");
        return 1;
    }
    lcm_subscribe(d.lcm, "PROC_STATUS", on_status, &d);
    if (d.t->answer_channel)
        lcm_subscribe(d.lcm, d.t->answer_channel, on_answer, &d);
    if (!pump(&d, 15000000, got_status)) {
        fprintf(stderr, "xb-probe: no PROC_STATUS from %s within 15 s\n", d.t->name);
        return 1;
    }
    int64_t timeout = (int64_t)(answer_timeout * 1e6), follow = 0;
    /* ready: answering before the first probe */
    if (d.t->follow) {
        bool ready = false;
        for (int k = 0; k < 50 && !ready; k++)
            ready = follow_up(&d, follow++, 200000) >= 0;
        if (!ready) {
            fprintf(stderr, "xb-probe: %s does not answer valid input before any probe\n", d.t->name);
            return 1;
        }
    }
    int kinds[PROBE_KINDS] = {0}, total = 0, unanswered = 0;
    int64_t *delay = NULL;
    int ndelay = 0;
    char first_unanswered[160] = "";
    for (int k = 0; k < d.t->num_inputs; k++) {
        const probe_input_t *in = &d.t->inputs[k];
        if (only && strcmp(only, in->channel))
            continue;
        int64_t base_utime = wall_us();
        int n = d.t->base(k, base_utime, g_buf, sizeof g_buf);
        probe_list_t l = {0};
        if (probe_generate(&l, in->type, g_buf, n, max_trunc, (unsigned)(seed + k)) < 0) {
            fprintf(stderr, "xb-probe: the base message of %s is not a valid %s\n", in->channel, in->type->name);
            return 1;
        }
        for (int v = 1; d.t->value; v++) {
            const char *what = "";
            int vn = d.t->value(k, v, base_utime, g_buf, sizeof g_buf, &what);
            if (!vn)
                break;
            probe_add(&l, PROBE_VALUE, g_buf, vn, "%s", what);
        }
        delay = realloc(delay, sizeof *delay * (size_t)(ndelay + l.n));
        for (int i = 0; i < l.n; i++) {
            const probe_t *p = &l.p[i];
            int64_t now = wall_us();
            restamp(in->type, p->data, p->len, now - base_utime); /* each probe once, from the base's time */
            lcm_publish(d.lcm, in->channel, p->data, (unsigned)p->len);
            kinds[p->kind]++;
            total++;
            if (!d.t->follow) {
                lcm_handle_timeout(d.lcm, 1);
                continue;
            }
            int64_t us = follow_up(&d, follow++, timeout);
            if (verbose)
                printf("  %s: %s: answer %.2f ms\n", in->channel, p->what, (double)us * 1e-3);
            if (us < 0 && !unanswered++)
                snprintf(first_unanswered, sizeof first_unanswered, "%s: %s", in->channel, p->what);
            if (us >= 0)
                delay[ndelay++] = us;
        }
        printf("%s: %s: %d probes\n", d.t->name, in->channel, l.n);
        probe_list_free(&l);
    }
    /* the reports of the last second */
    g_need = total;
    for (int k = 0; k < PROBE_KINDS; k++)
        if (d.t->uncounted_kinds & 1u << k) {
            g_need -= kinds[k];
            printf("%s: the %d %s probes need not be counted (probe_targets)\n", d.t->name, kinds[k],
                   probe_kind_names[k]);
        }
    bool all_counted = pump(&d, 3500000, counted);
    int64_t last = mono_us() + 1100000;
    while (mono_us() < last)
        lcm_handle_timeout(d.lcm, 100);
    qsort(delay, (size_t)ndelay, sizeof *delay, cmp64);
    double med = ndelay ? (double)delay[ndelay / 2] * 1e-3 : 0, p99 = ndelay ? (double)delay[ndelay * 99 / 100] * 1e-3 : 0,
           mx = ndelay ? (double)delay[ndelay - 1] * 1e-3 : 0;
    printf("%s: probes", d.t->name);
    for (int k = 0; k < PROBE_KINDS; k++)
        printf(" %s %d", probe_kind_names[k], kinds[k]);
    printf("\n%s: bad_input +%lld for %d probes; last_error: %s\n", d.t->name, (long long)(d.bad_input - d.bad_base),
           total, d.last_error);
    bool ok = all_counted && !unanswered && d.loop_max <= MAX_HANDLER_S && !d.answer_bad;
    printf("RESULT %s: %d probes, %s, %s; answer delay median %.2f ms, p99 %.2f ms, max %.2f ms; handler time max "
           "%.2f ms%s\n",
           d.t->name, total, all_counted ? "all counted" : "NOT all counted",
           !d.t->follow ? "no answers to check" : unanswered ? "SOME UNANSWERED" : "every follow-up answered", med, p99,
           mx, d.loop_max * 1e3, ok ? "" : " -- FAILED");
    if (unanswered)
        printf("%s: %d follow-ups unanswered within %.1f s, the first after %s\n", d.t->name, unanswered,
               answer_timeout, first_unanswered);
    if (d.loop_max > MAX_HANDLER_S)
        printf("%s: a message took %.1f ms to handle (limit %.0f ms)\n", d.t->name, d.loop_max * 1e3,
               MAX_HANDLER_S * 1e3);
    if (d.answer_bad)
        printf("%s: %lld answers on %s failed checked decoding\n", d.t->name, (long long)d.answer_bad,
               d.t->answer_channel);
    free(delay);
    lcm_destroy(d.lcm);
    return ok ? 0 : 1;
}
