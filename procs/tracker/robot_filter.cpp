/* The robot Kalman filter (see robot_filter.h). */
#include "robot_filter.h"

#include <algorithm>
#include <cmath>

#include "geom.h"

namespace xbt {

/* Below this speed the velocity's turn rate means nothing (m/s); it is
 * bounded by this (rad/s). */
static constexpr double kTurnSpeed = 0.1, kMaxTurn = 10.0;
/* Below this speed the acceleration state is damped toward rest (m/s). */
static constexpr double kRestSpeed = 0.2;

void robot_kf_init(RobotKF *kf, const RobotMeas &z, int64_t t, const RobotConfig &c)
{
    kf->s << z.x, z.y, z.has_phi ? z.phi : 0.0, 0, 0, 0, 0, 0;
    kf->P.setZero();
    kf->P(0, 0) = kf->P(1, 1) = z.pos_var;
    /* An unknown orientation: the first angle measurement takes over. */
    kf->P(2, 2) = z.has_phi ? z.phi_var : 10.0;
    /* A new robot may already move: velocity prior of about 2 m/s. */
    kf->P(3, 3) = kf->P(4, 4) = 4.0;
    kf->P(5, 5) = 25.0;
    /* Its acceleration is found from the motion; a wide prior only adds
     * noise to the first frames of a robot standing still. */
    kf->P(6, 6) = kf->P(7, 7) = 1.0;
    kf->t = t;
    (void)c;
}

/* Process noise of white-noise acceleration with density q over dt, for the
 * (position i, rate i+3) pair. */
static void add_wna(RobotMat &Q, int i, double q, double dt)
{
    Q(i, i) += q * dt * dt * dt / 3.0;
    Q(i, i + 3) += q * dt * dt / 2.0;
    Q(i + 3, i) += q * dt * dt / 2.0;
    Q(i + 3, i + 3) += q * dt;
}

/* Process noise of white-noise jerk with density j over dt, for the
 * (position i, velocity i+3, acceleration i+6) triple. */
static void add_wnj(RobotMat &Q, int i, double j, double dt)
{
    const int k[3] = {i, i + 3, i + 6};
    const double d2 = dt * dt, d3 = d2 * dt, d4 = d3 * dt, d5 = d4 * dt;
    const double q[3][3] = {{d5 / 20, d4 / 8, d3 / 6}, {d4 / 8, d3 / 3, d2 / 2}, {d3 / 6, d2 / 2, dt}};
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++)
            Q(k[a], k[b]) += j * q[a][b];
}

/* Variance var of a velocity change made in the middle of dt, for the
 * (position i, rate i+3) pair. */
static void add_step(RobotMat &Q, int i, double var, double dt)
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
static void command_step(RobotVec *s, RobotMat *Q, const BodyCommand &u, double dt, const RobotConfig &c)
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
    RobotMat F = RobotMat::Identity();
    for (int i = 0; i < 3; i++)
        F(i, i + 3) = dt;
    /* A robot at rest keeps no acceleration: the acceleration state decays
     * faster, and is driven less, the slower the robot (with the jerk noise
     * of a moving one, standing robots were tracked 20 % more noisily). */
    const double speed = std::hypot(kf->s(3), kf->s(4));
    const double moving = std::clamp(speed / kRestSpeed, 0.05, 1.0);
    const double corr = c.accel_corr * moving;
    const double decay = std::exp(-dt / corr);
    for (int i = 0; i < 2; i++) {
        F(i, i + 6) = 0.5 * dt * dt;
        F(i + 3, i + 6) = dt;
        F(i + 6, i + 6) = decay;
    }
    RobotVec &s = kf->s;
    if (u.valid) {
        /* A body-frame command turns with the robot, and so does the
         * velocity it produced: circles are followed without lag. */
        double turn = s(5) * dt;
        F.block<2, 2>(0, 3) = dt * Eigen::Rotation2Dd(turn / 2.0).toRotationMatrix();
        F.block<2, 2>(3, 3) = Eigen::Rotation2Dd(turn).toRotationMatrix();
    }
    /* The jerk of a turning path: for motion on a circle the acceleration
     * turns with the velocity, j = -w_v^2 v with w_v = (v x a) / |v|^2 the
     * velocity's turn rate.  Fed in as a known input, it leaves the
     * constant-acceleration model unbiased on circles (without it the speed
     * on a 1 m circle at 1 m/s came out 3.5 % high). */
    Eigen::Vector2d jerk = Eigen::Vector2d::Zero();
    const double sp2 = s(3) * s(3) + s(4) * s(4);
    if (!u.valid && sp2 > kTurnSpeed * kTurnSpeed) {
        const double wv = std::clamp((s(3) * s(7) - s(4) * s(6)) / sp2, -kMaxTurn, kMaxTurn);
        jerk = -wv * wv * s.segment<2>(3);
    }
    s = F * s;
    for (int i = 0; i < 2; i++) {
        s(i) += jerk(i) * dt * dt * dt / 6.0;
        s(i + 3) += jerk(i) * dt * dt / 2.0;
        s(i + 6) += jerk(i) * dt;
    }
    RobotMat Q = RobotMat::Zero();
    if (u.valid)
        command_step(&s, &Q, u, dt, c);
    s(2) = xb_wrap_angle(s(2));
    add_wna(Q, 0, c.accel_noise * q_scale, dt);
    add_wna(Q, 1, c.accel_noise * q_scale, dt);
    add_wnj(Q, 0, c.jerk_noise * moving * q_scale, dt);
    add_wnj(Q, 1, c.jerk_noise * moving * q_scale, dt);
    add_wna(Q, 2, c.alpha_noise * a_scale, dt);
    kf->P = F * kf->P * F.transpose() + Q;
    kf->t = t;
}

void robot_kf_hold(RobotKF *kf, int64_t t, const RobotConfig &c)
{
    double dt = (double)(t - kf->t) * 1e-6;
    if (dt <= 0)
        return;
    /* Where it is held the position keeps its filter variance (plus the
     * white-noise acceleration's): a single misread of its id elsewhere must
     * not capture the track; a robot back elsewhere re-anchors it after
     * reinit_frames.  Velocity and acceleration are unknown again. */
    RobotMat P = RobotMat::Zero();
    P.topLeftCorner<3, 3>() = kf->P.topLeftCorner<3, 3>();
    P(0, 0) += c.accel_noise * dt * dt * dt / 3.0;
    P(1, 1) += c.accel_noise * dt * dt * dt / 3.0;
    P(2, 2) += c.alpha_noise * dt * dt * dt / 3.0;
    P(3, 3) = P(4, 4) = c.max_speed * c.max_speed;
    P(5, 5) = 25.0;
    P(6, 6) = P(7, 7) = c.max_accel * c.max_accel;
    kf->P = P;
    kf->s.tail<5>().setZero();
    kf->t = t;
}

void robot_kf_widen(RobotKF *kf, const RobotMeas &z, double dt, const RobotConfig &c)
{
    if (dt <= 0)
        return;
    const double lim = c.maneuver_accel * dt;
    double ix = std::min(std::fabs(z.x - kf->s(0)) / dt, lim), iy = std::min(std::fabs(z.y - kf->s(1)) / dt, lim);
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
    Eigen::Matrix<double, kRobotStates, M> PHt = kf->P.template leftCols<M>();
    Eigen::Matrix<double, kRobotStates, M> K = S.ldlt().solve(PHt.transpose()).transpose();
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
    f.x += kf.s(3) * dt_back + 0.5 * kf.s(6) * dt_back * dt_back;
    f.y += kf.s(4) * dt_back + 0.5 * kf.s(7) * dt_back * dt_back;
    f.phi = xb_wrap_angle(z.phi + kf.s(5) * dt_back);
    f.pos_var += 0.5 * (kf.P(3, 3) + kf.P(4, 4)) * dt_back * dt_back;
    f.phi_var += kf.P(5, 5) * dt_back * dt_back;
    return f;
}

} // namespace xbt
