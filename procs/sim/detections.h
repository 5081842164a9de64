/* What the camera reports (DETECTIONS) from the exact world state: one
 * frame every 1/fps s, each robot and the ball with Gaussian position and
 * angle noise, dropped with a probability per object and frame, an ID bit
 * misread now and then, and delivered latency seconds after the frame.
 * Pixel coordinates come from the renderer's camera model (render.h).  All
 * randomness comes from one generator seeded at construction: the same
 * seed and world give the same messages.  Times are simulated microseconds
 * plus the epoch passed in. */
#ifndef SIM_DETECTIONS_H
#define SIM_DETECTIONS_H
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "render.h"
#include "world.h"
#include "xb/detections_t.hpp"

namespace sim {

struct CameraNoise {
    double fps = 50;
    double latency = 0.030;     // s from exposure to publication: chosen
    double sigma_xy = 0.002;    // m
    double sigma_phi = 0.02;    // rad
    double dropout = 0.02;      // per robot and frame
    double ball_dropout = 0.02; // per frame
    double misread = 0.005;     // per robot and frame: one ID bit read wrong
    int camera_id = 0;
};

class DetectionModel {
public:
    DetectionModel(const CameraNoise &n, const xb_camera_model_t &cam, uint64_t seed, int64_t epoch_us);

    // Call after every world step: takes a frame when one is due.
    void observe(const World &w);
    // The next detections whose latency has passed by simulated time t_us.
    bool pop_ready(int64_t t_us, xb::detections_t *out);
    int64_t frame_period_us() const { return period_us_; }
    void set_epoch(int64_t us) { epoch_us_ = us; }

private:
    xb::detections_t capture(const World &w);

    CameraNoise n_;
    xb_camera_model_t cam_;
    std::mt19937_64 rng_;
    int64_t epoch_us_, period_us_, next_frame_us_ = 0, seq_ = 0;
    std::deque<xb::detections_t> pending_;
    std::vector<double> project_xyz_, project_uv_;  // capture()'s scratch: points to project, their pixels
};

}  // namespace sim
#endif
