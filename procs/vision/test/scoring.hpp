/* Scoring of the vision's robots against the rendered truth, shared by
 * the rendered-frame tests: a true robot is found when a detection of its
 * team and ID lies within 5 cm; every detection matched to no true robot
 * is a false robot.  Robots closer than `touching` to another robot are
 * not scored (the jersey window assumes robots apart), nor are detections
 * within 0.1 m of such a robot. */
#ifndef XBV_TEST_SCORING_HPP
#define XBV_TEST_SCORING_HPP
#include <vector>

#include "../../sim/render/render.h"
#include "../pipeline.hpp"

namespace xbv_test {

struct Figures {
    long frames = 0, robot_frames = 0, found = 0, false_robots = 0, reconstructed = 0;
    std::vector<double> pos_err, ang_err; /* mm, degrees */
    double rate() const { return robot_frames ? (double)found / robot_frames : 0; }
    double false_per_frame() const { return frames ? (double)false_robots / frames : 0; }
};

double quantile(std::vector<double> v, double q);
/* true if two robots of the scene are closer than d. */
bool overlapping(const xb_render_scene_t &s, double d = 0.2);
/* Scores the robots with speeds in [vmin, vmax) (false robots only if vmin is 0). */
void score(const xb_render_scene_t &s, const std::vector<xbv_robot_t> &robots, Figures &f, double touching = 0,
           double vmin = 0, double vmax = 1e9);

} // namespace xbv_test
#endif
