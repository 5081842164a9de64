/* Kalman filter of the ball: state (x, y, vx, vy), field frame.  The
 * prediction applies friction as a constant deceleration against the
 * direction of motion (the ball stops, it never reverses): after a kick the
 * ball slides (slide_decel) until its speed is down to roll_speed, 5/7 of the
 * launch speed for a solid sphere, then rolls (roll_decel).  The covariance
 * is propagated with the constant-velocity Jacobian, which the friction term
 * changes by less than decel*dt/speed.  A velocity change the model cannot
 * explain (kick, bounce) is handled by ball_kf_restart. */
#ifndef BALL_FILTER_H
#define BALL_FILTER_H
#include <Eigen/Dense>
#include <cstdint>

#include "tracker_config.h"

namespace xbt {

using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4>;

struct BallKF {
    Vec4 s;
    Mat4 P;
    int64_t t;
    double roll_speed; // sliding while faster than this (0 = rolling)
};

void ball_kf_init(BallKF *kf, double x, double y, double pos_var, int64_t t);
/* Moves the state to time t (t >= kf->t). */
void ball_kf_predict(BallKF *kf, int64_t t, const BallConfig &c);
/* The state at time t without changing kf (for publication). */
Vec4 ball_kf_state_at(const BallKF &kf, int64_t t, const BallConfig &c);
double ball_kf_chi2(const BallKF &kf, double x, double y, double pos_var);
void ball_kf_update(BallKF *kf, double x, double y, double pos_var);
/* After a manoeuvre: position from the measurement, velocity from the step
 * since the previous estimate prev (at dt before), with a wide covariance so
 * the next frames determine it. */
/* The same from two measurements on the new path: z0 (dt before) and z1. */
void ball_kf_restart2(BallKF *kf, double x0, double y0, double dt, double x1, double y1, double pos_var,
                      const BallConfig &c);
void ball_kf_restart(BallKF *kf, const Vec4 &prev, double dt, double x, double y, double pos_var);

} // namespace xbt
#endif
