/* The world model (world.hpp): decoding, value checks, state and history. */
#include "world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "decode.hpp"
#include "xb/robot_cmd_t.hpp"

namespace viewer {

namespace {

constexpr int64_t kDay = 86400LL * 1000000;
constexpr double kFar = 100.0; /* metres: no field is larger; beyond is garbage */
constexpr size_t kLatencySamples = 100;

bool finite_all(std::initializer_list<double> v)
{
    for (double x : v)
        if (!std::isfinite(x))
            return false;
    return true;
}

bool on_field(double x, double y) { return std::isfinite(x) && std::isfinite(y) && std::fabs(x) < kFar && std::fabs(y) < kFar; }
bool team_ok(int t) { return t == 0 || t == 1; }
bool id_ok(int id) { return id >= 0 && id < 16; }

/* Reason a message's values are unusable, or "" if they are fine. */
std::string check(const xb::objects_t &m)
{
    for (const auto &r : m.robots) {
        if (!team_ok(r.team) || !id_ok(r.id))
            return "robot team/id out of range";
        if (!on_field(r.x, r.y) || !finite_all({r.phi, r.vx, r.vy, r.omega}))
            return "robot pose not finite or off the field";
    }
    if (m.ball.valid && (!on_field(m.ball.x, m.ball.y) || !finite_all({m.ball.vx, m.ball.vy, m.ball.z})))
        return "ball not finite";
    return "";
}
std::string check(const xb::sim_truth_t &m)
{
    for (const auto &r : m.robots) {
        if (!team_ok(r.team) || !id_ok(r.id))
            return "robot team/id out of range";
        if (!on_field(r.x, r.y) || !finite_all({r.phi, r.vx, r.vy, r.wheel_speed[0], r.wheel_speed[1], r.wheel_speed[2]}))
            return "robot state not finite";
    }
    return on_field(m.ball_x, m.ball_y) ? "" : "ball not finite";
}
std::string check(const xb::detections_t &m)
{
    for (const auto &r : m.robots)
        if (!team_ok(r.team) || !id_ok(r.id) || !on_field(r.x, r.y) ||
            !finite_all({r.phi, r.pixel_x, r.pixel_y}))
            return "robot detection out of range";
    for (const auto &b : m.balls)
        if (!on_field(b.x, b.y) || !finite_all({b.pixel_x, b.pixel_y}))
            return "ball detection out of range";
    return "";
}
std::string check(const xb::segments_t &m)
{
    for (const auto &s : m.segments)
        if (!finite_all({s.cx, s.cy}) || s.x1 < s.x0 || s.y1 < s.y0)
            return "segment box or centroid invalid";
    return "";
}
std::string check(const xb::frame_t &m)
{
    if (m.width <= 0 || m.height <= 0 || m.width > 16384 || m.height > 16384)
        return "frame size out of range";
    if (m.pixel_format == xb::frame_t::PIXEL_JPEG)
        return "";
    int bpp = m.pixel_format == xb::frame_t::PIXEL_RGB8 || m.pixel_format == xb::frame_t::PIXEL_BGR8 ? 3
              : m.pixel_format == xb::frame_t::PIXEL_YUYV                                          ? 2
              : m.pixel_format == xb::frame_t::PIXEL_BAYER_RGGB8                                   ? 1
                                                                                                   : 0;
    if (!bpp)
        return "unknown pixel format";
    if (m.stride < m.width * bpp || (int64_t)m.stride * m.height > m.size)
        return "stride or size does not fit width x height";
    return "";
}
std::string check(const xb::paths_t &m)
{
    for (const auto &p : m.paths) {
        if (p.x.size() != p.y.size())
            return "path arrays differ";
        for (size_t i = 0; i < p.x.size(); i++)
            if (!on_field(p.x[i], p.y[i]))
                return "path point not finite";
    }
    return "";
}
std::string check(const xb::formation_t &m)
{
    if (!team_ok(m.team) || !on_field(m.x, m.y) || !std::isfinite(m.phi))
        return "formation team or pose invalid";
    for (const auto &b : m.bonds)
        if (!on_field(b.mask_x, b.mask_y) || !finite_all({b.mask_phi, b.angle, b.distance, b.orientation}))
            return "formation bond not finite";
    return "";
}
std::string check(const xb::action_state_t &m)
{
    for (const auto &r : m.robots)
        if (!id_ok(r.id) || !on_field(r.target_x, r.target_y) || !finite_all({r.target_phi, r.error}))
            return "action state out of range";
    return "";
}
std::string check(const xb::referee_t &m)
{
    if (m.designated_valid && !on_field(m.designated_x, m.designated_y))
        return "designated position not finite";
    return "";
}
std::string check(const xb::robot_status_t &m)
{
    if (!team_ok(m.team) || !id_ok(m.id) || !finite_all({m.battery, m.wheel_speed[0], m.wheel_speed[1], m.wheel_speed[2]}))
        return "status team/id or values invalid";
    return "";
}
std::string check(const xb::proc_status_t &m) { return finite_all({m.loop_time, m.loop_time_max, m.rate}) ? "" : "times not finite"; }
std::string check(const xb::regie_state_t &) { return ""; }
std::string check(const xb::robot_cmd_t &) { return ""; }

} // namespace

const char *team_name(int team) { return team == 0 ? "YELLOW" : team == 1 ? "BLUE" : "?"; }

int channel_team(const std::string &channel, const std::string &prefix)
{
    if (channel.compare(0, prefix.size(), prefix) != 0)
        return -1;
    std::string t = channel.substr(prefix.size());
    return t == "YELLOW" ? 0 : t == "BLUE" ? 1 : -1;
}

void Series::add(int64_t t, double v)
{
    if (!points.empty() && t < points.back().first)
        points.clear(); /* time went back (a seek): start over */
    points.emplace_back(t, v);
    while (!points.empty() && points.front().first < t - (int64_t)(kPlotSeconds * 1e6))
        points.pop_front();
}

void StageLatency::add(double s)
{
    samples.push_back(s);
    if (samples.size() > kLatencySamples)
        samples.pop_front();
}
double StageLatency::mean() const
{
    double sum = 0;
    for (double s : samples)
        sum += s;
    return samples.empty() ? 0 : sum / samples.size();
}
double StageLatency::max() const { return samples.empty() ? 0 : *std::max_element(samples.begin(), samples.end()); }

void World::clear() { *this = World(); }

void World::bad(const std::string &channel, const std::string &why)
{
    bad_input_++;
    last_error_ = channel + ": " + why;
}

void World::seq(const std::string &key, int64_t s)
{
    auto it = last_seq_.find(key);
    if (it != last_seq_.end() && s > it->second + 1 && s - it->second < 1000000)
        seq_gaps_ += s - it->second - 1;
    last_seq_[key] = s;
}

template <class T> bool World::take(const std::string &ch, const void *d, size_t n, T *out)
{
    std::string why;
    if (!decode(d, n, out, &why)) {
        bad(ch, why);
        return false;
    }
    why = check(*out);
    if (why.empty() && out->utime > now_ + kDay && now_ > 0)
        why = "utime a day ahead";
    if (!why.empty()) {
        bad(ch, why);
        return false;
    }
    return true;
}

bool World::apply(const std::string &ch, const void *d, size_t n, int64_t rx)
{
    messages_++;
    int64_t before = bad_input_;
    if (rx > now_ || rx < now_ - kDay)
        now_ = rx;
    int team;
    if (ch == "OBJECTS") {
        xb::objects_t m;
        if (take(ch, d, n, &m)) {
            seq(ch, m.seq);
            on_objects(m, rx);
        }
    } else if (ch == "SIM_TRUTH") {
        xb::sim_truth_t m;
        if (take(ch, d, n, &m)) {
            seq(ch, m.seq);
            on_truth(m, rx);
        }
    } else if (ch == "DETECTIONS") {
        Stamped<xb::detections_t> s{{}, rx};
        if (take(ch, d, n, &s.msg)) {
            seq(ch + "/" + std::to_string(s.msg.camera_id), s.msg.seq);
            stage("DETECTIONS", rx, s.msg.frame_utime);
            detections[s.msg.camera_id] = std::move(s);
        }
    } else if (ch == "SEGMENTS") {
        Stamped<xb::segments_t> s{{}, rx};
        if (take(ch, d, n, &s.msg)) {
            seq(ch + "/" + std::to_string(s.msg.camera_id), s.msg.seq);
            stage("SEGMENTS", rx, s.msg.frame_utime);
            segments[s.msg.camera_id] = std::move(s);
        }
    } else if (ch == "FRAME") {
        Stamped<xb::frame_t> s{{}, rx};
        if (take(ch, d, n, &s.msg)) {
            seq(ch + "/" + std::to_string(s.msg.camera_id), s.msg.seq);
            frames[s.msg.camera_id] = std::move(s);
        }
    } else if (ch == "PATHS") {
        xb::paths_t m;
        if (take(ch, d, n, &m))
            for (auto &p : m.paths)
                paths[std::make_tuple((int)p.kind, (int)p.object, (int)p.team, (int)p.id)] = {std::move(p), rx};
    } else if ((team = channel_team(ch, "FORMATION_")) >= 0) {
        Stamped<xb::formation_t> s{{}, rx};
        if (take(ch, d, n, &s.msg))
            formations[{team, s.msg.virtual_id}] = std::move(s);
    } else if ((team = channel_team(ch, "ACTION_STATE_")) >= 0) {
        xb::action_state_t m;
        if (take(ch, d, n, &m)) {
            seq(ch, m.seq);
            stage(ch, rx, m.frame_utime);
            on_action_state(team, m, rx);
        }
    } else if ((team = channel_team(ch, "REGIE_STATE_")) >= 0) {
        Stamped<xb::regie_state_t> s{{}, rx};
        if (take(ch, d, n, &s.msg)) {
            seq(ch, s.msg.seq);
            stage(ch, rx, s.msg.frame_utime);
            regie_state[team] = std::move(s);
            has_regie_state[team] = true;
        }
    } else if ((team = channel_team(ch, "COMMANDS_")) >= 0) {
        xb::robot_cmd_t m; /* only for the latency of the agent stage */
        if (take(ch, d, n, &m))
            stage(ch, rx, m.frame_utime);
    } else if (ch == "REFEREE") {
        if (take(ch, d, n, &referee.msg)) {
            seq(ch, referee.msg.seq);
            referee.rx = rx;
            has_referee = true;
        }
    } else if (ch == "PROC_STATUS") {
        Stamped<xb::proc_status_t> s{{}, rx};
        if (take(ch, d, n, &s.msg)) {
            seq(ch + "/" + s.msg.name, s.msg.seq);
            procs[s.msg.name] = std::move(s);
        }
    } else if (ch == "STATUS") {
        /* No seq check: several radios may share STATUS, each with its own numbering. */
        xb::robot_status_t m;
        if (take(ch, d, n, &m))
            on_status(m, rx);
    } else {
        messages_--; /* not a topic of the viewer */
        return true;
    }
    return bad_input_ == before;
}

void World::stage(const std::string &name, int64_t rx, int64_t frame_utime)
{
    /* Arrival here minus capture: what the chain took up to this stage, transport included.
     * A message that answers no frame (0) or a clock that is not the wall's (a replay
     * at another speed) gives nothing sensible: only 0..10 s count. */
    int64_t d = rx - frame_utime;
    if (frame_utime > 0 && d >= 0 && d < 10000000)
        latency[name].add(d * 1e-6);
}

void World::on_objects(const xb::objects_t &m, int64_t rx)
{
    objects = {m, rx};
    has_objects = true;
    stage("OBJECTS", rx, m.frame_utime);
    for (const auto &r : m.robots)
        history[{r.team, r.id}].speed.add(m.frame_utime, std::hypot(r.vx, r.vy));
}

void World::on_truth(const xb::sim_truth_t &m, int64_t rx)
{
    truth = {m, rx};
    has_truth = true;
    for (const auto &r : m.robots)
        for (int w = 0; w < 3; w++)
            history[{r.team, r.id}].wheel[w].add(m.utime, r.wheel_speed[w]);
}

void World::on_action_state(int team, const xb::action_state_t &m, int64_t rx)
{
    action_state[team] = {m, rx};
    has_action_state[team] = true;
    for (const auto &r : m.robots)
        history[{team, r.id}].error.add(m.frame_utime ? m.frame_utime : m.utime, r.error);
}

void World::on_status(const xb::robot_status_t &m, int64_t rx)
{
    RadioLink &l = radio[{m.team, m.id}];
    l.last = {m, rx};
    l.messages++;
    if (!has_truth) /* the simulator's wheel speeds are exact; a real robot's come from STATUS */
        for (int w = 0; w < 3; w++)
            history[{m.team, m.id}].wheel[w].add(m.utime, m.wheel_speed[w]);
    if (l.accepted0 < 0 || rx < l.rate_since) {
        l.accepted0 = m.accepted;
        l.rejected0 = m.rejected;
        l.rate_since = rx;
    } else if (rx - l.rate_since >= 1000000) {
        double dt = (rx - l.rate_since) * 1e-6;
        /* The counters wrap at 256. */
        l.ack_rate = ((m.accepted - l.accepted0) & 255) / dt;
        l.reject_rate = ((m.rejected - l.rejected0) & 255) / dt;
        l.accepted0 = m.accepted;
        l.rejected0 = m.rejected;
        l.rate_since = rx;
    }
}

} // namespace viewer
