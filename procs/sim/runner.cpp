#include "runner.h"

#include <algorithm>
#include <cmath>

namespace sim {

Runner::Runner(const Scenario &s, const RunnerOptions &o, const xb_camera_model_t &cam)
    : opt_(o), world_(make_world(s)), det_(s.noise, cam, o.seed, o.epoch_us), cam_(cam),
      truth_period_us_(std::llround(1e6 / o.truth_rate)), frame_period_us_(det_.frame_period_us())
{
    if (!o.render)
        return;
    xb_render_options_t ro;
    xb_render_options_default(&ro);
    ro.shutter = s.camera.shutter;
    ro.light_ramp = o.light_ramp;
    ro.light_tint = o.light_tint;
    char err[256] = "";
    renderer_ = xb_renderer_create(&cam, &s.field, &ro, err, sizeof err);
    if (!renderer_)
        render_error_ = err;
}

Runner::~Runner() { xb_renderer_destroy(renderer_); }

xb::sim_truth_t Runner::make_truth() const
{
    const World &w = *world_;
    xb::sim_truth_t t{};
    t.utime = opt_.epoch_us + w.time_us();
    t.seq = 0;
    for (int i = 0; i < w.num_robots(); i++) {
        const SimRobot &r = w.robot(i);
        const Vec3 p = robot_pose(r.model, r.state), v = robot_velocity(r.model, r.state);
        xb::sim_robot_t m;
        m.team = (int8_t)r.team;
        m.id = (int8_t)r.id;
        m.x = p.x();
        m.y = p.y();
        m.phi = std::remainder(p.z(), 2 * M_PI);
        m.vx = v.x();
        m.vy = v.y();
        m.omega = v.z();
        for (int k = 0; k < 3; k++) {
            m.wheel_speed[k] = r.state.v_r(k) / r.model.p.wheel_radius;
            m.slip[k] = r.state.slip(k);
            m.voltage[k] = r.state.voltage(k);
        }
        t.robots.push_back(m);
    }
    t.num_robots = (int32_t)t.robots.size();
    t.ball_x = w.ball().pos.x();
    t.ball_y = w.ball().pos.y();
    t.ball_z = w.params().ball.radius;
    t.ball_vx = w.ball().vel.x();
    t.ball_vy = w.ball().vel.y();
    t.robot_contacts = (int32_t)std::min<int64_t>(w.contacts().robot_contacts(), INT32_MAX);
    t.num_contacts = 0;  // the events go out once, in advance()
    return t;
}

bool Runner::render_frame(xb::frame_t *out)
{
    const World &w = *world_;
    xb_render_scene_t scene = {};
    scene.num_robots = std::min(w.num_robots(), XB_RENDER_MAX_ROBOTS);
    for (int i = 0; i < scene.num_robots; i++) {
        const SimRobot &r = w.robot(i);
        const Vec3 p = robot_pose(r.model, r.state), v = robot_velocity(r.model, r.state);
        scene.robots[i] = {r.team, r.id, p.x(), p.y(), p.z(), v.x(), v.y(), v.z()};
    }
    scene.ball = {1, w.ball().pos.x(), w.ball().pos.y(), w.params().ball.radius, w.ball().vel.x(), w.ball().vel.y()};
    scene.seed = opt_.seed * 1000003u + (uint64_t)frame_seq_;
    xb::frame_t &f = *out;
    f.utime = opt_.epoch_us + w.time_us();
    f.seq = frame_seq_++;
    f.camera_id = 0;
    f.width = cam_.width;
    f.height = cam_.height;
    f.stride = 3 * cam_.width;
    f.pixel_format = xb::frame_t::PIXEL_RGB8;
    f.size = f.stride * f.height;
    f.data.resize(f.size);
    return xb_renderer_render(renderer_, &scene, f.data.data(), f.stride) == 0;
}

bool Runner::advance(int64_t t_us, Sink &sink, bool stop_at_frame)
{
    World &w = *world_;
    if (frame_pending())
        emit_frame(sink);
    while (w.time_us() < t_us) {
        // The scene of a frame is the state at mid-exposure: the renderer
        // blurs it over the shutter around that instant.
        if (renderer_ && w.time_us() >= next_frame_us_) {
            next_frame_us_ += frame_period_us_;
            pending_frame_.clear();
            pending_frame_.emplace_back();
            if (!render_frame(&pending_frame_[0]))
                pending_frame_.clear();
            else if (stop_at_frame)
                return true;
            emit_frame(sink);
        }
        det_.observe(w);
        w.step();
        xb::detections_t d;
        while (det_.pop_ready(w.time_us(), &d))
            pending_det_.push_back(d);
        std::vector<uint8_t> rep = w.take_replies();
        if (!rep.empty()) {
            xb::radio_packet_t p;
            p.utime = opt_.epoch_us + w.time_us();
            p.seq = reply_seq_++;
            p.frame_utime = 0;
            p.num_bytes = (int32_t)rep.size();
            p.bytes = std::move(rep);
            sink.replies(p);
        }
        if (w.time_us() >= next_truth_us_) {
            xb::sim_truth_t t = make_truth();
            t.seq = truth_seq_++;
            contacts_to_truth(w.contacts(), opt_.epoch_us, &t);
            sink.truth(t);
            next_truth_us_ += truth_period_us_;
        }
        if (!pending_det_.empty()) {
            if (stop_at_frame)
                return true;
            emit_frame(sink);
        }
    }
    return false;
}

int64_t Runner::pending_utime() const
{
    if (!pending_frame_.empty())
        return pending_frame_[0].utime;
    return pending_det_.empty() ? 0 : pending_det_[0].utime;
}

void Runner::emit_frame(Sink &sink)
{
    for (const xb::frame_t &f : pending_frame_) {
        sink.frame(f);
        last_frame_utime_ = f.utime;
    }
    for (const xb::detections_t &d : pending_det_) {
        sink.detections(d);
        last_frame_utime_ = d.frame_utime;
    }
    pending_frame_.clear();
    pending_det_.clear();
}

}  // namespace sim
