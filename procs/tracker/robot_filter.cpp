/* The robot Kalman filter (see robot_filter.h). */
#include "robot_filter.h"

#include <algorithm>
#include <cmath>

#include "geom.h"

namespace xbt {

void robot_kf_init(RobotKF *kf, const RobotMeas &z, int64_t t, const RobotConfig &c)
{
    kf->s << z.x, z.y, z.has_phi ? z.phi : 0.0, 0, 0, 0;
    kf->P.setZero();
    kf->P(0, 0) = kf->P(1, 1) = z.pos_var;
    /* An unknown orientation: the first angle measurement takes over. */
    kf->P(2, 2) = z.has_phi ? z.phi_var : 10.0;
    /* A new robot may already move: velocity prior of about 2 m/s. */
    kf->P(3, 3) = kf->P(4, 4) = 4.0;
    kf->P(5, 5) = 25.0;
    kf->t = t;
    (void)c;
}

/* Process noise of white-noise acceleration with density q over dt, for the
 * (position i, rate i+3) pair. */
static void add_wna(Mat6 &Q, int i, double q, double dt)
{
    Q(i, i) += q * dt * dt * dt / 3.0;
    Q(i, i + 3) += q * dt * dt / 2.0;
    Q(i + 3, i) += q * dt * dt / 2.0;
    Q(i + 3, i + 3) += q * dt;
}

/* Variance var of a velocity change made in the middle of dt, for the
 * (position i, rate i+3) pair. */
static void add_step(Mat6 &Q, int i, double var, double dt)
{
    Q(i, i) += var * dt * dt / 4.0;
    Q(i, i + 3) += var * dt / 2.0;
    Q(i + 3, i) += var * dt / 2.0;
    Q(i + 3, i + 3) += var;
}

/* The command is a hint with limited authority: the robot follows it only
 * after the radio and firmware delay, within its acceleration limits, and
 * not at all when blocked.  So the velocity moves towards the commanded one
 * by the first-order lag but at most cmd_accel * dt (cmd_alpha * dt), and the
 * whole change is added as its own variance: consistent detections always
 * outweigh a command the robot does not follow, and a wrong command cannot
 * shrink the velocity variance. */
static void command_step(Vec6 *s, Mat6 *Q, const BodyCommand &u, double dt, const RobotConfig &c)
{
    Eigen::Vector2d uw = Eigen::Rotation2Dd((*s)(2)) * Eigen::Vector2d(u.vx, u.vy);
    double k = 1.0 - std::exp(-dt / c.cmd_tau);
    Eigen::Vector2d dv = k * (uw - s->segment<2>(3));
    double dv_max = c.cmd_accel * dt;
    if (dv.norm() > dv_max)
        dv *= dv_max / dv.norm();
    double dw = std::clamp(k * (u.omega - (*s)(5)), -c.cmd_alpha * dt, c.cmd_alpha * dt);
    s->head<2>() += 0.5 * dt * dv;
    s->segment<2>(3) += dv;
    (*s)(2) += 0.5 * dt * dw;
    (*s)(5) += dw;
    /* The direction is as uncertain as the heading: the same on both axes. */
    add_step(*Q, 0, dv.squaredNorm(), dt);
    add_step(*Q, 1, dv.squaredNorm(), dt);
    add_step(*Q, 2, dw * dw, dt);
}

void robot_kf_predict(RobotKF *kf, int64_t t, const BodyCommand &u, double q_scale, double a_scale,
                      const RobotConfig &c)
{
    double dt = (double)(t - kf->t) * 1e-6;
    if (dt <= 0)
        return;
    Mat6 F = Mat6::Identity();
    for (int i = 0; i < 3; i++)
        F(i, i + 3) = dt;
    Vec6 &s = kf->s;
    if (u.valid) {
        /* A body-frame command turns with the robot, and so does the
         * velocity it produced: circles are followed without lag. */
        double turn = s(5) * dt;
        F.block<2, 2>(0, 3) = dt * Eigen::Rotation2Dd(turn / 2.0).toRotationMatrix();
        F.block<2, 2>(3, 3) = Eigen::Rotation2Dd(turn).toRotationMatrix();
    }
    s = F * s;
    Mat6 Q = Mat6::Zero();
    if (u.valid)
        command_step(&s, &Q, u, dt, c);
    s(2) = xb_wrap_angle(s(2));
    add_wna(Q, 0, c.accel_noise * q_scale, dt);
    add_wna(Q, 1, c.accel_noise * q_scale, dt);
    add_wna(Q, 2, c.alpha_noise * a_scale, dt);
    kf->P = F * kf->P * F.transpose() + Q;
    kf->t = t;
}

void robot_kf_widen(RobotKF *kf, const RobotMeas &z, double dt)
{
    if (dt <= 0)
        return;
    double ix = (z.x - kf->s(0)) / dt, iy = (z.y - kf->s(1)) / dt;
    kf->P(3, 3) += ix * ix;
    kf->P(4, 4) += iy * iy;
    if (z.has_phi) {
        double ip = xb_angle_diff(z.phi, kf->s(2)) / dt;
        kf->P(5, 5) += ip * ip;
    }
}

double robot_kf_pos_chi2(const RobotKF &kf, const RobotMeas &z, Eigen::Vector2d *y_out, double *s_out)
{
    Eigen::Vector2d y(z.x - kf.s(0), z.y - kf.s(1));
    Eigen::Matrix2d S = kf.P.topLeftCorner<2, 2>();
    S(0, 0) += z.pos_var;
    S(1, 1) += z.pos_var;
    if (y_out)
        *y_out = y;
    if (s_out)
        *s_out = 0.5 * S.trace();
    return y.dot(S.ldlt().solve(y));
}

template <int M>
static void update_rows(RobotKF *kf, const Eigen::Matrix<double, M, 1> &y, const Eigen::Matrix<double, M, 1> &r)
{
    /* H selects the first M states, so H P H' and P H' are blocks of P. */
    Eigen::Matrix<double, M, M> S = kf->P.template topLeftCorner<M, M>();
    S.diagonal() += r;
    Eigen::Matrix<double, 6, M> PHt = kf->P.template leftCols<M>();
    Eigen::Matrix<double, 6, M> K = S.ldlt().solve(PHt.transpose()).transpose();
    kf->s += K * y;
    kf->s(2) = xb_wrap_angle(kf->s(2));
    kf->P -= K * PHt.transpose();
    kf->P = 0.5 * (kf->P + kf->P.transpose()).eval();
}

void robot_kf_update(RobotKF *kf, const RobotMeas &z)
{
    if (z.has_phi) {
        Eigen::Vector3d y(z.x - kf->s(0), z.y - kf->s(1), xb_angle_diff(z.phi, kf->s(2)));
        Eigen::Vector3d r(z.pos_var, z.pos_var, z.phi_var);
        update_rows<3>(kf, y, r);
    } else {
        Eigen::Vector2d y(z.x - kf->s(0), z.y - kf->s(1));
        Eigen::Vector2d r(z.pos_var, z.pos_var);
        update_rows<2>(kf, y, r);
    }
}

RobotMeas robot_meas_forward(const RobotKF &kf, const RobotMeas &z, double dt_back)
{
    RobotMeas f = z;
    f.x += kf.s(3) * dt_back;
    f.y += kf.s(4) * dt_back;
    f.phi = xb_wrap_angle(z.phi + kf.s(5) * dt_back);
    f.pos_var += 0.5 * (kf.P(3, 3) + kf.P(4, 4)) * dt_back * dt_back;
    f.phi_var += kf.P(5, 5) * dt_back * dt_back;
    return f;
}

} // namespace xbt
