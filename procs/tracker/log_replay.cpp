/* Offline replay of a log through the tracker (see log_replay.h). */
#include "log_replay.h"

#include <lcm/eventlog.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "tracker_io.h"
#include "xb/clock_t.hpp"
#include "xb_logread.h"

namespace xbt {

namespace {

/* The default skew limit once a log shows a CLOCK: everything of a simulated
 * set is stamped on that one clock. */
constexpr int64_t kSimSkewUs = 2000000;

void bad(ReplayCounts *c, const xb_log_event_t *ev, const char *what)
{
    c->bad++;
    fprintf(stderr, "tracker: event %lld on %s: %s\n", (long long)ev->eventnum, ev->channel, what);
}

struct Writer {
    lcm_eventlog_t *log;
    int64_t n;
    bool ok;
};

/* The replay's clock: the log's CLOCK once seen, else the event's timestamp. */
struct LogClock {
    bool sim = false;
    int64_t now = 0;

    void event(const xb_log_event_t *ev, ReplayCounts *c, int64_t limit)
    {
        if (strcmp(ev->channel, "CLOCK") != 0) {
            if (!sim)
                now = ev->timestamp;
            return;
        }
        xb::clock_t m;
        std::string why;
        if (!decode_input(ev->data, ev->datalen, &m, &why))
            return bad(c, ev, why.c_str());
        /* A simulated clock moves in steps of milliseconds; a CLOCK far from
         * the last one is damage, not time. */
        if (sim && (m.utime - now > limit || now - m.utime > limit))
            return bad(c, ev, "CLOCK jumps beyond the skew limit");
        sim = true;
        now = m.utime;
    }

    int64_t limit(const ReplayOptions &o) const { return o.max_skew_us >= 0 ? o.max_skew_us : (sim ? kSimSkewUs : 0); }

    bool skewed(int64_t utime, const ReplayOptions &o) const
    {
        int64_t l = limit(o);
        return l > 0 && (utime - now > l || now - utime > l);
    }
};

void feed(Tracker *tr, Writer *w, const xb_log_event_t *ev, ReplayCounts *c, const LogClock &clk,
          const ReplayOptions &opt)
{
    if (strcmp(ev->channel, "DETECTIONS") == 0) {
        xb::detections_t d;
        std::string why;
        if (!decode_input(ev->data, ev->datalen, &d, &why))
            return bad(c, ev, why.c_str());
        if (clk.skewed(d.utime, opt)) {
            c->skewed++;
            return bad(c, ev, "utime too far from the log's clock");
        }
        c->detections++;
        tr->set_clock(clk.now);
        std::vector<std::string> problems;
        tracker_feed(tr, d, d.utime, &problems, [&](const char *channel, const auto &msg) {
            w->ok = w->ok && log_write(w->log, &w->n, channel, msg);
            (strcmp(channel, "OBJECTS") == 0 ? c->objects : c->paths)++;
        });
        for (const std::string &p : problems)
            bad(c, ev, p.c_str());
    } else if (strcmp(ev->channel, "COMMANDS_YELLOW") == 0 || strcmp(ev->channel, "COMMANDS_BLUE") == 0) {
        xb::robot_cmd_t cmd;
        std::string problem;
        if (!decode_input(ev->data, ev->datalen, &cmd, &problem) || !command_channel_ok(ev->channel, cmd, &problem))
            return bad(c, ev, problem.c_str());
        if (clk.skewed(cmd.utime, opt)) {
            c->skewed++;
            return bad(c, ev, "utime too far from the log's clock");
        }
        c->commands++;
        if (!tr->add_commands(cmd, &problem))
            bad(c, ev, problem.c_str());
    }
}

} // namespace

int replay_log(const char *in, const char *out, const Config &cfg, ReplayCounts *counts, std::string *err,
               const ReplayOptions &opt)
{
    xb_logread_t src;
    char why[512];
    if (xb_logread_open(&src, in, why, sizeof why)) {
        *err = why;
        return -1;
    }
    lcm_eventlog_t *dst = lcm_eventlog_create(out, "w");
    if (!dst) {
        xb_logread_close(&src);
        *err = std::string("cannot create log file ") + out;
        return -1;
    }
    Tracker tracker(cfg);
    Writer w{dst, 0, true};
    LogClock clk;
    xb_log_event_t ev;
    int got = 0;
    while (w.ok && (got = xb_logread_next(&src, &ev)) == 1) {
        clk.event(&ev, counts, clk.limit(opt) > 0 ? clk.limit(opt) : kSimSkewUs);
        feed(&tracker, &w, &ev, counts, clk, opt);
    }
    xb_logread_summary(&src, why, sizeof why);
    counts->log_summary = why;
    counts->lost = xb_logread_lost(&src);
    xb_logread_close(&src);
    lcm_eventlog_destroy(dst);
    if (got < 0) {
        *err = std::string("reading ") + in + " failed";
        return -1;
    }
    if (!w.ok) {
        *err = std::string("writing ") + out + " failed";
        return -1;
    }
    return 0;
}

} // namespace xbt
