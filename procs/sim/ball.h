/* The ball: a 46 g solid sphere on carpet, sliding and rolling friction.
 *
 * A kicked ball leaves without spin and slides: friction mu_slide g slows it
 * and spins it up until the contact point stops slipping (at 5/7 of the kick
 * speed for a solid sphere, I = 2/5 m r^2); from then on it rolls and
 * decelerates by mu_roll g.  roll_vel is the velocity the current spin
 * alone would give (omega x r); the contact slips with vel - roll_vel. */
#ifndef SIM_BALL_H
#define SIM_BALL_H
#include <Eigen/Dense>

namespace sim {

struct BallParams {
    double radius = 0.0215, mass = 0.046;  // m, kg (DESIGN.md §3)
    double mu_slide = 0.35;   // sliding friction on carpet: chosen
    double mu_roll = 0.035;   // rolling resistance coefficient: chosen (0.34 m/s^2)
    double restitution_wall = 0.6, restitution_robot = 0.5;  // chosen
};

struct BallState {
    Eigen::Vector2d pos = Eigen::Vector2d::Zero(), vel = Eigen::Vector2d::Zero();
    Eigen::Vector2d roll_vel = Eigen::Vector2d::Zero();
    bool held = false;  // by a dribbler: moved by the robot, not by friction
};

void ball_step(const BallParams &p, BallState &b, double dt);
// Distance a ball kicked without spin at speed v0 travels until it stops.
double ball_stop_distance(const BallParams &p, double v0);

}  // namespace sim
#endif
