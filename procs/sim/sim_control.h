/* SIM_CONTROL (xb_sim_control_t): places robots and the ball in a World
 * with a given velocity, like the SSL simulation protocol's teleport (the
 * ssl-bridge, the referee's ball placement and tests use it).
 *
 * Every entry is checked before it is applied: a robot must exist in the
 * world (team, id), every number must be finite, positions inside the
 * walls (robot: its whole disc), speeds at most kMaxSpeed.  A bad entry is
 * skipped and described in *problems (one line each); the good ones are
 * applied.  A placed robot keeps its wheel angles (the firmware's encoders
 * do not jump) and gets rim speeds that match its new velocity (no slip);
 * a placed ball rolls without slipping and is released from a dribbler
 * (ball_z is not used: the ball moves in the plane).
 * Touches present right after a placement are not counted as contacts. */
#ifndef SIM_SIM_CONTROL_H
#define SIM_SIM_CONTROL_H
#include <string>
#include <vector>

#include "world.h"

extern "C" {
#include "xb_sim_control_t.h"
}

namespace sim {

constexpr double kMaxPlaceSpeed = 10.0;  // m/s, robots and ball
constexpr double kMaxPlaceOmega = 50.0;  // rad/s

// Returns the number of placements applied (robots + ball).
int apply_sim_control(World &w, const xb_sim_control_t &m, std::vector<std::string> *problems);

// One robot: pose of the wheel-axes crossing and its velocity, field frame.
void place_robot(SimRobot &r, double x, double y, double phi, double vx, double vy, double omega);
void place_ball(World &w, double x, double y, double vx, double vy);

}  // namespace sim
#endif
