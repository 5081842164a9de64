/* Test logs through lcm/eventlog.h (logs.hpp). */
#include "logs.hpp"

#include <cmath>
#include <stdexcept>

namespace viewer_test {

LogWriter::LogWriter(const std::string &path) : log_(lcm_eventlog_create(path.c_str(), "w"))
{
    if (!log_)
        throw std::runtime_error("cannot write " + path);
}

LogWriter::~LogWriter() { lcm_eventlog_destroy(log_); }

void LogWriter::write_raw(const std::string &channel, const std::vector<uint8_t> &data, int64_t utime)
{
    lcm_eventlog_event_t ev = {};
    ev.timestamp = utime;
    ev.channellen = (int32_t)channel.size();
    ev.datalen = (int32_t)data.size();
    ev.channel = const_cast<char *>(channel.c_str());
    ev.data = const_cast<uint8_t *>(data.data());
    if (lcm_eventlog_write_event(log_, &ev) != 0)
        throw std::runtime_error("log write failed");
}

xb::objects_t objects_at(int n, int64_t utime, int64_t seq)
{
    xb::objects_t m{};
    m.utime = utime + 2000;
    m.seq = seq;
    m.frame_utime = utime;
    m.predict_utime = utime + 30000;
    m.latency = 0.002;
    double t = utime * 1e-6;
    for (int i = 0; i < n; i++) {
        xb::robot_state_t r{};
        r.team = (int8_t)(i % 2);
        r.id = (int8_t)(i / 2);
        double a = 2 * M_PI * i / n + 0.2 * t;
        r.x = 1.5 * std::cos(a);
        r.y = 1.2 * std::sin(a);
        r.phi = std::remainder(a + M_PI / 2, 2 * M_PI);
        r.vx = -0.3 * std::sin(a);
        r.vy = 0.24 * std::cos(a);
        r.track_state = xb::robot_state_t::TRACK_CONFIRMED;
        m.robots.push_back(r);
    }
    m.num_robots = n;
    m.ball.valid = m.ball.visible = true;
    m.ball.x = 0.3 * std::sin(t);
    m.ball.y = 0;
    m.ball.last_touch_team = m.ball.last_touch_id = -1;
    return m;
}

} // namespace viewer_test
