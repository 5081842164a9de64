/* Kalman filter of one robot: state (x, y, phi, vx, vy, omega, ax, ay) in
 * the field frame.  The translation is a constant-acceleration model whose
 * acceleration decays with the correlation time accel_corr (Singer), driven
 * by white-noise jerk (jerk_noise) and white-noise acceleration
 * (accel_noise); the rotation is constant rate.  With a constant-velocity
 * model the velocity of a robot on a circle lagged the truth (0.11-0.15 m/s
 * on a 1 m circle at 1 m/s, and predicted over the 30 ms camera latency the
 * velocity is another 3.4 degrees behind); with the acceleration in the
 * state the velocity turns with the circle.  With a commanded body velocity
 * the velocity follows the command as a first-order lag (time constant
 * cmd_tau), so turning and accelerating robots are predicted without lag.
 * phi is kept wrapped to (-pi, pi] and every angle innovation is wrapped. */
#ifndef ROBOT_FILTER_H
#define ROBOT_FILTER_H
#include <Eigen/Dense>
#include <cstdint>

#include "tracker_config.h"

namespace xbt {

constexpr int kRobotStates = 8; // x, y, phi, vx, vy, omega, ax, ay
using RobotVec = Eigen::Matrix<double, kRobotStates, 1>;
using RobotMat = Eigen::Matrix<double, kRobotStates, kRobotStates>;

/* A commanded body velocity (robot frame: +x forward, +y left). */
struct BodyCommand {
    bool valid;
    double vx, vy, omega;
};

struct RobotKF {
    RobotVec s;
    RobotMat P;
    int64_t t; // utime the state refers to
};

/* One robot measurement: position and, if has_phi, orientation. */
struct RobotMeas {
    double x, y, phi;
    bool has_phi;
    double pos_var, phi_var; // variances
};

void robot_kf_init(RobotKF *kf, const RobotMeas &z, int64_t t, const RobotConfig &c);
/* Moves kf to time t (t >= kf->t); q_scale / a_scale multiply the
 * acceleration / angular acceleration noise. */
void robot_kf_predict(RobotKF *kf, int64_t t, const BodyCommand &u, double q_scale, double a_scale,
                      const RobotConfig &c);
/* Moves kf to time t without moving the robot: an unseen robot is no longer
 * extrapolated.  Velocity and acceleration become unknown (zero, with the
 * variances of a robot that may do anything); the position keeps its
 * variance (the published pos_sigma says how far it may have gone). */
void robot_kf_hold(RobotKF *kf, int64_t t, const RobotConfig &c);
/* A manoeuvre the model did not expect: the velocity variance grows by the
 * squared innovation rate, at most by (maneuver_accel dt)^2, so the next
 * measurements set the new velocity (unbounded, a lag built up over many
 * frames came out as one velocity jump: 0.77 m/s spikes). */
void robot_kf_widen(RobotKF *kf, const RobotMeas &z, double dt, const RobotConfig &c);
/* Squared Mahalanobis distance of the position innovation of z; the
 * innovation and its mean variance per axis in *y and *s if given. */
double robot_kf_pos_chi2(const RobotKF &kf, const RobotMeas &z, Eigen::Vector2d *y = nullptr, double *s = nullptr);
void robot_kf_update(RobotKF *kf, const RobotMeas &z);
/* A measurement from a frame older than the filter: carried forward along
 * the estimated velocity, its variance grown by the velocity uncertainty. */
RobotMeas robot_meas_forward(const RobotKF &kf, const RobotMeas &z, double dt_back);

} // namespace xbt
#endif
