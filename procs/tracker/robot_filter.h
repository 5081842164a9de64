/* Kalman filter of one robot: state (x, y, phi, vx, vy, omega) in the field
 * frame.  Without a command the model is constant velocity with white-noise
 * acceleration; with a commanded body velocity the velocity follows the
 * command as a first-order lag (time constant cmd_tau), so turning and
 * accelerating robots are predicted without lag.  phi is kept wrapped to
 * (-pi, pi] and every angle innovation is wrapped. */
#ifndef ROBOT_FILTER_H
#define ROBOT_FILTER_H
#include <Eigen/Dense>
#include <cstdint>

#include "tracker_config.h"

namespace xbt {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/* A commanded body velocity (robot frame: +x forward, +y left). */
struct BodyCommand {
    bool valid;
    double vx, vy, omega;
};

struct RobotKF {
    Vec6 s;
    Mat6 P;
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
/* A manoeuvre the model did not expect: the velocity variance grows by the
 * squared innovation rate, so the next measurements set the new velocity. */
void robot_kf_widen(RobotKF *kf, const RobotMeas &z, double dt);
/* Squared Mahalanobis distance of the position innovation of z; the
 * innovation and its mean variance per axis in *y and *s if given. */
double robot_kf_pos_chi2(const RobotKF &kf, const RobotMeas &z, Eigen::Vector2d *y = nullptr, double *s = nullptr);
void robot_kf_update(RobotKF *kf, const RobotMeas &z);
/* A measurement from a frame older than the filter: carried forward along
 * the estimated velocity, its variance grown by the velocity uncertainty. */
RobotMeas robot_meas_forward(const RobotKF &kf, const RobotMeas &z, double dt_back);

} // namespace xbt
#endif
