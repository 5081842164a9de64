/* xb-logger: records every LCM message into an LCM event log, as lcm-logger
 * does, minus its two losses (DESIGN.md §7): lcm-logger keeps LCM's default
 * subscription queue of 30 messages, so a logger descheduled for a few
 * milliseconds while a lockstep run goes at full speed (5 000 messages a
 * second) drops messages; and it drops its unwritten queue on exit.
 * xb-logger's queue has no limit, it writes in the loop, and on SIGINT or
 * SIGTERM it first writes what LCM still holds.  Event times are the kernel's
 * receive times, as with lcm-logger.
 * --append continues an existing log (launch restarting a killed logger): its
 * events are numbered from 0 again, which the checked reader
 * (lib/xb_logread.h) counts as a logger restart.
 *   xb-logger [--channel REGEX [--invert-channels]] [--force|--append] [--quiet] [--lcm-url URL] FILE */
#include <getopt.h>
#include <lcm/eventlog.h>
#include <regex.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "xb_proc.h"

typedef struct {
    xb_proc_t proc;
    lcm_eventlog_t *log;
    regex_t filter;
    bool have_filter, invert, failed;
    int64_t events, bytes;
} logger_t;

static void on_message(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    logger_t *l = user;
    if (l->have_filter && (regexec(&l->filter, channel, 0, NULL, 0) == 0) == l->invert)
        return;
    lcm_eventlog_event_t ev = {.timestamp = rb->recv_utime,
                               .channellen = (int32_t)strlen(channel),
                               .datalen = (int32_t)rb->data_size,
                               .channel = (char *)channel,
                               .data = rb->data};
    if (lcm_eventlog_write_event(l->log, &ev) != 0) {
        if (!l->failed)
            fprintf(stderr, "xb-logger: writing the log failed\n");
        l->failed = true;
        return;
    }
    l->events++;
    l->bytes += rb->data_size;
}

/* lcm-logger flushes every 100 ms too: a test may read the log while it grows. */
static void flush(void *ctx, int64_t now)
{
    (void)now;
    fflush(((logger_t *)ctx)->log->f);
}

static void usage(FILE *f)
{
    fprintf(f, "usage: xb-logger [options] FILE\n"
               "Records every LCM message into the event log FILE (lcm-logger's format), losing none\n"
               "that reaches this process, also at the end.\n"
               "  --channel REGEX      only channels matching REGEX (default: all)\n"
               "  --invert-channels    all channels but those matching --channel\n"
               "  --force              overwrite FILE if it exists\n"
               "  --append             add to FILE if it exists (a restarted logger)\n"
               "  --quiet              no summary at exit\n"
               "  --lcm-url URL        LCM provider (default $LCM_DEFAULT_URL)\n"
               "  --help\n");
}

int main(int argc, char **argv)
{
    static logger_t l;
    const char *url = NULL, *channel = NULL;
    int force = 0, quiet = 0, append = 0;
    static const struct option opts[] = {
        {"channel", required_argument, 0, 'c'}, {"invert-channels", no_argument, 0, 'v'},
        {"force", no_argument, 0, 'f'},         {"quiet", no_argument, 0, 'q'},
        {"append", no_argument, 0, 'a'},
        {"lcm-url", required_argument, 0, 'l'}, {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    for (int c; (c = getopt_long(argc, argv, "", opts, NULL)) != -1;) {
        switch (c) {
        case 'c': channel = optarg; break;
        case 'v': l.invert = true; break;
        case 'f': force = 1; break;
        case 'a': append = 1; break;
        case 'q': quiet = 1; break;
        case 'l': url = optarg; break;
        case 'h': usage(stdout); return 0;
        default: usage(stderr); return 2;
        }
    }
    if (optind != argc - 1) {
        usage(stderr);
        return 2;
    }
    const char *path = argv[optind];
    struct stat st;
    if (!force && !append && stat(path, &st) == 0) {
        fprintf(stderr, "xb-logger: %s exists (--force overwrites it)\n", path);
        return 1;
    }
    if (channel) {
        char anchored[512];
        snprintf(anchored, sizeof anchored, "^(%s)$", channel);
        if (regcomp(&l.filter, anchored, REG_EXTENDED | REG_NOSUB)) {
            fprintf(stderr, "xb-logger: --channel '%s' is not a regular expression\n", channel);
            return 2;
        }
        l.have_filter = true;
    }
    if (!(l.log = lcm_eventlog_create(path, append ? "a" : "w"))) {
        fprintf(stderr, "xb-logger: cannot create %s\n", path);
        return 1;
    }
    /* The logger is no member of a lockstep set and keeps the wall clock. */
    unsetenv("XB_LOCKSTEP");
    unsetenv("XB_CLOCK");
    if (xb_proc_init(&l.proc, "xb-logger", url)) {
        lcm_eventlog_destroy(l.log);
        return 1;
    }
    lcm_subscription_t *sub = lcm_subscribe(l.proc.lcm, ".*", on_message, &l);
    if (!sub) {
        fprintf(stderr, "xb-logger: cannot subscribe\n");
        xb_proc_destroy(&l.proc);
        lcm_eventlog_destroy(l.log);
        return 1;
    }
    lcm_subscription_set_queue_capacity(sub, 0); /* no limit */
    xb_proc_add_timer(&l.proc, 0.1, flush, &l);
    int rc = xb_proc_run(&l.proc);
    /* What arrived before the stop is written too: the log ends where the set did. */
    while (lcm_handle_timeout(l.proc.lcm, 100) > 0)
        ;
    lcm_unsubscribe(l.proc.lcm, sub);
    xb_proc_destroy(&l.proc);
    lcm_eventlog_destroy(l.log);
    if (l.have_filter)
        regfree(&l.filter);
    if (!quiet)
        fprintf(stderr, "xb-logger: %lld events, %lld bytes in %s\n", (long long)l.events, (long long)l.bytes, path);
    return rc || l.failed ? 1 : 0;
}
