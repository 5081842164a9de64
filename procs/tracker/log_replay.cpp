/* Offline replay of a log through the tracker (see log_replay.h). */
#include "log_replay.h"

#include <lcm/eventlog.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <utility>
#include <vector>

#include "tracker_io.h"
#include "xb/clock_t.hpp"
#include "xb/inputs_t.hpp"

extern "C" {
#include "xb_logread.h"
#include "xb_proc.h"
}

namespace xbt {

namespace {

void bad(ReplayCounts *c, int64_t eventnum, const char *channel, const char *what)
{
    c->bad++;
    fprintf(stderr, "tracker: event %lld on %s: %s\n", (long long)eventnum, channel, what);
}

struct Writer {
    lcm_eventlog_t *log;
    int64_t n;
    bool ok;
};

/* The default skew limit once a log shows a CLOCK: everything of a simulated
 * set is stamped on that one clock. */
constexpr int64_t kSimSkewUs = 2000000;

/* The replay's clock: the log's CLOCK once seen, else the event's timestamp. */
struct LogClock {
    bool sim = false;
    int64_t now = 0;

    void event(const xb_log_event_t *ev, ReplayCounts *c)
    {
        if (strcmp(ev->channel, "CLOCK") != 0) {
            if (!sim)
                now = ev->timestamp;
            return;
        }
        xb::clock_t m;
        std::string why;
        if (!xb::checked_decode(ev->data, ev->datalen, &m, &why))
            return bad(c, ev->eventnum, ev->channel, why.c_str());
        /* A simulated clock moves in steps of milliseconds: a CLOCK far from
         * the last one is damage, not time. */
        if (sim && (m.utime - now > kSimSkewUs || now - m.utime > kSimSkewUs))
            return bad(c, ev->eventnum, ev->channel, "CLOCK jumps by more than 2 s");
        sim = true;
        now = m.utime;
    }

    int64_t limit(const ReplayOptions &o) const { return o.max_skew_us >= 0 ? o.max_skew_us : (sim ? kSimSkewUs : 0); }
};

bool skewed(int64_t utime, int64_t clock, int64_t limit)
{
    return limit > 0 && clock > 0 && (utime > clock + limit || utime < clock - limit);
}

bool is_input(const char *channel)
{
    return strcmp(channel, "DETECTIONS") == 0 || strcmp(channel, "COMMANDS_YELLOW") == 0 ||
           strcmp(channel, "COMMANDS_BLUE") == 0;
}

/* One input message through the tracker, exactly as the live process does;
 * clock: the replay's clock at the event, limit: the skew check (0 = off). */
void feed(Tracker *tr, Writer *w, int64_t eventnum, const char *channel, const void *data, int len, int64_t clock,
          int64_t limit, ReplayCounts *c)
{
    if (strcmp(channel, "DETECTIONS") == 0) {
        xb::detections_t d;
        std::string why;
        if (!decode_input(data, len, &d, &why))
            return bad(c, eventnum, channel, why.c_str());
        if (skewed(d.utime, clock, limit)) {
            c->skewed++;
            return bad(c, eventnum, channel, "utime too far from the log's clock");
        }
        c->detections++;
        tr->set_clock(clock);
        std::vector<std::string> problems;
        tracker_feed(tr, d, d.utime, &problems, [&](const char *ch, const auto &msg) {
            w->ok = w->ok && log_write(w->log, &w->n, ch, msg);
            (strcmp(ch, "OBJECTS") == 0 ? c->objects : c->paths)++;
        });
        for (const std::string &p : problems)
            bad(c, eventnum, channel, p.c_str());
    } else if (is_input(channel)) {
        xb::robot_cmd_t cmd;
        std::string problem;
        if (!decode_input(data, len, &cmd, &problem) || !command_channel_ok(channel, cmd, &problem))
            return bad(c, eventnum, channel, problem.c_str());
        if (skewed(cmd.utime, clock, limit)) {
            c->skewed++;
            return bad(c, eventnum, channel, "utime too far from the log's clock");
        }
        c->commands++;
        if (!tr->add_commands(cmd, &problem))
            bad(c, eventnum, channel, problem.c_str());
    }
}

struct Event {
    int64_t num;
    std::string channel;
    std::vector<uint8_t> data;
    int64_t clock;     // the replay's clock when the event was logged
    int64_t limit;     // the skew limit then
};

/* What one live tracker (source, pid) consumed, in order. */
struct Instance {
    std::vector<std::pair<std::string, int64_t>> inputs; // channel, hash
    int64_t last_seq = -1;
};

struct LogContents {
    std::vector<Event> inputs;                            // input events in log order
    std::map<std::pair<std::string, int64_t>, size_t> by_hash; // (channel, hash) -> index in inputs
    std::vector<Instance> instances;                      // in the order they first appear
};

void take_inputs_record(LogContents *lc, std::map<int32_t, size_t> *by_pid, const ReplayOptions &opt,
                        const xb_log_event_t *ev, ReplayCounts *c)
{
    xb::inputs_t m;
    std::string why;
    if (!xb::checked_decode(ev->data, ev->datalen, &m, &why))
        return bad(c, ev->eventnum, ev->channel, why.c_str());
    if (m.source != opt.inputs_of)
        return;
    auto it = by_pid->find(m.pid);
    if (it == by_pid->end()) {
        it = by_pid->emplace(m.pid, lc->instances.size()).first;
        lc->instances.emplace_back();
    }
    Instance &in = lc->instances[it->second];
    if (in.last_seq >= 0 && m.seq != in.last_seq + 1) {
        c->inputs_lost += m.seq - in.last_seq - 1;
        fprintf(stderr, "tracker: INPUTS of %s/%d: %lld record(s) missing before seq %lld\n", m.source.c_str(),
                (int)m.pid, (long long)(m.seq - in.last_seq - 1), (long long)m.seq);
    }
    in.last_seq = m.seq;
    for (int i = 0; i < m.num_inputs; i++)
        in.inputs.emplace_back(m.channel[i], m.hash[i]);
}

int read_log(const char *in, const ReplayOptions &opt, LogContents *lc, ReplayCounts *c, std::string *err)
{
    xb_logread_t src;
    char why[512];
    if (xb_logread_open(&src, in, why, sizeof why)) {
        *err = why;
        return -1;
    }
    std::map<int32_t, size_t> by_pid;
    LogClock clk;
    xb_log_event_t ev;
    int got;
    while ((got = xb_logread_next(&src, &ev)) == 1) {
        clk.event(&ev, c);
        if (is_input(ev.channel)) {
            lc->by_hash.emplace(std::make_pair(std::string(ev.channel), xb_input_hash(ev.data, ev.datalen)),
                                lc->inputs.size());
            lc->inputs.push_back({ev.eventnum, ev.channel, std::vector<uint8_t>(ev.data, ev.data + ev.datalen),
                                  clk.now, clk.limit(opt)});
        } else if (opt.use_inputs && strcmp(ev.channel, "INPUTS") == 0) {
            take_inputs_record(lc, &by_pid, opt, &ev, c);
        }
    }
    xb_logread_summary(&src, why, sizeof why);
    c->log_summary = why;
    c->lost = xb_logread_lost(&src);
    xb_logread_close(&src);
    if (got < 0) {
        *err = std::string("reading ") + in + " failed";
        return -1;
    }
    return 0;
}

void replay_in_log_order(const LogContents &lc, const Config &cfg, Writer *w, ReplayCounts *c)
{
    Tracker tracker(cfg);
    for (size_t i = 0; i < lc.inputs.size() && w->ok; i++) {
        const Event &e = lc.inputs[i];
        feed(&tracker, w, e.num, e.channel.c_str(), e.data.data(), (int)e.data.size(), e.clock, e.limit, c);
    }
}

void replay_instances(const LogContents &lc, const Config &cfg, Writer *w, ReplayCounts *c)
{
    for (const Instance &in : lc.instances) {
        Tracker tracker(cfg);
        c->instances++;
        for (size_t i = 0; i < in.inputs.size() && w->ok; i++) {
            auto it = lc.by_hash.find(in.inputs[i]);
            if (it == lc.by_hash.end()) {
                if (c->missing++ < 10)
                    fprintf(stderr, "tracker: consumed input %zu of instance %ld (%s) is not in the log\n", i,
                            c->instances, in.inputs[i].first.c_str());
                continue;
            }
            const Event &e = lc.inputs[it->second];
            /* consumed live: it passed the live skew check already */
            feed(&tracker, w, e.num, e.channel.c_str(), e.data.data(), (int)e.data.size(), e.clock, 0, c);
        }
    }
}

} // namespace

int replay_log(const char *in, const char *out, const Config &cfg, ReplayCounts *counts, std::string *err,
               const ReplayOptions &opt)
{
    LogContents lc;
    if (read_log(in, opt, &lc, counts, err))
        return -1;
    lcm_eventlog_t *dst = lcm_eventlog_create(out, "w");
    if (!dst) {
        *err = std::string("cannot create log file ") + out;
        return -1;
    }
    Writer w{dst, 0, true};
    if (lc.instances.empty())
        replay_in_log_order(lc, cfg, &w, counts);
    else
        replay_instances(lc, cfg, &w, counts);
    lcm_eventlog_destroy(dst);
    if (!w.ok) {
        *err = std::string("writing ") + out + " failed";
        return -1;
    }
    return 0;
}

} // namespace xbt
