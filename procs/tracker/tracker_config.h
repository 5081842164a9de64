/* Tracker parameters: measurement noise, process noise, gates, track life
 * cycle, ball model and latency.  Every field has a built-in default (see
 * tracker_config_defaults); a libconfig file may override any of them, and a
 * setting the tracker does not know is an error, so a typo never falls back
 * to a default silently. */
#ifndef TRACKER_CONFIG_H
#define TRACKER_CONFIG_H
#include <string>

namespace xbt {

struct RobotConfig {
    double pos_sigma;        // detection position noise, m (at confidence 1)
    double phi_sigma;        // detection orientation noise, rad
    double accel_noise;      // white-noise acceleration spectral density, m^2/s^3
    double jerk_noise;       // white-noise jerk spectral density, m^2/s^5
    double accel_corr;       // correlation time of the acceleration state, s
    double max_speed;        // a robot's top speed (uncertainty of an unseen one), m/s
    double max_accel;        // a robot's top acceleration (prior of a new track), m/s^2
    double maneuver_accel;   // a manoeuvre widens the velocity by at most this times dt, m/s^2
    double alpha_noise;      // same for the angle, rad^2/s^3
    double gate_chi2;        // Mahalanobis gate on the position innovation
    double gate_min;         // innovations below this distance always pass, m
    double maneuver_chi2;    // above: the velocity covariance is widened by the innovation
    double adapt_chi2;       // mean innovation beyond this (chi2, 2 dof): acceleration noise grows
    double adapt_max;        // up to this factor
    double spare_dist;       // detection without a trusted id joins a track this close, m
    int reinit_frames;       // consecutive gate misses before a track is moved
    int confirm_frames;      // hits before NEW -> CONFIRMED
    double coast_after;      // s without a detection before COASTING
    double coast_limit;      // s: extrapolated at most this long past the last detection; then INVISIBLE, held
    double drop_timeout;     // s without a detection before a confirmed track is dropped
    double new_drop_timeout; // same for a track still NEW
    double cmd_tau;          // time constant of the velocity following the command, s
    double cmd_timeout;      // a command older than this is not used, s
    double cmd_accel;        // the command changes the predicted velocity at most this fast, m/s^2
    double cmd_alpha;        // ... and the angular velocity, rad/s^2
    double accel_tau;        // low-pass of the published acceleration, s
};

struct BallConfig {
    double pos_sigma;        // m
    double accel_noise;      // m^2/s^3
    double roll_decel;       // rolling friction deceleration, m/s^2
    double slide_decel;      // sliding friction deceleration right after a kick, m/s^2 (0 = none)
    double rest_speed;       // below: not moving, m/s
    double gate_dist;        // a candidate farther than this from the track is ignored, m
    double maneuver_chi2;    // innovation above: velocity change (kick, bounce)
    double kick_dv;          // speed gain that counts as a kick, m/s
    double kick_radius;      // a kicking robot's centre is at most this far from the ball, m
    int kick_settle_frames;  // frames in which kick_speed is still refined
    double touch_radius;     // centre distance that counts as a touch, m
    double robot_radius;     // m
    double hold_depth;       // dribbler zone in front of the robot, m
    double hold_width;       // half width of the dribbler zone, m
    double hold_speed;       // max speed of the ball relative to the robot when held, m/s
    int hold_frames;         // frames in the zone before "held"
    double lost_timeout;     // s without a detection before the ball track ends
};

struct Config {
    RobotConfig robot;
    BallConfig ball;
    double actuation_latency; // s added to the publication time for the prediction
    double max_lag;           // a frame older than the track by more is dropped, s
    double max_jump;          // frame times (or clock offsets) jumping further are held until confirmed, s
    double latency_bound;     // (utime - frame_utime) beyond this for every recent frame is a clock offset, s
    int cameras;              // DETECTIONS messages (cameras) that make one frame
    double frame_tolerance;   // frame times closer than this are the same frame, s
    int paths_every;          // publish PATHS every n-th frame
    double path_spacing;      // m between path buffer points
    int path_points;          // path buffer length
};

Config tracker_config_defaults();
/* Overrides cfg with the settings in path.  Returns 0, or -1 with a one-line
 * reason naming the file and the setting in err. */
int tracker_config_load(const char *path, Config *cfg, std::string *err);

} // namespace xbt
#endif
