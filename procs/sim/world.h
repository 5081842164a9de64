/* The simulated world: robots, the ball and the walls, advanced in fixed
 * steps (0.8 ms, 1250 Hz; two steps per 1.6 ms firmware cycle).
 *
 * Each robot is driven either by its own RoboCon firmware (FIRMWARE: fed by
 * radio bytes, see radio_input()) or by voltages the caller sets (VOLTAGE,
 * for tests without the controller; switching a robot to VOLTAGE pauses
 * its firmware).  Per control cycle the world feeds the
 * firmware its sensors and applies PWM x battery to the motor model, kicks
 * (pulse length -> ball speed) and dribbler hold; per step it integrates
 * the robot model, the ball, and resolves robot-robot, robot-wall,
 * ball-robot and ball-wall contacts.  Time is integer microseconds from 0;
 * the same inputs give the same trajectory. */
#ifndef SIM_WORLD_H
#define SIM_WORLD_H
#include <cstdint>
#include <memory>
#include <vector>

#include "ball.h"
#include "contact_log.h"
#include "fw_robot.h"
#include "robot.h"
#include "walls.h"

extern "C" {
#include "xb_params.h"
}

namespace sim {

enum class Drive { FIRMWARE, VOLTAGE };

struct KickerParams {
    double full_pulse_ms = 10;  // pulse of a full kick; matches the firmware's kick_pulse_max_ms
    double drain = 0.9;         // fraction of the charge a full pulse uses: chosen
    double max_voltage = 160;   // V at which a full pulse gives ball_speed_max (§3.2.2)
};

struct SimRobot {
    int team = 0, id = 0;
    Drive drive = Drive::VOLTAGE;
    RobotModel model;
    RobotState state;
    Vec3 voltage = Vec3::Zero();    // VOLTAGE robots: set by the caller
    std::unique_ptr<FwRobot> fw;    // FIRMWARE robots
    double kicker_voltage = 0;      // V on the capacitor
    bool charging = false;
    double dribbler = 0;            // duty 0..1
    bool light_barrier = false;
    double last_kick_speed = 0;     // m/s of the last kick, for tests
};

struct WorldParams {
    int64_t step_us = 800;
    int64_t control_us = 1600;
    double front = 0.07;            // m, flat front (kicker plate) ahead of the centre: chosen
    double restitution_robot = 0.3; // robot-robot and robot-wall: chosen
    bool broad_phase = true;        // false: every pair through the narrow phase (bench baseline)
    BallParams ball;
    KickerParams kicker;
};

class World {
public:
    World(const WorldParams &wp, const xb_field_params_t &field);

    // Adds a robot at rest; returns its index.
    int add_robot(int team, int id, const xb_robot_params_t &p, Drive drive, double x, double y, double phi);
    SimRobot &robot(int i) { return *robots_[i]; }
    const SimRobot &robot(int i) const { return *robots_[i]; }
    int num_robots() const { return (int)robots_.size(); }
    BallState &ball() { return ball_; }
    const BallState &ball() const { return ball_; }
    const WorldParams &params() const { return wp_; }
    const xb_field_params_t &field() const { return field_; }

    // Radio bytes on the air: every firmware robot hears all of them.
    void radio_input(const uint8_t *bytes, size_t n);
    // Reply bytes the robots sent since the last call.
    std::vector<uint8_t> take_replies();

    void step();                  // one fixed step
    void run_until(int64_t t_us); // steps while time() < t_us
    int64_t time_us() const { return t_us_; }
    // Contacts begun so far (contact_log.h), observed after every step.
    ContactLog &contacts() { return contacts_; }
    const ContactLog &contacts() const { return contacts_; }

    // Kicks the ball off robot r with speed v (m/s) along its heading if the
    // ball sits at its kicker; returns whether it did.
    bool kick(SimRobot &r, double v);
    // Ball speed of a kick pulse at the given capacitor voltage.
    double kick_speed(const SimRobot &r, double pulse_ms, double volts) const;

private:
    void control_cycle();
    void actuate_ball(SimRobot &r);
    void collide();
    void update_sensors();

    WorldParams wp_;
    xb_field_params_t field_;
    std::vector<Wall> walls_;
    std::vector<std::unique_ptr<SimRobot>> robots_;
    BallState ball_;
    std::vector<uint8_t> replies_;
    int64_t t_us_ = 0;
    ContactLog contacts_;
    std::vector<double> bounds_;  // collide()'s scratch: each robot's bounding radius
};

// Ball centre in the robot frame.
Vec2 ball_in_robot(const SimRobot &r, const BallState &b);

}  // namespace sim
#endif
