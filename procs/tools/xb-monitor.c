/* xb-monitor: one status line per second of the set's clock (the wall clock,
 * or the simulator's with --clock sim) from PROC_STATUS (and OBJECTS for the
 * vision-to-tracker latency), for scripts/launch and for anyone watching a
 * running system:
 *   12:00:01 up 4/4 sim tracker vision radio | in/s tracker 50 vision 50 | latency 11.8 ms | gaps 0 bad 0
 * On the simulator's clock the line starts with the simulated time and its
 * speed over the last line (x9.8: 9.8 simulated seconds per wall second).
 * Options: --expect N (processes expected), --lcm-url URL, --once (print a
 * line after the first second and exit), --clock, --lockstep. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "xb_objects_t.h"
#include "xb_msg_types.h"
#include "xb_opt.h"
#include "xb_proc.h"
#include "xb_proc_status_t.h"

#define MAX_PROCS 32

typedef struct {
    char name[64];
    double rate;
    int64_t gaps, bad, last_utime;
    char last_error[128];
} seen_t;

typedef struct {
    xb_proc_t proc;
    seen_t seen[MAX_PROCS];
    int n, expect, once;
    double latency;
    int64_t objects_utime;
    int64_t start_utime, last_line_utime, last_line_wall;
} monitor_t;

static seen_t *find(monitor_t *m, const char *name)
{
    for (int i = 0; i < m->n; i++)
        if (!strcmp(m->seen[i].name, name))
            return &m->seen[i];
    if (m->n == MAX_PROCS)
        return NULL;
    seen_t *s = &m->seen[m->n++];
    memset(s, 0, sizeof *s);
    snprintf(s->name, sizeof s->name, "%s", name);
    return s;
}

static void on_status(void *user, const char *ch, const void *msgp, int64_t recv_utime)
{
    (void)ch, (void)recv_utime;
    monitor_t *m = user;
    const xb_proc_status_t *msg = msgp;
    if (!strcmp(msg->name, m->proc.name))
        return;
    seen_t *s = find(m, msg->name);
    if (!s)
        return;
    s->rate = msg->rate;
    s->gaps = msg->seq_gaps;
    s->bad = msg->bad_input;
    s->last_utime = xb_proc_now(&m->proc);
    snprintf(s->last_error, sizeof s->last_error, "%s", msg->last_error);
}

static void on_objects(void *user, const char *ch, const void *msgp, int64_t recv_utime)
{
    (void)ch, (void)recv_utime;
    monitor_t *m = user;
    const xb_objects_t *msg = msgp;
    m->latency = msg->latency;
    m->objects_utime = xb_proc_now(&m->proc);
}

static void print_line(void *ctx, int64_t now)
{
    monitor_t *m = ctx;
    char up[512] = "", rates[512] = "";
    int alive = 0;
    int64_t gaps = 0, bad = 0;
    size_t u = 0, r = 0;
    for (int i = 0; i < m->n; i++) {
        seen_t *s = &m->seen[i];
        if (now - s->last_utime > 2500000) /* missed two reports: down */
            continue;
        alive++;
        gaps += s->gaps;
        bad += s->bad;
        u += (size_t)snprintf(up + u, u < sizeof up ? sizeof up - u : 0, " %s", s->name);
        r += (size_t)snprintf(rates + r, r < sizeof rates ? sizeof rates - r : 0, " %s %.0f", s->name, s->rate);
    }
    char clock[48];
    if (m->proc.clock.mode == XB_CLOCK_WALL) {
        time_t t = (time_t)(now / 1000000);
        strftime(clock, sizeof clock, "%H:%M:%S", localtime(&t));
    } else {
        int64_t wall = xb_now_utime();
        if (!m->start_utime)
            m->start_utime = now - 1000000;
        double ratio = m->last_line_wall && wall > m->last_line_wall
                           ? (double)(now - m->last_line_utime) / (double)(wall - m->last_line_wall)
                           : 0.0;
        snprintf(clock, sizeof clock, "sim %.0f s x%.1f", (double)(now - m->start_utime) * 1e-6, ratio);
        m->last_line_utime = now;
        m->last_line_wall = wall;
    }
    char lat[32] = "-";
    if (now - m->objects_utime < 2000000)
        snprintf(lat, sizeof lat, "%.1f ms", m->latency * 1e3);
    printf("%s up %d/%d%s | in/s%s | latency %s | gaps %lld bad %lld\n", clock, alive,
           m->expect ? m->expect : alive, up, rates, lat, (long long)gaps, (long long)bad);
    fflush(stdout);
    if (m->once)
        xb_proc_stop();
}

int main(int argc, char **argv)
{
    static monitor_t m;
    const char *url = NULL;
    static const struct option opts[] = {{"expect", required_argument, 0, 'e'}, {"lcm-url", required_argument, 0, 'u'},
                                         {"once", no_argument, 0, 'o'}, {"help", no_argument, 0, 'h'},
                                         XB_PROC_TIME_LONGOPTS, {0}};
    int o;
    while ((o = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        if (o == 'e') {
            if (xb_opt_int("xb-monitor", "--expect", optarg, 0, MAX_PROCS, &m.expect))
                return 1;
        } else if (o == 'u')
            url = optarg;
        else if (o == 'o')
            m.once = 1;
        else if (xb_proc_time_option(o, optarg) > 0)
            continue;
        else {
            FILE *f = o == 'h' ? stdout : stderr;
            fprintf(f, "usage: xb-monitor [--expect N] [--once] [--lcm-url URL] [--clock wall|sim]\n"
                       "One status line per second of the set's clock from PROC_STATUS and OBJECTS.\n"
                       XB_PROC_TIME_USAGE);
            return o == 'h' ? 0 : 2;
        }
    }
    if (xb_proc_init(&m.proc, "xb-monitor", url))
        return 1;
    if (xb_proc_subscribe(&m.proc, "PROC_STATUS", XB_MSG(proc_status_t), on_status, &m) ||
        xb_proc_subscribe(&m.proc, "OBJECTS", XB_MSG(objects_t), on_objects, &m)) {
        xb_proc_destroy(&m.proc);
        return 1;
    }
    xb_proc_add_timer(&m.proc, 1.0, print_line, &m);
    int rc = xb_proc_run(&m.proc);
    xb_proc_destroy(&m.proc);
    return rc ? 1 : 0;
}
