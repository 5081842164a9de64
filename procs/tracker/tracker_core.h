/* tracker_core: the world model of §4.3 as a pure library.  Feed it
 * DETECTIONS (one message per camera and frame) and COMMANDS; ask it for
 * OBJECTS and PATHS at a publication time.  No LCM, no clock: every time
 * comes from message fields, so a replay gives identical output.
 *
 * Robots are keyed by (team, id), at most 16 per team.  A detection with a
 * complete jersey updates the track of its id; one with an incomplete or
 * reconstructed jersey, or the loser of two detections claiming one id,
 * joins the nearest track of its team not yet updated in this frame (within
 * spare_dist and the gate), so id and orientation carry through (§4.6.5).
 * Frames of several cameras update the filters one after another, each
 * measurement weighted by its variance (pos_sigma^2 / confidence). */
#ifndef TRACKER_CORE_H
#define TRACKER_CORE_H
#include <cstdint>
#include <string>
#include <vector>

#include "ball_track.h"
#include "clock_offset.h"
#include "path_buffer.h"
#include "robot_filter.h"
#include "time_guard.h"
#include "tracker_config.h"
#include "xb/detections_t.hpp"
#include "xb/objects_t.hpp"
#include "xb/paths_t.hpp"
#include "xb/robot_cmd_t.hpp"

namespace xbt {

constexpr int kTeams = 2, kIds = 16;

struct RobotTrack {
    bool active = false;
    RobotKF kf{RobotVec::Zero(), RobotMat::Zero(), 0};
    int hits = 0, gate_misses = 0;
    int64_t created = 0, last_seen = 0;
    Eigen::Vector3d acc = Eigen::Vector3d::Zero(); // low-passed (ax, ay, alpha)
    Eigen::Vector3d last_v = Eigen::Vector3d::Zero();
    int64_t last_v_t = 0;
    /* Adaptive process noise: running means of the position and angle
     * innovations, and the factors on accel_noise and alpha_noise. */
    Eigen::Vector2d innov_mean = Eigen::Vector2d::Zero();
    double innov_phi_mean = 0, q_scale = 1.0, a_scale = 1.0;
    PathBuffer path;
};

struct TimedCommand {
    bool valid = false;
    int64_t utime = 0;
    double vx = 0, vy = 0, omega = 0;
};

struct TrackerStats {
    int64_t frames = 0, detections = 0;
    int64_t bad_detections = 0;   // malformed entries (team, id range, non-finite)
    int64_t duplicate_ids = 0;    // a second detection claimed an id and matched no other track
    int64_t reassigned = 0;       // detections whose id was taken from the track they joined
    int64_t gate_rejects = 0;     // detections too far from the track of their id
    int64_t reinits = 0;          // tracks moved after reinit_frames gate misses
    int64_t late_frames = 0;      // frames older than max_lag
    int64_t held_times = 0;       // frames whose time jumped beyond max_jump, held until confirmed (time_guard.h)
    int64_t time_restarts = 0;    // confirmed jumps: the world model started again
    int64_t created = 0, dropped = 0, kicks = 0;
};

struct AssocFrame;
struct AssocSpare;

class Tracker {
public:
    explicit Tracker(const Config &cfg);

    /* True when d belongs to a later frame while the current one has not
     * been published (a camera's message missing): publish that one first. */
    bool pending_before(const xb::detections_t &d) const;
    /* The process set's clock when the next DETECTIONS arrived (us; live:
     * the harness's clock, replay: the log's), for time sanity
     * (time_guard.h); 0 = unknown. */
    void set_clock(int64_t now_utime) { clock_utime_ = now_utime; }
    /* Processes one camera's detections; problems (bad entries, duplicate
     * ids, late frames) are appended to problems, one line each. */
    void add_detections(const xb::detections_t &d, std::vector<std::string> *problems);
    /* The frame has all `cameras` messages and is not yet published. */
    bool frame_complete() const;
    /* Commanded body velocities, the filters' control input.  Returns false
     * (with a reason) on a malformed message. */
    bool add_commands(const xb::robot_cmd_t &cmd, std::string *problem);

    /* The world model predicted to publish_utime + actuation_latency; marks
     * the frame published. */
    void objects(int64_t publish_utime, xb::objects_t *out);
    void paths(int64_t publish_utime, xb::paths_t *out) const;
    /* PATHS are due on every paths_every-th published frame. */
    bool paths_due() const;

    const TrackerStats &stats() const { return stats_; }
    const Config &config() const { return cfg_; }

private:
    Config cfg_;
    RobotTrack robots_[kTeams][kIds];
    TimedCommand cmds_[kTeams][kIds];
    ClockOffset clock_;          // capture clock -> host clock (COMMANDS, publication)
    BallTrack ball_;
    TrackerStats stats_;
    int64_t frame_t_ = 0;        // capture time of the current frame group
    TimeGuard frame_guard_, offset_guard_; // frame_utime and utime - frame_utime
    int64_t clock_utime_ = 0;
    int cams_in_frame_ = 0;
    uint32_t cam_mask_ = 0;
    bool published_ = true;
    int64_t published_frames_ = 0;
    int64_t seq_objects_ = 0;
    mutable int64_t seq_paths_ = 0;

    void begin_frame(int64_t frame_t, int camera);
    bool times_sane(const xb::detections_t &d, std::vector<std::string> *problems);
    void restart_world();
    void update_robots(const xb::detections_t &d, std::vector<std::string> *problems);
    void claim_id(AssocFrame &f, const std::vector<size_t> &group);
    void place_spare(AssocFrame &f, const AssocSpare &sp, std::vector<std::string> *problems);
    void update_ball(const xb::detections_t &d, std::vector<std::string> *problems);
    void drop_stale(int64_t t);
    BodyCommand command_for(int team, int id, int64_t t) const;
    void predict_track(RobotTrack *tr, int team, int id, int64_t t);
    /* Moves kf (of tr) to t: extrapolated up to coast_limit past the last
     * detection, held beyond. */
    void advance(RobotKF *kf, const RobotTrack &tr, int team, int id, int64_t t) const;
    void apply(RobotTrack *tr, const RobotMeas &z, int64_t t, double prev_dt);
    void adapt(RobotTrack *tr, const Eigen::Vector2d &y, double s_var, const RobotMeas &z);
    void start_track(int team, int id, const RobotMeas &z, int64_t t);
    std::vector<RobotView> robot_views(int64_t t) const;
};

} // namespace xbt
#endif
