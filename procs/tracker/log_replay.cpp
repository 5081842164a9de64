/* Offline replay of a log through the tracker (see log_replay.h). */
#include "log_replay.h"

#include <lcm/eventlog.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "tracker_io.h"

namespace xbt {

namespace {

void bad(ReplayCounts *c, const lcm_eventlog_event_t *ev, const char *what)
{
    c->bad++;
    fprintf(stderr, "tracker: event %lld on %s: %s\n", (long long)ev->eventnum, ev->channel, what);
}

struct Writer {
    lcm_eventlog_t *log;
    int64_t n;
    bool ok;
};

void feed(Tracker *tr, Writer *w, const lcm_eventlog_event_t *ev, ReplayCounts *c)
{
    if (strcmp(ev->channel, "DETECTIONS") == 0) {
        xb::detections_t d;
        std::string why;
        if (!decode_input(ev->data, ev->datalen, &d, &why))
            return bad(c, ev, why.c_str());
        c->detections++;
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
        if (!decode_input(ev->data, ev->datalen, &cmd, &problem))
            return bad(c, ev, problem.c_str());
        c->commands++;
        if (!tr->add_commands(cmd, &problem))
            bad(c, ev, problem.c_str());
    }
}

} // namespace

int replay_log(const char *in, const char *out, const Config &cfg, ReplayCounts *counts, std::string *err)
{
    lcm_eventlog_t *src = lcm_eventlog_create(in, "r");
    if (!src) {
        *err = std::string("cannot read log file ") + in;
        return -1;
    }
    lcm_eventlog_t *dst = lcm_eventlog_create(out, "w");
    if (!dst) {
        lcm_eventlog_destroy(src);
        *err = std::string("cannot create log file ") + out;
        return -1;
    }
    Tracker tracker(cfg);
    Writer w{dst, 0, true};
    for (lcm_eventlog_event_t *ev; w.ok && (ev = lcm_eventlog_read_next_event(src));) {
        feed(&tracker, &w, ev, counts);
        lcm_eventlog_free_event(ev);
    }
    lcm_eventlog_destroy(src);
    lcm_eventlog_destroy(dst);
    if (!w.ok) {
        *err = std::string("writing ") + out + " failed";
        return -1;
    }
    return 0;
}

} // namespace xbt
