/* Scenario files (libconfig, config/scenarios/): which robots exist and
 * where they start, the ball, the robot and field parameter files, the
 * camera noise model and optional physics settings.  Robot and field files
 * are looked up beside the scenario first, then in xb_config_dir().
 *
 *   scenario: {
 *     robot_config = "robot-lukas.cfg"; field_config = "field-ssl2008.cfg";
 *     robots = ( { team = "YELLOW"; id = 0; x = -1.0; y = 0.0; phi = 0.0; }, ... );
 *     ball = { x = 0.0; y = 0.0; vx = 0.0; vy = 0.0; };        # optional
 *     camera = { latency = 0.03; sigma_xy = 0.002; ... };       # optional
 *     ball_model = { mu_slide = 0.35; mu_roll = 0.035; ... };   # optional
 *   };
 * A robot entry may say  drive = "voltage";  (no firmware, motors idle). */
#ifndef SIM_SCENARIO_H
#define SIM_SCENARIO_H
#include <memory>
#include <string>
#include <vector>

#include "detections.h"
#include "world.h"

namespace sim {

struct ScenarioRobot {
    int team, id;
    double x, y, phi;
    Drive drive;
};

struct Scenario {
    std::string robot_config, field_config;  // resolved paths
    xb_robot_params_t robot;
    xb_field_params_t field;
    xb_camera_params_t camera;
    std::vector<ScenarioRobot> robots;
    Vec2 ball_pos = Vec2::Zero(), ball_vel = Vec2::Zero();
    CameraNoise noise;
    WorldParams world;
};

// 0, or -1 with a one-line reason naming the file (and setting) in *err.
int load_scenario(const std::string &path, Scenario *out, std::string *err);
std::unique_ptr<World> make_world(const Scenario &s);

}  // namespace sim
#endif
