/* Frame grouping, commands, the ball, track life cycle (tracker_core.h). */
#include "tracker_core.h"

#include <cmath>

#include "xb_sane.h"

namespace xbt {

Tracker::Tracker(const Config &cfg) : cfg_(cfg) {}

static int64_t us(double s) { return (int64_t)std::llround(s * 1e6); }

/* Commanded velocities beyond these are faults, whatever the robot (m/s, rad/s). */
constexpr double kMaxCommandSpeed = 10.0, kMaxCommandOmega = 60.0;

/* Times in (0, 2^62) us (146 000 years): any difference of two fits int64. */
static bool sane_time(int64_t t) { return t > 0 && t < (int64_t(1) << 62); }

bool Tracker::pending_before(const xb::detections_t &d) const
{
    return !published_ && d.frame_utime > frame_t_ + us(cfg_.frame_tolerance);
}

bool Tracker::frame_complete() const { return !published_ && cams_in_frame_ >= cfg_.cameras; }

void Tracker::begin_frame(int64_t frame_t, int camera)
{
    if (frame_t_ == 0 || frame_t > frame_t_ + us(cfg_.frame_tolerance)) {
        frame_t_ = frame_t;
        cam_mask_ = 0;
        cams_in_frame_ = 0;
        published_ = false;
        stats_.frames++;
    } else if (frame_t < frame_t_ - us(cfg_.frame_tolerance)) {
        return; // a lagging camera: its measurements count, not towards this frame
    }
    uint32_t bit = 1u << (camera & 31);
    if (!(cam_mask_ & bit)) {
        cam_mask_ |= bit;
        cams_in_frame_++;
    }
}

/* Everything but the counters and the output sequence numbers: after a
 * confirmed jump of the frame times no track, command or ball time fits. */
void Tracker::restart_world()
{
    for (auto &team : robots_)
        for (RobotTrack &tr : team)
            tr = RobotTrack();
    for (auto &team : cmds_)
        for (TimedCommand &c : team)
            c = TimedCommand();
    clock_ = ClockOffset();
    ball_ = BallTrack();
    frame_t_ = 0;
    cams_in_frame_ = 0;
    cam_mask_ = 0;
    published_ = true;
    stats_.time_restarts++;
}

/* time_guard.h: a frame time (or clock offset) that jumps is not adopted
 * until a second frame confirms it; a confirmed jump restarts the model. */
bool Tracker::times_sane(const xb::detections_t &d, std::vector<std::string> *problems)
{
    const int64_t jump = us(cfg_.max_jump);
    TimeVerdict frame = time_guard_check(&frame_guard_, d.frame_utime, clock_utime_, jump, true);
    TimeVerdict offset = time_guard_check(&offset_guard_, d.utime - d.frame_utime, clock_utime_, jump, false);
    if (frame == TimeVerdict::HOLD || offset == TimeVerdict::HOLD) {
        stats_.held_times++;
        problems->push_back("camera " + std::to_string(d.camera_id) + ": frame_utime " +
                            std::to_string(d.frame_utime) + " / utime " + std::to_string(d.utime) +
                            " not where the frames before lead (beyond max_jump); held until a second frame confirms it");
        return false;
    }
    if (frame == TimeVerdict::JUMP) {
        problems->push_back("camera " + std::to_string(d.camera_id) + ": frame times jumped by " +
                            std::to_string((d.frame_utime - frame_t_) / 1000) + " ms, confirmed: tracks restarted");
        restart_world();
    } else if (offset == TimeVerdict::JUMP) {
        clock_ = ClockOffset(); // the camera's clock was stepped: learn its offset again
    }
    return true;
}

void Tracker::add_detections(const xb::detections_t &d, std::vector<std::string> *problems)
{
    if (!sane_time(d.frame_utime) || !sane_time(d.utime)) {
        stats_.bad_detections++;
        problems->push_back("camera " + std::to_string(d.camera_id) + ": frame_utime " +
                            std::to_string(d.frame_utime) + " / utime " + std::to_string(d.utime) + " not a time");
        return;
    }
    if (!times_sane(d, problems))
        return;
    if (frame_t_ != 0 && d.frame_utime < frame_t_ - us(cfg_.max_lag)) {
        stats_.late_frames++;
        problems->push_back("camera " + std::to_string(d.camera_id) + ": frame " +
                            std::to_string((frame_t_ - d.frame_utime) / 1000) + " ms older than the newest, dropped");
        return;
    }
    clock_offset_add(&clock_, d.utime, d.frame_utime);
    begin_frame(d.frame_utime, d.camera_id);
    /* Before the update: a track unseen for longer is not predicted so far. */
    drop_stale(frame_t_);
    update_robots(d, problems);
    update_ball(d, problems);
}

std::vector<RobotView> Tracker::robot_views(int64_t t) const
{
    std::vector<RobotView> v;
    for (int team = 0; team < kTeams; team++)
        for (int id = 0; id < kIds; id++) {
            const RobotTrack &tr = robots_[team][id];
            if (!tr.active || t - tr.last_seen > us(cfg_.robot.drop_timeout))
                continue;
            const RobotVec &s = tr.kf.s;
            v.push_back({team, id, s(0), s(1), s(2), s(3), s(4)});
        }
    return v;
}

void Tracker::update_ball(const xb::detections_t &d, std::vector<std::string> *problems)
{
    std::vector<BallCandidate> cands;
    const double var = cfg_.ball.pos_sigma * cfg_.ball.pos_sigma;
    for (const xb::ball_detection_t &b : d.balls) {
        if (!xb_sane_position(b.x, b.y) || !std::isfinite(b.z) || std::fabs(b.z) > XB_SANE_MAX_COORD ||
            !std::isfinite(b.confidence)) {
            stats_.bad_detections++;
            problems->push_back("camera " + std::to_string(d.camera_id) + ": non-finite or out-of-range ball");
            continue;
        }
        double w = b.confidence > 0.05 ? b.confidence : 0.05;
        cands.push_back({b.x, b.y, b.z, var / w});
    }
    /* Highest confidence first: a new track starts on the likeliest one. */
    std::stable_sort(cands.begin(), cands.end(),
                     [](const BallCandidate &a, const BallCandidate &b) { return a.pos_var < b.pos_var; });
    bool was_kicked = ball_.kicked;
    ball_track_frame(&ball_, d.frame_utime, cands, robot_views(d.frame_utime), cfg_);
    if (ball_.kicked && !was_kicked)
        stats_.kicks++;
}

void Tracker::drop_stale(int64_t t)
{
    for (int team = 0; team < kTeams; team++)
        for (int id = 0; id < kIds; id++) {
            RobotTrack &tr = robots_[team][id];
            if (!tr.active)
                continue;
            double timeout = tr.hits >= cfg_.robot.confirm_frames ? cfg_.robot.drop_timeout
                                                                  : cfg_.robot.new_drop_timeout;
            if (t - tr.last_seen > us(timeout)) {
                tr.active = false;
                stats_.dropped++;
            }
        }
}

bool Tracker::add_commands(const xb::robot_cmd_t &cmd, std::string *problem)
{
    if (cmd.team != 0 && cmd.team != 1) {
        *problem = "COMMANDS: team " + std::to_string(cmd.team) + " is neither 0 nor 1";
        return false;
    }
    if (!sane_time(cmd.utime)) {
        *problem = "COMMANDS: utime " + std::to_string(cmd.utime) + " is not a time";
        return false;
    }
    for (const xb::robot_command_t &c : cmd.commands) {
        if (c.id < 0 || c.id >= kIds) {
            *problem = "COMMANDS: robot id " + std::to_string(c.id) + " out of range";
            return false;
        }
        TimedCommand &tc = cmds_[cmd.team][c.id];
        if (c.level == xb::robot_command_t::LEVEL_BODY_VELOCITY) {
            /* a hint, not a fact: beyond what any robot can do it is a fault */
            if (!std::isfinite(c.vx) || !std::isfinite(c.vy) || !std::isfinite(c.omega) ||
                std::hypot(c.vx, c.vy) > kMaxCommandSpeed || std::fabs(c.omega) > kMaxCommandOmega) {
                *problem = "COMMANDS: robot " + std::to_string(c.id) + ": body velocity out of range";
                return false;
            }
            tc = {true, cmd.utime, c.vx, c.vy, c.omega};
        } else if (c.level == xb::robot_command_t::LEVEL_STOP) {
            tc = {true, cmd.utime, 0, 0, 0};
        } else {
            /* Other levels give no velocity the filter could use. */
            tc.valid = false;
        }
    }
    return true;
}

} // namespace xbt
