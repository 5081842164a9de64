#include "detections.h"

#include <cmath>

namespace sim {

DetectionModel::DetectionModel(const CameraNoise &n, const xb_camera_model_t &cam, uint64_t seed, int64_t epoch_us)
    : n_(n), cam_(cam), rng_(seed), epoch_us_(epoch_us), period_us_(std::llround(1e6 / n.fps))
{
}

void DetectionModel::observe(const World &w)
{
    if (w.time_us() < next_frame_us_)
        return;
    pending_.push_back(capture(w));
    next_frame_us_ += period_us_;
}

bool DetectionModel::pop_ready(int64_t t_us, xb::detections_t *out)
{
    const int64_t latency_us = std::llround(n_.latency * 1e6);
    if (pending_.empty() || pending_.front().frame_utime - epoch_us_ + latency_us > t_us)
        return false;
    *out = pending_.front();
    pending_.pop_front();
    // The modelled delivery time; the step that publishes it may end up to
    // one physics step later.
    out->utime = out->frame_utime + latency_us;
    out->seq = seq_++;
    return true;
}

xb::detections_t DetectionModel::capture(const World &w)
{
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    xb::detections_t d;
    d.utime = 0;
    d.seq = 0;
    d.frame_utime = epoch_us_ + w.time_us();
    d.camera_id = (int16_t)n_.camera_id;
    // Pixel coordinates in one projection call at the end: per point, the
    // OpenCV setup cost more than the physics of a step.
    std::vector<double> &xyz = project_xyz_, &uv = project_uv_;
    xyz.clear();
    for (int i = 0; i < w.num_robots(); i++) {
        const SimRobot &r = w.robot(i);
        // Draw every number whether or not the robot is dropped, so one
        // robot's dropout does not shift the noise of the others.
        const double ex = gauss(rng_), ey = gauss(rng_), ep = gauss(rng_);
        const double u_drop = uni(rng_), u_mis = uni(rng_);
        const int bit = (int)(uni(rng_) * 4) & 3;
        if (u_drop < n_.dropout)
            continue;
        const Vec3 p = robot_pose(r.model, r.state);
        xb::robot_detection_t rd;
        rd.team = (int8_t)r.team;
        rd.id = (int8_t)(u_mis < n_.misread ? r.id ^ (1 << bit) : r.id);
        rd.x = p.x() + n_.sigma_xy * ex;
        rd.y = p.y() + n_.sigma_xy * ey;
        rd.phi = std::remainder(p.z() + n_.sigma_phi * ep, 2 * M_PI);
        rd.confidence = 1.0;
        rd.markers_seen = 0x1F;
        rd.reconstructed = false;
        xyz.insert(xyz.end(), {rd.x, rd.y, r.model.p.height});
        d.robots.push_back(rd);
    }
    d.num_robots = (int32_t)d.robots.size();
    const double bx = gauss(rng_), by = gauss(rng_), u_ball = uni(rng_);
    if (u_ball >= n_.ball_dropout) {
        const BallState &b = w.ball();
        xb::ball_detection_t bd;
        bd.x = b.pos.x() + n_.sigma_xy * bx;
        bd.y = b.pos.y() + n_.sigma_xy * by;
        bd.z = w.params().ball.radius;
        bd.confidence = 1.0;
        // the centre, and a point on the rim for the image radius
        xyz.insert(xyz.end(), {bd.x, bd.y, bd.z, bd.x + bd.z, bd.y, bd.z});
        d.balls.push_back(bd);
    }
    d.num_balls = (int32_t)d.balls.size();
    uv.resize(xyz.size() / 3 * 2);
    xb_camera_project_n(&cam_, xyz.data(), xyz.size() / 3, uv.data());
    size_t k = 0;
    for (xb::robot_detection_t &rd : d.robots) {
        rd.pixel_x = uv[k++];
        rd.pixel_y = uv[k++];
    }
    for (xb::ball_detection_t &bd : d.balls) {
        bd.pixel_x = uv[k++];
        bd.pixel_y = uv[k++];
        const double ux = uv[k++], uy = uv[k++];
        const double rpx = std::hypot(ux - bd.pixel_x, uy - bd.pixel_y);
        bd.area = (int32_t)std::lround(M_PI * rpx * rpx);
    }
    return d;
}

}  // namespace sim
