/* The fixed walls of the field as line segments: the boundary wall around
 * the carpet (playing area plus boundary strip) and each goal's two side
 * walls and back wall (its posts are the side walls' ends), field frame. */
#ifndef SIM_WALLS_H
#define SIM_WALLS_H
#include <Eigen/Dense>
#include <vector>

extern "C" {
#include "xb_params.h"
}

namespace sim {

struct Wall {
    Eigen::Vector2d a, b;
    bool goal;  // goal walls are padded: the ball bounces less
};

std::vector<Wall> field_walls(const xb_field_params_t &f);

// Overlap of a disc (centre c, radius r) with a wall: depth > 0 and the unit
// normal from the wall towards the centre, or false.
bool disc_wall_contact(const Eigen::Vector2d &c, double r, const Wall &w, double *depth, Eigen::Vector2d *normal);

}  // namespace sim
#endif
