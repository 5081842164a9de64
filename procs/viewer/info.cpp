/* Info display rows (info.hpp). */
#include "info.hpp"

#include <cstdio>

namespace viewer {

namespace {

std::string fmt(const char *f, double v)
{
    char b[64];
    snprintf(b, sizeof b, f, v);
    return b;
}
std::string age(const World &w, int64_t rx) { return fmt("%.1f s", (w.now() - rx) * 1e-6); }

} // namespace

InfoTable process_table(const World &w)
{
    InfoTable t;
    t.header = {"process", "rate Hz", "loop ms", "max ms", "in", "out", "bad input", "seq gaps", "age", "last error"};
    for (const auto &e : w.procs) {
        const auto &m = e.second.msg;
        InfoRow r;
        r.cells = {m.name,
                   fmt("%.1f", m.rate),
                   fmt("%.2f", m.loop_time * 1e3),
                   fmt("%.2f", m.loop_time_max * 1e3),
                   std::to_string(m.messages_in),
                   std::to_string(m.messages_out),
                   std::to_string(m.bad_input),
                   std::to_string(m.seq_gaps),
                   age(w, e.second.rx),
                   m.last_error};
        r.alarm = w.now() - e.second.rx > kProcSilentUs || m.bad_input > 0;
        t.rows.push_back(r);
    }
    return t;
}

InfoTable latency_table(const World &w)
{
    /* In chain order: capture -> vision -> tracker -> agents -> commands. */
    static const char *order[] = {"SEGMENTS", "DETECTIONS", "OBJECTS", "REGIE_STATE_", "ACTION_STATE_", "COMMANDS_"};
    InfoTable t;
    t.header = {"stage (capture -> output)", "mean ms", "max ms", "samples"};
    auto matches = [](const std::string &name, const std::string &o) {
        return o.back() == '_' ? name.compare(0, o.size(), o) == 0 : name == o;
    };
    for (const char *o : order)
        for (const auto &e : w.latency) {
            if (!matches(e.first, o))
                continue;
            InfoRow r;
            r.cells = {e.first, fmt("%.1f", e.second.mean() * 1e3), fmt("%.1f", e.second.max() * 1e3),
                       std::to_string(e.second.samples.size())};
            r.alarm = e.second.max() > 0.1;
            t.rows.push_back(r);
        }
    return t;
}

InfoTable radio_table(const World &w)
{
    InfoTable t;
    t.header = {"robot", "age", "ACK/s", "rejected/s", "battery V", "kicker V", "level", "flags"};
    for (const auto &e : w.radio) {
        const auto &s = e.second.last.msg;
        InfoRow r;
        std::string flags;
        if (s.watchdog)
            flags += "watchdog ";
        if (s.ball)
            flags += "ball ";
        if (s.kicker_ready)
            flags += "kicker-ready ";
        if (s.dribbler)
            flags += "dribbler ";
        if (s.busy)
            flags += "busy ";
        r.cells = {std::string(team_name(e.first.team)) + " " + std::to_string(e.first.id),
                   age(w, e.second.last.rx),
                   fmt("%.0f", e.second.ack_rate),
                   fmt("%.0f", e.second.reject_rate),
                   fmt("%.2f", s.battery),
                   fmt("%.0f", s.kicker_voltage),
                   std::to_string(s.level),
                   flags};
        r.alarm = w.now() - e.second.last.rx > kLinkLostUs || s.watchdog || e.second.reject_rate > 0;
        t.rows.push_back(r);
    }
    return t;
}

} // namespace viewer
