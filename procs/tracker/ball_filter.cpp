/* The ball Kalman filter (see ball_filter.h). */
#include "ball_filter.h"

#include <algorithm>
#include <cmath>

namespace xbt {

void ball_kf_init(BallKF *kf, double x, double y, double pos_var, int64_t t)
{
    kf->s << x, y, 0, 0;
    kf->P.setZero();
    kf->P(0, 0) = kf->P(1, 1) = pos_var;
    kf->P(2, 2) = kf->P(3, 3) = 4.0;
    kf->t = t;
    kf->roll_speed = 0;
}

/* Decelerates speed v by a for up to dt, but not below v_end; returns the
 * time used and adds the distance to *dist. */
static double brake(double *v, double a, double dt, double v_end, double *dist)
{
    if (a <= 0 || *v <= v_end) {
        return 0;
    }
    double t = std::min(dt, (*v - v_end) / a);
    double v1 = *v - a * t;
    *dist += 0.5 * (*v + v1) * t;
    *v = v1;
    return t;
}

/* Friction-decelerated motion over dt: sliding, then rolling, then rest. */
static Vec4 roll(const Vec4 &s, double dt, const BallConfig &c, double *roll_speed)
{
    double v = std::hypot(s(2), s(3));
    Vec4 out = s;
    if (v <= 0)
        return out;
    double ux = s(2) / v, uy = s(3) / v, dist = 0, v1 = v;
    double used = 0;
    if (*roll_speed > 0) {
        used = brake(&v1, c.slide_decel, dt, *roll_speed, &dist);
        if (v1 <= *roll_speed || c.slide_decel <= 0)
            *roll_speed = 0;
    }
    brake(&v1, c.roll_decel, dt - used, 0.0, &dist);
    out(0) += ux * dist;
    out(1) += uy * dist;
    out(2) = ux * v1;
    out(3) = uy * v1;
    return out;
}

void ball_kf_predict(BallKF *kf, int64_t t, const BallConfig &c)
{
    double dt = (double)(t - kf->t) * 1e-6;
    if (dt <= 0)
        return;
    kf->s = roll(kf->s, dt, c, &kf->roll_speed);
    Mat4 F = Mat4::Identity();
    F(0, 2) = F(1, 3) = dt;
    Mat4 Q = Mat4::Zero();
    double q = c.accel_noise;
    for (int i = 0; i < 2; i++) {
        Q(i, i) = q * dt * dt * dt / 3.0;
        Q(i, i + 2) = Q(i + 2, i) = q * dt * dt / 2.0;
        Q(i + 2, i + 2) = q * dt;
    }
    kf->P = F * kf->P * F.transpose() + Q;
    kf->t = t;
}

Vec4 ball_kf_state_at(const BallKF &kf, int64_t t, const BallConfig &c)
{
    double dt = (double)(t - kf.t) * 1e-6, roll_speed = kf.roll_speed;
    return dt > 0 ? roll(kf.s, dt, c, &roll_speed) : kf.s;
}

double ball_kf_chi2(const BallKF &kf, double x, double y, double pos_var)
{
    Eigen::Vector2d r(x - kf.s(0), y - kf.s(1));
    Eigen::Matrix2d S = kf.P.topLeftCorner<2, 2>();
    S.diagonal().array() += pos_var;
    return r.dot(S.ldlt().solve(r));
}

void ball_kf_update(BallKF *kf, double x, double y, double pos_var)
{
    Eigen::Vector2d r(x - kf->s(0), y - kf->s(1));
    Eigen::Matrix2d S = kf->P.topLeftCorner<2, 2>();
    S.diagonal().array() += pos_var;
    Eigen::Matrix<double, 4, 2> PHt = kf->P.leftCols<2>();
    Eigen::Matrix<double, 4, 2> K = S.ldlt().solve(PHt.transpose()).transpose();
    kf->s += K * r;
    kf->P -= K * PHt.transpose();
    kf->P = 0.5 * (kf->P + kf->P.transpose()).eval();
}

void ball_kf_restart(BallKF *kf, const Vec4 &prev, double dt, double x, double y, double pos_var)
{
    double vx = dt > 0 ? (x - prev(0)) / dt : 0.0, vy = dt > 0 ? (y - prev(1)) / dt : 0.0;
    kf->s << x, y, vx, vy;
    kf->P.setZero();
    kf->P(0, 0) = kf->P(1, 1) = pos_var;
    /* The kick happened somewhere inside the last interval: the step speed
     * is a lower bound only. */
    kf->P(2, 2) = kf->P(3, 3) = 9.0;
}

void ball_kf_restart2(BallKF *kf, double x0, double y0, double dt, double x1, double y1, double pos_var,
                      const BallConfig &c)
{
    /* The step gives the mean velocity of the interval; at its end the
     * sliding ball is slower by half the interval's deceleration. */
    double vx = (x1 - x0) / dt, vy = (y1 - y0) / dt, v = std::hypot(vx, vy);
    double k = v > 0 ? std::max(0.0, v - 0.5 * c.slide_decel * dt) / v : 0.0;
    kf->s << x1, y1, k * vx, k * vy;
    kf->P.setZero();
    for (int i = 0; i < 2; i++) {
        kf->P(i, i) = pos_var;
        kf->P(i, i + 2) = kf->P(i + 2, i) = pos_var / dt;
        kf->P(i + 2, i + 2) = 2.0 * pos_var / (dt * dt);
    }
}

} // namespace xbt
