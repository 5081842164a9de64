/* Our commands and simulator control <-> the SSL simulation protocol.
 *
 * Robot control (COMMANDS_<team>, robot_cmd_t <-> RobotControl): body
 * velocity (LEVEL_BODY_VELOCITY) is the SSL local velocity (forward, left,
 * angular); LEVEL_STOP is a zero local velocity; LEVEL_NONE sends no move
 * command (kicker and dribbler only).  The other levels (voltage, wheel
 * speed or position of our three wheels, local position, Lissajous, track
 * elements) have no SSL counterpart: such a robot is left out (counted).
 * Kick: KICK_NOW and KICK_ON_BARRIER both become kick_speed (an SSL
 * simulator kicks when the ball reaches the kicker), straight (kick_angle 0);
 * a received kick_speed > 0 becomes KICK_ON_BARRIER.  Dribbler ON/AUTO become
 * dribbler_speed = the configured rpm; received speed > 0 is DRIBBLER_ON.
 * Received global velocities are turned into the robot frame with the
 * robot's tracked orientation (no pose known: robot left out, counted);
 * wheel velocities (four wheels) and chip kicks are refused with an error
 * in the response.
 *
 * Simulator control (SIM_CONTROL, sim_control_t <-> SimulatorCommand):
 * teleports of the ball and of robots.  A teleport leaves out what it does
 * not set: a robot teleport needs x, y and orientation here; the ball needs
 * x and y.  Unsupported (error in the response, the rest still applied):
 * simulation speed, configuration, by_force, removing or adding robots
 * (present), teleport_safely, the ball's vz. */
#ifndef SSL_SIM_MAP_H
#define SSL_SIM_MAP_H
#include <functional>
#include <string>

#include "ssl_map.h"
#include "ssl_simulation.pb.h"
#include "xb/robot_cmd_t.hpp"
#include "xb/sim_control_t.hpp"

namespace sslb {

struct SimParams {
    double dribbler_rpm = 3000.0;  // sent for DRIBBLER_ON / AUTO
    double max_speed = 10.0;       // m/s, larger received velocities are refused
    double max_omega = 50.0;       // rad/s
    double max_kick = 20.0;        // m/s
    std::string source = "ssl-bridge";
    int max_robots = 32;
};

void commands_to_ssl(const xb::robot_cmd_t &c, const SimParams &p, ssl::RobotControl *out, Problems *pr);

/* The tracked orientation of a robot: true and *phi, or false if unknown. */
using PoseLookup = std::function<bool(int team, int id, double *phi)>;

/* One RobotControl for team (our number) -> robot_cmd_t; refusals go into
 * resp (SSL error codes) and pr.  false when nothing usable was in it. */
bool ssl_to_commands(const ssl::RobotControl &rc, int team, const SimParams &p, const PoseLookup &pose,
                     int64_t utime, int64_t seq, xb::robot_cmd_t *out, ssl::RobotControlResponse *resp,
                     Problems *pr);

void sim_control_to_ssl(const xb::sim_control_t &c, ssl::SimulatorCommand *out, Problems *pr);

/* false when the command holds nothing we can apply. */
bool ssl_to_sim_control(const ssl::SimulatorCommand &cmd, int64_t utime, int64_t seq, xb::sim_control_t *out,
                        ssl::SimulatorResponse *resp, Problems *pr);

} // namespace sslb
#endif
