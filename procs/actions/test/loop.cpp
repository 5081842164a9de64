#include "loop.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "sim_control.h"
#include "tracker_io.h"

extern "C" {
#include "xb_packet.h"
}

namespace acttest {

namespace {

constexpr int64_t kEpoch = 1700000000000000;  // message time of simulated t = 0
constexpr int64_t kFrameUs = 20000;

const char *cmd_channel(int team) { return team ? "COMMANDS_BLUE" : "COMMANDS_YELLOW"; }

template <typename Cpp>
std::vector<uint8_t> encode_cpp(const Cpp &m)
{
    std::vector<uint8_t> buf(m.getEncodedSize());
    m.encode(buf.data(), 0, (int)buf.size());
    return buf;
}

void radio_report(void *ctx, int count, const char *msg)
{
    if (count > 0) {
        fprintf(stderr, "loop radio: %s\n", msg);
        (*static_cast<int64_t *>(ctx)) += count;
    }
}

void core_report(void *ctx, const char *msg)
{
    (*static_cast<int64_t *>(ctx))++;
    fprintf(stderr, "loop actions: %s\n", msg);
}

}  // namespace

act_config_t default_config()
{
    act_config_t c;
    char err[512];
    const std::string path = std::string(xb_config_dir()) + "/actions.cfg";
    if (act_config_load(path.c_str(), &c, err, sizeof err))
        throw std::runtime_error(err);
    return c;
}

struct Loop::Sink : sim::Sink {
    Loop *l;
    explicit Sink(Loop *loop) : l(loop) {}
    void detections(const xb::detections_t &d) override { l->on_detections(d); }
    // Contacts as SIM_TRUTH carries them (the runner drains the world's log into it).
    void truth(const xb::sim_truth_t &t) override
    {
        for (const xb::sim_contact_t &c : t.contacts)
            if (c.kind == xb::sim_contact_t::KIND_ROBOT_ROBOT) {
                sim::ContactEvent e;
                e.t_us = c.utime - kEpoch;
                e.kind = c.kind;
                e.team_a = c.team_a, e.id_a = c.id_a, e.team_b = c.team_b, e.id_b = c.id_b;
                e.point = Eigen::Vector2d(c.x, c.y);
                e.rel_speed = c.rel_speed;
                l->contacts_.push_back(e);
            }
        l->truth_counter_ = t.robot_contacts;
    }
    void replies(const xb::radio_packet_t &p) override
    {
        xb_robot_status_t st[32];
        radio_core_rx(&l->radio_, p.bytes.data(), p.bytes.size(), p.utime, st, 32);
    }
};

Loop::Loop(const std::vector<LoopRobot> &robots, uint64_t seed, double ball_x, double ball_y, double misread)
{
    sim::Scenario s;
    char err[512];
    const std::string cfg = xb_config_dir();
    if (xb_load_robot_params((cfg + "/robot-lukas.cfg").c_str(), &s.robot, err, sizeof err) ||
        xb_load_field_params((cfg + "/field-ssl2008.cfg").c_str(), &s.field, &s.camera, err, sizeof err))
        throw std::runtime_error(err);
    for (const LoopRobot &r : robots)
        s.robots.push_back({r.team, r.id, r.x, r.y, r.phi, sim::Drive::FIRMWARE});
    s.ball_pos = sim::Vec2(ball_x, ball_y);
    if (misread >= 0)
        s.noise.misread = misread;
    xb_camera_model_t cam;
    xb_camera_overhead(&cam, s.camera.width, s.camera.height, s.camera.height_above_field, &s.field);
    sim::RunnerOptions o;
    o.seed = seed;
    o.epoch_us = kEpoch;
    o.truth_rate = 50;
    runner_ = std::make_unique<sim::Runner>(s, o, cam);
    tracker_ = std::make_unique<xbt::Tracker>(xbt::tracker_config_defaults());
    radio_config_defaults(&radio_cfg_);
    radio_config_add_owner(&radio_cfg_, "COMMANDS_YELLOW", 0, 0xFFFF, err, sizeof err);
    radio_config_add_owner(&radio_cfg_, "COMMANDS_BLUE", 1, 0xFFFF, err, sizeof err);
    radio_core_init(&radio_, &radio_cfg_, radio_report, &bad_reports_);
    sink_ = std::make_unique<Sink>(this);
}

Loop::~Loop()
{
    for (auto &c : cores_)
        if (c)
            act_core_free(c.get());
    if (have_objects_)
        xb_objects_t_decode_cleanup(&objects_c_);
}

act_core_t *Loop::add_actions(int team, uint16_t ids) { return add_actions(team, ids, default_config()); }

act_core_t *Loop::add_actions(int team, uint16_t ids, const act_config_t &cfg)
{
    cores_[team] = std::make_unique<act_core_t>();
    act_core_init(cores_[team].get(), &cfg, team, ids, team ? "actions-BLUE" : "actions-YELLOW", core_report,
                  &bad_reports_);
    return cores_[team].get();
}

void Loop::give(int team, const xb_robot_action_t &a)
{
    xb_robot_action_t one = a;
    xb_action_cmd_t m = {};
    m.utime = kEpoch + runner_->time_us();
    m.seq = action_seq_++;
    m.team = (int8_t)team;
    m.source = (char *)"test";
    m.num_actions = 1;
    m.actions = &one;
    act_core_on_actions(cores_[team].get(), &m);
}

void Loop::command(int team, const std::vector<xb_robot_command_t> &cmds)
{
    xb_robot_cmd_t m = {};
    m.utime = kEpoch + runner_->time_us();
    m.seq = cmd_seq_++;
    m.team = (int8_t)team;
    m.source = (char *)"test-driver";
    m.num_commands = (int32_t)cmds.size();
    m.commands = const_cast<xb_robot_command_t *>(cmds.data());
    radio_core_commands(&radio_, cmd_channel(team), &m, m.utime);
    std::vector<uint8_t> buf(xb_robot_cmd_t_encoded_size(&m));
    xb_robot_cmd_t_encode(buf.data(), 0, (int)buf.size(), &m);
    xb::robot_cmd_t cpp;
    cpp.decode(buf.data(), 0, (int)buf.size());
    std::string why;
    tracker_->add_commands(cpp, &why);
}

void Loop::radio_cycle(int64_t now)
{
    static thread_local uint8_t buf[RADIO_CYCLE_MAX_BYTES];
    const size_t n = radio_core_cycle(&radio_, now, buf);
    if (n)
        runner_->radio_input(buf, n);
}

void Loop::on_detections(const xb::detections_t &d)
{
    std::vector<std::string> problems;
    xbt::tracker_feed(tracker_.get(), d, d.utime, &problems, [this](const char *channel, const auto &msg) {
        if constexpr (std::is_same_v<std::decay_t<decltype(msg)>, xb::objects_t>)
            if (std::string(channel) == "OBJECTS")
                on_objects(msg);
    });
}

void Loop::on_objects(const xb::objects_t &o)
{
    if (have_objects_)
        xb_objects_t_decode_cleanup(&objects_c_);
    objects_buf_ = encode_cpp(o);
    have_objects_ = xb_objects_t_decode(objects_buf_.data(), 0, (int)objects_buf_.size(), &objects_c_) >= 0;
    if (!have_objects_)
        return;
    const int64_t now = o.utime;
    for (int team = 0; team < 2; team++) {
        if (!cores_[team])
            continue;
        act_output_t out;
        act_core_on_objects(cores_[team].get(), &objects_c_, now, &out);
        last_state_[team] = nullptr;
        state_buf_[team].assign((uint8_t *)out.state.robots, (uint8_t *)(out.state.robots + out.state.num_robots));
        radio_core_commands(&radio_, cmd_channel(team), &out.cmd, now);
        std::vector<uint8_t> buf(xb_robot_cmd_t_encoded_size(&out.cmd));
        xb_robot_cmd_t_encode(buf.data(), 0, (int)buf.size(), &out.cmd);
        xb::robot_cmd_t cpp;
        cpp.decode(buf.data(), 0, (int)buf.size());
        std::string why;
        tracker_->add_commands(cpp, &why);
    }
    radio_cycle(now);
}

const xb_robot_action_state_t *Loop::state(int team, int id)
{
    const auto *st = reinterpret_cast<const xb_robot_action_state_t *>(state_buf_[team].data());
    const size_t n = state_buf_[team].size() / sizeof(xb_robot_action_state_t);
    for (size_t i = 0; i < n; i++)
        if (st[i].id == id)
            return &st[i];
    return nullptr;
}

void Loop::frame()
{
    runner_->advance(runner_->time_us() + kFrameUs, *sink_);
    frames_++;
}

void Loop::run_for(double seconds, const std::function<void(Loop &)> &each_frame)
{
    const double end = time() + seconds;
    while (time() < end - 1e-9) {
        if (each_frame)
            each_frame(*this);
        frame();
    }
}

bool Loop::run_until(const std::function<bool(Loop &)> &pred, double timeout)
{
    const double end = time() + timeout;
    while (time() < end) {
        frame();
        if (pred(*this))
            return true;
    }
    return false;
}

int Loop::index(int team, int id) const
{
    const sim::World &w = runner_->world();
    for (int i = 0; i < w.num_robots(); i++)
        if (w.robot(i).team == team && w.robot(i).id == id)
            return i;
    throw std::runtime_error("no such robot");
}

Eigen::Vector3d Loop::pose(int team, int id)
{
    const sim::SimRobot &r = world().robot(index(team, id));
    return sim::robot_pose(r.model, r.state);
}

Eigen::Vector3d Loop::velocity(int team, int id)
{
    const sim::SimRobot &r = world().robot(index(team, id));
    return sim::robot_velocity(r.model, r.state);
}

void Loop::place_ball(double x, double y, double vx, double vy) { sim::place_ball(world(), x, y, vx, vy); }

void Loop::place_robot(int team, int id, double x, double y, double phi)
{
    sim::place_robot(world().robot(index(team, id)), x, y, phi, 0, 0, 0);
    world().contacts().reset_touching();
}

}  // namespace acttest
