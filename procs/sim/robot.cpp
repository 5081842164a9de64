#include "robot.h"

#include <cmath>
#include <utility>

extern "C" {
#include "xb_kinematics.h"
}

namespace sim {

namespace {

constexpr double kGravity = 9.81;

Eigen::Matrix2d rot(double phi)
{
    return Eigen::Rotation2Dd(phi).toRotationMatrix();
}

// z of w x q: the velocity a rotation w gives the point q.
Vec2 cross_w(double w, const Vec2 &q) { return Vec2(-w * q.y(), w * q.x()); }

double cross(const Vec2 &a, const Vec2 &b) { return a.x() * b.y() - a.y() * b.x(); }

// Moment balance about S of the rigid chassis (the general form of eq. 3.32):
// sum N = M g; sum q_y N = -h sum F_y; sum q_x N = -h sum F_x.
void load_transfer(RobotModel &m)
{
    Mat3 A;
    Mat3 B = Mat3::Zero();
    const double h = m.p.cog_height;
    for (int i = 0; i < 3; i++) {
        const Vec2 q = m.pos.col(i) - m.cog;
        A.col(i) = Vec3(1, q.y(), q.x());
        B(1, i) = -h * m.dir(1, i);
        B(2, i) = -h * m.dir(0, i);
    }
    const Eigen::PartialPivLU<Mat3> lu(A);
    m.F = lu.solve(B);
    m.G = lu.solve(Vec3(m.p.mass * kGravity, 0, 0));
}

}  // namespace

RobotModel make_robot_model(const xb_robot_params_t &p, double wheel_mass, double roller_damping)
{
    RobotModel m;
    m.p = p;
    for (auto &w : m.wheel)
        w = wheel_coeffs(p.motor, p.wheel_radius, wheel_mass);
    m.adhesion = {p.adhesion.mu_max, p.adhesion.slip_at_max, p.adhesion.mu_slide, 0.02};
    m.pos << 0, 0, -p.wheel_b,  //
        -p.wheel_a, p.wheel_a, 0;
    m.dir << 1, 1, 0,  //
        0, 0, -1;
    // thesis (s_x, s_y) -> robot frame, as xb_kin_to_robot()
    m.cog = Vec2(p.cog_y, -p.cog_x);
    for (int i = 0; i < 3; i++)
        m.arm(i) = cross(m.pos.col(i) - m.cog, m.dir.col(i));
    load_transfer(m);
    m.v_coulomb = 0.005;
    m.roller_damping = roller_damping;
    return m;
}

const Eigen::Matrix2d &robot_rotation(const RobotState &s)
{
    if (!(s.rot_phi == s.phi)) {
        s.rot = rot(s.phi);
        s.rot_phi = s.phi;
    }
    return s.rot;
}

Vec3 robot_pose(const RobotModel &m, const RobotState &s)
{
    const Vec2 o = s.cog_pos - robot_rotation(s) * m.cog;
    return Vec3(o.x(), o.y(), s.phi);
}

Vec3 robot_velocity(const RobotModel &m, const RobotState &s)
{
    const Vec2 v = s.cog_vel - cross_w(s.omega, robot_rotation(s) * m.cog);
    return Vec3(v.x(), v.y(), s.omega);
}

void robot_place(const RobotModel &m, RobotState &s, double x, double y, double phi)
{
    s = RobotState();
    s.phi = phi;
    s.cog_pos = Vec2(x, y) + rot(phi) * m.cog;
}

// Rows map (V_x, V_y, omega) of S in the field frame to each wheel's ground
// speed along its drive direction (and, with perp, across it); R = rot(phi).
static Mat3 ground_jacobian(const RobotModel &m, const Eigen::Matrix2d &R, bool perp)
{
    Mat3 J;
    for (int i = 0; i < 3; i++) {
        Vec2 d = m.dir.col(i);
        if (perp)
            d = Vec2(-d.y(), d.x());
        const Vec2 q = m.pos.col(i) - m.cog;
        J.row(i).head<2>() = (R * d).transpose();
        J(i, 2) = d.dot(Vec2(-q.y(), q.x()));
    }
    return J;
}

Vec3 ground_speeds(const RobotModel &m, const RobotState &s)
{
    return ground_jacobian(m, robot_rotation(s), false) * Vec3(s.cog_vel.x(), s.cog_vel.y(), s.omega);
}

// (E - mu F)^-1 of eq. 3.35 by cofactors (a fixed 3x3), computed once per
// evaluation for the forces and their Jacobian (two LU solves before).
static Mat3 load_inverse(const RobotModel &m, const Vec3 &mu)
{
    return (Mat3::Identity() - mu.asDiagonal() * m.F).inverse();
}

// Eq. 3.35 with Ainv = load_inverse(m, mu).
static void wheel_forces(const RobotModel &m, const Vec3 &mu, const Mat3 &Ainv, Vec3 *f_r, Vec3 *f_z)
{
    Vec3 f = Ainv * mu.cwiseProduct(m.G);
    Vec3 z = m.F * f + m.G;
    if (z.minCoeff() < 0) {
        z = z.cwiseMax(0.0);
        f = mu.cwiseProduct(z);
    }
    *f_r = f;
    *f_z = z;
}

// Eq. 3.35: f_r = (E - mu F)^-1 mu G.  A wheel whose load would go negative
// has lifted: its load is zero and the others keep their computed share.
void wheel_forces(const RobotModel &m, const Vec3 &mu, Vec3 *f_r, Vec3 *f_z)
{
    wheel_forces(m, mu, load_inverse(m, mu), f_r, f_z);
}

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// (diag(mass) - dt jac) dz = b by Gaussian elimination with partial
// pivoting on a row-major array (Eigen's PartialPivLU runs its dynamic-size
// blocked kernels for a 6x6).
Vec6 newton_solve(const Vec6 &mass, double dt, const Mat6 &jac, const Vec6 &b)
{
    double a[6][7];
    for (int r = 0; r < 6; r++) {
        for (int c = 0; c < 6; c++)
            a[r][c] = -dt * jac(r, c);
        a[r][r] += mass(r);
        a[r][6] = b(r);
    }
    double inv[6];  // pivot reciprocals: one division per column, none chained
    for (int c = 0; c < 6; c++) {
        int p = c;
        for (int r = c + 1; r < 6; r++)
            if (std::fabs(a[r][c]) > std::fabs(a[p][c]))
                p = r;
        if (p != c)
            for (int k = c; k < 7; k++)
                std::swap(a[c][k], a[p][k]);
        inv[c] = 1 / a[c][c];
        for (int r = c + 1; r < 6; r++) {
            const double f = a[r][c] * inv[c];
            for (int k = c + 1; k < 7; k++)
                a[r][k] -= f * a[c][k];
        }
    }
    Vec6 x;
    for (int c = 5; c >= 0; c--) {
        double v = a[c][6];
        for (int k = c + 1; k < 6; k++)
            v -= a[c][k] * x(k);
        x(c) = v * inv[c];
    }
    return x;
}

// What a step's Newton iterations share: phi is constant within a step.
struct StepFrame {
    Mat3 Jb, Jp;  // ground-speed Jacobians along and across the wheels
    Mat3 damp;    // roller_damping Jp^T Jp
};

// Generalised forces phi(z) on z = (v_r, V_x, V_y, omega) and, if jac, their
// Jacobian.  Rim forces act on the body through the transpose of the
// ground-speed Jacobian (virtual work), so the torque about S is eq. 3.33.
void forces(const RobotModel &m, const StepFrame &fr, const Vec6 &z, const Vec3 &u, RobotState &s, Vec6 *phi_v,
            Mat6 *jac)
{
    const Mat3 &Jb = fr.Jb, &Jp = fr.Jp;
    const Vec3 v_r = z.head<3>(), body = z.tail<3>();
    const Vec3 v_b = Jb * body;
    Vec3 mu, dmu_dr, dmu_db;  // dmu/dv_r, dmu/dv_b
    for (int i = 0; i < 3; i++) {
        double d, ds_dr, ds_db;
        s.slip(i) = slip(m.adhesion, v_r(i), v_b(i));
        mu(i) = mu_of_slip(m.adhesion, s.slip(i), &d);
        slip_gradient(m.adhesion, v_r(i), v_b(i), &ds_dr, &ds_db);
        dmu_dr(i) = d * ds_dr;
        dmu_db(i) = d * ds_db;
    }
    const Mat3 Ainv = load_inverse(m, mu);
    wheel_forces(m, mu, Ainv, &s.f_r, &s.f_z);
    double dF[3];
    for (int i = 0; i < 3; i++)
        (*phi_v)(i) = motor_force(m.wheel[i], u(i), v_r(i), m.v_coulomb, &dF[i]) - s.f_r(i);
    const Mat3 Jt = Jb.transpose(), Jpt = Jp.transpose();
    phi_v->tail<3>() = Jt * s.f_r - m.roller_damping * (Jpt * (Jp * body));
    if (!jac)
        return;
    // df/dz = (E - mu F)^-1 diag(f_Z) dmu/dz, dmu/dz = [diag(dmu_dr), diag(dmu_db) Jb]
    const Mat3 Af = Ainv * s.f_z.asDiagonal();
    Eigen::Matrix<double, 3, 6> dfdz;
    dfdz << Af * dmu_dr.asDiagonal(), Af * (dmu_db.asDiagonal() * Jb);
    jac->topRows<3>() = -dfdz;
    for (int i = 0; i < 3; i++)
        (*jac)(i, i) += dF[i];
    jac->bottomRows<3>() = Jt * dfdz;
    jac->bottomRightCorner<3, 3>() -= fr.damp;
}

}  // namespace

// Backward Euler in the six velocities, solved by Newton's method: the slip
// curve saturates, so a single linearisation would overshoot the adhesion
// limit on a voltage step.  Beyond its peak mu(s) falls, so the implicit
// equations can have other roots far from the current state (a wheel at
// rest was thrown to -1.3 m/s in one step by 0.15 V); a backtracking line
// search on the residual keeps Newton on the root next to the state.
void step_dynamic(const RobotModel &m, RobotState &s, const Vec3 &u, double dt)
{
    Vec6 z0;
    z0 << s.v_r, s.cog_vel, s.omega;
    if (u.isZero(0) && z0.isZero(0)) {
        // At rest and unpowered every force is exactly zero (slip 0, mu 0,
        // motor and Coulomb terms 0): the step leaves the state as it is.
        s.slip.setZero();
        s.f_r.setZero();
        s.f_z = m.G.cwiseMax(0.0);
        s.voltage = u;
        return;
    }
    StepFrame fr;
    const Eigen::Matrix2d R = robot_rotation(s);
    fr.Jb = ground_jacobian(m, R, false);
    fr.Jp = ground_jacobian(m, R, true);
    fr.damp = m.roller_damping * (fr.Jp.transpose() * fr.Jp);
    Vec6 mass;
    mass << m.wheel[0].K_J, m.wheel[1].K_J, m.wheel[2].K_J, m.p.mass, m.p.mass, m.p.inertia;
    // Residual in velocity units (each row over its mass), so rows compare.
    // Each evaluation leaves its slips and forces in s: the last one is at
    // the solution.
    auto residual = [&](const Vec6 &z, Mat6 *jac) {
        Vec6 phi_v;
        forces(m, fr, z, u, s, &phi_v, jac);
        return Vec6((mass.cwiseProduct(z - z0) - dt * phi_v).cwiseQuotient(mass));
    };
    Vec6 z = z0;
    Mat6 jac, jac1;
    Vec6 g = residual(z, &jac);
    for (int it = 0; it < 20 && g.cwiseAbs().maxCoeff() > 1e-10; it++) {
        const Vec6 dz = newton_solve(mass, dt, jac, -g.cwiseProduct(mass));
        double alpha = 1;
        // The full step usually holds: its Jacobian is the next iteration's.
        Vec6 z1 = z + dz, g1 = residual(z1, &jac1);
        bool full = true;
        while (g1.norm() >= g.norm() && alpha > 1e-3) {
            alpha *= 0.5;
            z1 = z + alpha * dz;
            g1 = residual(z1, nullptr);
            full = false;
        }
        z = z1;
        if (full) {
            g = g1;
            jac = jac1;
        } else {
            g = residual(z, &jac);
        }
        if (alpha * dz.cwiseAbs().maxCoeff() < 1e-9)
            break;
    }
    const Vec3 body0 = z0.tail<3>(), body1 = z.tail<3>();
    s.v_r = z.head<3>();
    s.cog_vel = body1.head<2>();
    s.omega = body1(2);
    s.voltage = u;
    // Trapezoidal positions keep the kinematic limit second-order accurate.
    s.cog_pos += 0.5 * dt * (body0.head<2>() + body1.head<2>());
    s.phi += 0.5 * dt * (body0(2) + body1(2));
    s.wheel_angle += 0.5 * dt * (z0.head<3>() + s.v_r) / m.p.wheel_radius;
}

void step_kinematic(const RobotModel &m, RobotState &s, const Vec3 &w, double dt)
{
    const xb_wheel_geom_t g = {m.p.wheel_a, m.p.wheel_b, m.p.wheel_radius};
    xb_vec3 wheels = {w(0), w(1), w(2)}, thesis, local;
    xb_kin_wheels_to_local(&g, wheels, thesis);
    xb_kin_to_robot(thesis, local);
    const Vec2 v_local(local[0], local[1]);
    const double omega = local[2];
    Vec3 o = robot_pose(m, s);
    // Midpoint rule: the heading at half step rotates the local velocity.
    const Vec2 d = rot(s.phi + 0.5 * omega * dt) * v_local * dt;
    const double phi1 = s.phi + omega * dt;
    s.phi = phi1;
    s.omega = omega;
    s.cog_pos = Vec2(o.x() + d.x(), o.y() + d.y()) + rot(phi1) * m.cog;
    s.cog_vel = rot(phi1) * v_local + cross_w(omega, rot(phi1) * m.cog);
    s.v_r = w * m.p.wheel_radius;
    s.wheel_angle += w * dt;
    s.slip.setZero();
}

}  // namespace sim
