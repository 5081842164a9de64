/* Test scenes for the tracker: exact ground truth of robots on straight
 * lines (optionally spinning), circles and accelerating runs, and of a ball
 * lying in front of a robot until it is kicked along the robot's heading and
 * then rolls with constant friction deceleration; from it, per frame, the
 * DETECTIONS a camera would send (Gaussian noise on position and angle),
 * with windows in which a robot is hidden or its jersey incomplete, and the
 * COMMANDS (the true body velocities) the tracker may use as control input.
 * Deterministic: the same seed gives the same messages. */
#ifndef TRACKER_SCENE_H
#define TRACKER_SCENE_H
#include <cstdint>
#include <random>
#include <vector>

#include "xb/detections_t.hpp"
#include "xb/robot_cmd_t.hpp"

namespace scene {

enum Motion { LINE, CIRCLE, ACCEL };

struct Plan {
    int team, id;
    Motion motion;
    double x0, y0;   // LINE/ACCEL: start; CIRCLE: centre
    double heading;  // LINE/ACCEL: direction of travel; CIRCLE: start angle on the circle
    double speed;    // LINE/CIRCLE: m/s; ACCEL: top speed
    double param;    // LINE: spin rad/s; CIRCLE: radius m; ACCEL: acceleration m/s^2
    double phi0;     // LINE: orientation at t = 0
};

struct Truth {
    double x, y, phi, vx, vy, omega; // field frame
    double bvx, bvy;                 // body frame velocity
};

struct Window {
    int team, id, from, to; // frames [from, to)
};

struct Scene {
    std::vector<Plan> robots;
    int64_t epoch = 1700000000000000LL; // utime of t = 0 of the motions
    int64_t t0 = 1700000000000000LL;    // frame 0 capture time, us
    double fps = 50.0;
    double vision_latency = 0.004;   // DETECTIONS utime - frame_utime, s
    double pos_sigma = 0.004, phi_sigma = 0.017453, ball_sigma = 0.001;
    /* Ball: lies in front of the kicker (team, id; a LINE robot, moving with
     * it if it moves: dribbling) and is kicked at kick_t seconds; it slides (slide_decel) down
     * to 5/7 of kick_speed, then rolls (roll_decel). */
    bool ball = false;
    int kicker_team = 0, kicker_id = 0;
    double kick_t = 1e9, kick_speed = 1.8, slide_decel = 3.4, roll_decel = 0.34;
    std::vector<Window> hidden, incomplete;
    int ball_hidden_from = -1, ball_hidden_to = -1; // frames [from, to) without the ball
    int removed_team = -1, removed_id = -1, removed_from = 1 << 30;
    int camera_id = 0;
    /* The robots follow their commands as a first-order lag with this time
     * constant, so the command leads the body velocity by cmd_tau * accel. */
    double cmd_tau = 0.1;
};

/* n robots (1..32) on lines, circles and accelerating runs spread over the
 * field, the last one (BLUE 15) standing with the ball, kicked at 1 s. */
Scene crowd(int n);
int64_t frame_utime(const Scene &s, int frame);
/* Motion time (s since epoch) of a frame and of a utime. */
double frame_time(const Scene &s, int frame);
double time_of(const Scene &s, int64_t utime);
Truth robot_truth(const Plan &p, double t);
/* Ball position and velocity (x, y, vx, vy) at t seconds. */
void ball_truth(const Scene &s, double t, double out[4]);
const Plan *find_plan(const Scene &s, int team, int id);
xb::detections_t detections(const Scene &s, int frame, std::mt19937_64 &rng);
/* The body-velocity commands of one team at one frame. */
xb::robot_cmd_t commands(const Scene &s, int team, int frame);

} // namespace scene
#endif
