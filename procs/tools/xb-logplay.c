/* xb-logplay: plays an LCM log onto LCM through the checked reader
 * (lib/xb_logread.h), where Debian's lcm-logplayer trusts the event lengths
 * (0x7fffffff ends it with a segfault) and stops at the first damage.
 *   xb-logplay [--speed X] [--channels REGEX] [--clock] [--max-gap S] LOG
 * Events keep the spacing of their log timestamps (divided by --speed; 0 =
 * as fast as possible); a jump of more than --max-gap seconds (a restarted
 * logger, a damaged timestamp) is not waited for.  --clock publishes the
 * log's time on CLOCK before each event, so processes run with --clock sim
 * take the log's time as theirs (the replay's clock is the log's event time).
 * At the end one line says what was played and lost; exit status 0, 3 when
 * events or bytes were lost, 1 when the log cannot be read. */
#define _GNU_SOURCE
#include <getopt.h>
#include <lcm/lcm.h>
#include <regex.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "xb_clock_t.h"
#include "xb_logread.h"
#include "xb_opt.h"

typedef struct {
    double speed, max_gap;
    const char *channels, *url, *path;
    bool clock;
} opts_t;

static volatile sig_atomic_t g_stop;
static void on_signal(int sig) { (void)sig, g_stop = 1; }

static int64_t mono_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

static void usage(FILE *f)
{
    fprintf(f, "usage: xb-logplay [--speed X] [--channels REGEX] [--clock] [--max-gap S] [--lcm-url URL] LOG\n"
               "Plays LOG onto LCM, surviving any corruption of the file (lib/xb_logread.h).\n"
               "  --speed X        log seconds per wall second (default 1; 0 = as fast as possible)\n"
               "  --channels RE    only channels matching the whole of RE (POSIX extended)\n"
               "  --clock          publish the log's time on CLOCK before each event\n"
               "  --max-gap S      timestamp jumps beyond S seconds are not waited for (default 1)\n"
               "  --lcm-url URL    LCM provider (default $LCM_DEFAULT_URL)\n"
               "Exit status: 0, 3 if events were lost to damage, 1 if LOG cannot be read.\n");
}

static int parse(int argc, char **argv, opts_t *o)
{
    static const struct option lo[] = {{"speed", required_argument, 0, 's'},   {"channels", required_argument, 0, 'c'},
                                       {"clock", no_argument, 0, 'k'},         {"max-gap", required_argument, 0, 'g'},
                                       {"lcm-url", required_argument, 0, 'u'}, {"help", no_argument, 0, 'h'},
                                       {0, 0, 0, 0}};
    *o = (opts_t){.speed = 1, .max_gap = 1};
    for (int c; (c = getopt_long(argc, argv, "", lo, NULL)) != -1;) {
        switch (c) {
        case 's': if (xb_opt_double("xb-logplay", "--speed", optarg, 0, 1e6, &o->speed)) return 1; break;
        case 'g': if (xb_opt_double("xb-logplay", "--max-gap", optarg, 0, 1e6, &o->max_gap)) return 1; break;
        case 'c': o->channels = optarg; break;
        case 'k': o->clock = true; break;
        case 'u': o->url = optarg; break;
        case 'h': usage(stdout); exit(0);
        default: usage(stderr); return 2;
        }
    }
    if (optind != argc - 1) {
        usage(stderr);
        return 2;
    }
    o->path = argv[optind];
    return 0;
}

/* Waits until the event's time on the wall clock; false when stopped. */
static bool pace(const opts_t *o, int64_t ts, int64_t *log0, int64_t *wall0)
{
    if (o->speed <= 0)
        return !g_stop;
    int64_t due = *wall0 + (int64_t)((double)(ts - *log0) / o->speed);
    int64_t now = mono_us();
    if (ts < *log0 || due - now > (int64_t)(o->max_gap * 1e6 / o->speed)) {
        *log0 = ts; /* re-anchor: a restart or a damaged timestamp is not a pause */
        *wall0 = now;
        return !g_stop;
    }
    while (!g_stop && now < due) {
        int64_t d = due - now;
        struct timespec sl = {(time_t)(d / 1000000), (long)(d % 1000000) * 1000};
        nanosleep(&sl, NULL);
        now = mono_us();
    }
    return !g_stop;
}

int main(int argc, char **argv)
{
    opts_t o;
    int rc = parse(argc, argv, &o);
    if (rc)
        return rc;
    regex_t re;
    char pattern[1024];
    snprintf(pattern, sizeof pattern, "^(%s)$", o.channels ? o.channels : ".*");
    if (regcomp(&re, pattern, REG_EXTENDED | REG_NOSUB)) {
        fprintf(stderr, "xb-logplay: --channels '%s' is not a regular expression\n", o.channels);
        return 1;
    }
    xb_logread_t r;
    char err[512];
    if (xb_logread_open(&r, o.path, err, sizeof err)) {
        fprintf(stderr, "xb-logplay: %s\n", err);
        return 1;
    }
    lcm_t *lcm = lcm_create(o.url);
    if (!lcm) {
        fprintf(stderr, "xb-logplay: cannot open LCM at '%s'\n", o.url ? o.url : "(LCM_DEFAULT_URL)");
        return 1;
    }
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    bool play_clock = o.clock && regexec(&re, "CLOCK", 0, NULL, 0) != 0;
    int64_t played = 0, clock_seq = 0, log0 = 0, wall0 = mono_us();
    xb_log_event_t ev;
    int got;
    while ((got = xb_logread_next(&r, &ev)) == 1) {
        if (regexec(&re, ev.channel, 0, NULL, 0) != 0)
            continue;
        if (!played)
            log0 = ev.timestamp;
        if (!pace(&o, ev.timestamp, &log0, &wall0))
            break;
        if (play_clock) {
            xb_clock_t c = {.utime = ev.timestamp, .seq = clock_seq++, .speed = o.speed};
            xb_clock_t_publish(lcm, "CLOCK", &c);
        }
        lcm_publish(lcm, ev.channel, ev.data, (unsigned)ev.datalen);
        played++;
    }
    char line[512];
    xb_logread_summary(&r, line, sizeof line);
    fprintf(stderr, "xb-logplay: %s: %lld played; %s\n", o.path, (long long)played, line);
    bool lost = xb_logread_lost(&r);
    xb_logread_close(&r);
    lcm_destroy(lcm);
    regfree(&re);
    if (got < 0) {
        fprintf(stderr, "xb-logplay: %s: read error\n", o.path);
        return 1;
    }
    return lost ? 3 : 0;
}
