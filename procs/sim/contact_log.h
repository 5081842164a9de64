/* Counts the contacts of a World for SIM_TRUTH (robot-robot, robot-wall,
 * robot-ball).  observe() runs after every physics step: a pair whose gap
 * (distance of the hulls) is below kTouch after the contacts were resolved
 * touches; a touch that begins is one event, with the approach speed along
 * the contact normal taken from the velocities before that step.  A contact
 * ends when the gap opens beyond kRelease (hysteresis: a robot pushing
 * another, or resting against a wall, stays one contact).  A robot counts
 * its hull (disc cut by the kicker plate) against the ball, its disc
 * against robots and walls, as contacts.cpp resolves them. */
#ifndef SIM_CONTACT_LOG_H
#define SIM_CONTACT_LOG_H
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "walls.h"
#include "xb/sim_truth_t.hpp"

namespace sim {

class World;

struct ContactEvent {
    int64_t t_us = 0;
    int kind = 0;              // xb::sim_contact_t::KIND_*
    int team_a = 0, id_a = 0;  // the robot
    int team_b = -1, id_b = -1;
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
    double rel_speed = 0;      // m/s, >= 0
};

class ContactLog {
public:
    static constexpr double kTouch = 1e-4;    // m: closer counts as touching
    static constexpr double kRelease = 1e-3;  // m: a touch ends beyond this gap

    void observe(const World &w);
    // Events begun since the last take().
    std::vector<ContactEvent> take();
    int64_t robot_contacts() const { return robot_contacts_; }
    int64_t count(int kind) const { return by_kind_[kind]; }
    // Forgets who touches whom (a teleport is no contact).
    void reset_touching() { primed_ = false; }

private:
    struct Prev {
        Eigen::Vector2d pos, vel;
        double omega, phi;
    };
    void begin(const World &w, int kind, int a, int b, const Eigen::Vector2d &pt, double speed);

    bool primed_ = false;
    std::vector<Wall> walls_;
    std::vector<Prev> prev_;
    Eigen::Vector2d prev_ball_vel_ = Eigen::Vector2d::Zero();
    std::vector<uint8_t> rr_, rw_, rb_;  // touching state per robot pair, robot x wall, robot
    std::vector<ContactEvent> pending_;
    std::vector<Eigen::Vector3d> pose_, vel_;  // observe()'s scratch: every robot's pose and velocity
    int64_t robot_contacts_ = 0, by_kind_[3] = {0, 0, 0};
};

// Puts the log's running counter and the events since the last call into t
// (event times: epoch_us + simulated time, as every message time).
void contacts_to_truth(ContactLog &log, int64_t epoch_us, xb::sim_truth_t *t);

}  // namespace sim
#endif
