/* Drives a World in simulated time and produces the sim's messages:
 * SIM_TRUTH (decimated), DETECTIONS (camera model), PACKETS_REPLY (robot
 * reply bytes, after the control cycle that sent them) and, with a
 * renderer, FRAME (RGB8, one per camera period, time stamp = mid-exposure).
 * Every utime is epoch + simulated time; seq counts per channel from 0.
 * The sink receives each message as it falls due; LCM is main()'s business. */
#ifndef SIM_RUNNER_H
#define SIM_RUNNER_H
#include <cstdint>
#include <memory>
#include <vector>

#include "detections.h"
#include "render.h"
#include "scenario.h"
#include "world.h"
#include "xb/frame_t.hpp"
#include "xb/radio_packet_t.hpp"
#include "xb/sim_truth_t.hpp"

namespace sim {

class Sink {
public:
    virtual ~Sink() = default;
    virtual void truth(const xb::sim_truth_t &) {}
    virtual void detections(const xb::detections_t &) {}
    virtual void replies(const xb::radio_packet_t &) {}
    virtual void frame(const xb::frame_t &) {}
};

struct RunnerOptions {
    uint64_t seed = 1;
    int64_t epoch_us = 0;
    double truth_rate = 100;   // Hz of SIM_TRUTH
    bool render = false;
    double light_ramp = 0, light_tint = 0;  // uneven light of the rendered frames (render.h)
};

class Runner {
public:
    // The renderer, if options.render, uses cam; create() failures leave
    // render_error() set and rendering off.
    Runner(const Scenario &s, const RunnerOptions &o, const xb_camera_model_t &cam);
    ~Runner();
    Runner(const Runner &) = delete;
    Runner &operator=(const Runner &) = delete;

    // Steps until simulated time t_us, handing due messages to sink.  With
    // stop_at_frame it returns true as soon as a camera frame (FRAME or
    // DETECTIONS) is due, before it goes out and before the time moves on
    // (lockstep: the world waits there for the processes); emit_frame hands
    // it to sink (advance does, if it was not), last_frame_utime() is then
    // its capture time.
    bool advance(int64_t t_us, Sink &sink, bool stop_at_frame = false);
    bool frame_pending() const { return !pending_frame_.empty() || !pending_det_.empty(); }
    int64_t pending_utime() const; // message time of the frame due, 0 = none
    void emit_frame(Sink &sink);
    int64_t last_frame_utime() const { return last_frame_utime_; }
    void radio_input(const uint8_t *bytes, size_t n) { world_->radio_input(bytes, n); }
    World &world() { return *world_; }
    int64_t time_us() const { return world_->time_us(); }
    const std::string &render_error() const { return render_error_; }
    // Message time of simulated t = 0 (set when the loop starts).
    int64_t epoch() const { return opt_.epoch_us; }
    void set_epoch(int64_t us)
    {
        opt_.epoch_us = us;
        det_.set_epoch(us);
    }

    xb::sim_truth_t make_truth() const;

private:
    bool render_frame(xb::frame_t *out);

    RunnerOptions opt_;
    std::unique_ptr<World> world_;
    DetectionModel det_;
    xb_renderer_t *renderer_ = nullptr;
    xb_camera_model_t cam_;
    std::string render_error_;
    int64_t truth_period_us_, next_truth_us_ = 0, frame_period_us_, next_frame_us_ = 0;
    int64_t truth_seq_ = 0, reply_seq_ = 0, frame_seq_ = 0, last_frame_utime_ = 0;
    std::vector<xb::frame_t> pending_frame_;      // rendered, not yet handed out
    std::vector<xb::detections_t> pending_det_;  // due, not yet handed out
};

}  // namespace sim
#endif
