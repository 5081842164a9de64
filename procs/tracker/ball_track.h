/* The ball track: candidate choice, the friction filter, and the events
 * derived from the robots around it.  A launch is a velocity change the
 * filter did not expect (innovation beyond maneuver_chi2); for
 * kick_settle_frames frames its speed and instant are refined, back along
 * the path from the point where it began, and the ball slides until 5/7 of
 * that speed.  A launch that raises the speed by kick_dv or more, away from
 * a robot whose centre was within kick_radius of the ball before, is a kick
 * by that robot.  Held: the ball
 * stays hold_frames in the dribbler zone in front of a robot, moving with it;
 * while held and unseen it is carried along with the robot.  Touch: a robot
 * centre within touch_radius, a kick, or holding. */
#ifndef BALL_TRACK_H
#define BALL_TRACK_H
#include <cstdint>
#include <vector>

#include "ball_filter.h"
#include "path_buffer.h"
#include "tracker_config.h"

namespace xbt {

/* A robot as the ball logic sees it, at the ball's frame time. */
struct RobotView {
    int team, id;
    double x, y, phi, vx, vy;
};

struct BallCandidate {
    double x, y, z, pos_var;
};

struct BallTrack {
    bool valid = false, visible = false;
    BallKF kf{Vec4::Zero(), Mat4::Zero(), 0, 0};
    double z = 0;
    int64_t last_seen = 0;
    /* After a manoeuvre (launch): the state before it, the robot near it,
     * and frames left in which launch speed, instant and slide are refined. */
    int launch_frames = 0;
    bool kick_reported = false;
    double pre_speed = 0, pre_x = 0, pre_y = 0;
    int kick_team = -1, kick_id = -1;
    bool kicked = false;     // reported in this frame
    int64_t kick_utime = 0;
    double kick_speed = 0;
    int touch_team = -1, touch_id = -1;
    /* Dribbler: robot candidate, frames in the zone, offset in its frame. */
    int hold_team = -1, hold_id = -1, hold_count = 0;
    bool held = false;
    double hold_lx = 0, hold_ly = 0;
    /* The previous measurement and how far it was off the prediction: a
     * kick shortly before a frame shows there first, below the gate. */
    double last_zx = 0, last_zy = 0, last_ix = 0, last_iy = 0, last_chi2 = 0;
    int64_t last_zt = 0;
    PathBuffer path;
};

/* One camera frame at time t: candidates (may be empty) and the robots. */
void ball_track_frame(BallTrack *b, int64_t t, const std::vector<BallCandidate> &cands,
                      const std::vector<RobotView> &robots, const Config &c);
/* Clears the per-frame flags once a frame has been published. */
void ball_track_published(BallTrack *b);

} // namespace xbt
#endif
