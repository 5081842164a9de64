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
    m.adhesion = make_adhesion(p.adhesion.mu_max, p.adhesion.slip_at_max, p.adhesion.mu_slide, 0.02);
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

// What a step's Newton iterations share: phi is constant within a step.
struct StepFrame {
    Eigen::Matrix2d R;  // rot(phi): robot frame -> field frame
    Mat3 Jb, Jp;        // ground-speed Jacobians along and across the wheels
    const RobotModel::NewtonConstants *c;
};

const RobotModel::NewtonConstants &newton_constants(const RobotModel &m, double dt)
{
    RobotModel::NewtonConstants &c = m.newton;
    if (c.dt == dt)
        return c;
    c.mass << m.wheel[0].K_J, m.wheel[1].K_J, m.wheel[2].K_J, m.p.mass, m.p.mass, m.p.inertia;
    c.inv_mass = c.mass.cwiseInverse();
    // B = diag(M, M, inertia) + dt roller_damping Jp^T Jp in any frame
    // rotated about z: the mass is the same along x and y, so B^-1 and
    // Jb B^-1 Jb^T are the robot frame's for every heading.
    const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
    const Mat3 Jb = ground_jacobian(m, I, false), Jp = ground_jacobian(m, I, true);
    Mat3 B = dt * m.roller_damping * (Jp.transpose() * Jp);
    B.diagonal() += c.mass.tail<3>();
    c.Binv = B.inverse();
    c.K = Jb * c.Binv;
    c.H = c.K * Jb.transpose();
    c.dt = dt;
    return c;
}

StepFrame step_frame(const RobotModel &m, const RobotState &s, double dt)
{
    StepFrame fr;
    fr.R = robot_rotation(s);
    fr.Jb = ground_jacobian(m, fr.R, false);
    fr.Jp = ground_jacobian(m, fr.R, true);
    fr.c = &newton_constants(m, dt);
    return fr;
}

// One evaluation of the residual and what its Jacobian is made of.  The
// Jacobian of the generalised forces is
//   [ diag(dF) - D1    -D2 Jb        ]   D1 = Af diag(dmu_dr)
//   [ Jb^T D1     Jb^T D2 Jb - damp  ]   D2 = Af diag(dmu_db)
// with Af = (E - mu F)^-1 diag(f_Z) and damp = roller_damping Jp^T Jp:
// newton_step() solves with it without forming it, so the evaluation that
// ends the iteration costs no Jacobian.
struct Eval {
    Vec6 g;  // residual in velocity units (each row over its mass)
    Mat3 Af;
    Vec3 dmu_dr, dmu_db, dF;
};

// Generalised forces phi(z) on z = (v_r, V_x, V_y, omega) and the residual
// of backward Euler.  Rim forces act on the body through the transpose of
// the ground-speed Jacobian (virtual work), so the torque about S is eq. 3.33.
// Leaves its slips and forces in s.
void evaluate(const RobotModel &m, const StepFrame &fr, const Vec6 &z0, const Vec6 &z, const Vec3 &u, double dt,
              RobotState &s, Eval *e)
{
    const Mat3 &Jb = fr.Jb, &Jp = fr.Jp;
    const Vec3 v_r = z.head<3>(), body = z.tail<3>();
    const Vec3 v_b = Jb * body;
    Vec3 mu;
    for (int i = 0; i < 3; i++) {
        double d, ds_dr, ds_db;
        s.slip(i) = slip_with_gradient(m.adhesion, v_r(i), v_b(i), &ds_dr, &ds_db);
        mu(i) = mu_of_slip(m.adhesion, s.slip(i), &d);
        e->dmu_dr(i) = d * ds_dr;
        e->dmu_db(i) = d * ds_db;
    }
    const Mat3 Ainv = load_inverse(m, mu);
    wheel_forces(m, mu, Ainv, &s.f_r, &s.f_z);
    e->Af = Ainv * s.f_z.asDiagonal();
    Vec6 phi_v;
    for (int i = 0; i < 3; i++)
        phi_v(i) = motor_force(m.wheel[i], u(i), v_r(i), m.v_coulomb, &e->dF(i)) - s.f_r(i);
    phi_v.tail<3>() = Jb.transpose() * s.f_r - m.roller_damping * (Jp.transpose() * (Jp * body));
    e->g = (z - z0) - dt * phi_v.cwiseProduct(fr.c->inv_mass);
}

// The Newton step dz of (diag(mass) - dt jac) dz = -mass g.  Adding Jb^T
// times the wheel rows to the body rows leaves [Jb^T diag(a), B] there
// (a = K_J - dt dF, B = diag(M, M, inertia) + dt damp): the body unknowns
// follow from the wheel ones through B^-1, a 3x3 system in the wheel speeds
// remains (a 6x6 elimination before: the same step up to rounding).  With
// T = rot(phi) on (x, y), Jb = Jb_robot T^T and B^-1 = T B_robot^-1 T^T.
Vec6 newton_step(const StepFrame &fr, const Eval &e, double dt)
{
    const RobotModel::NewtonConstants &c = *fr.c;
    const Vec6 r = -e.g.cwiseProduct(c.mass);
    const Vec3 r1 = r.head<3>();
    Vec3 r2;  // body rows in the robot frame
    r2.head<2>() = fr.R.transpose() * r.segment<2>(3);
    r2(2) = r(5);
    const Vec3 a = c.mass.head<3>() - dt * e.dF;
    const Mat3 dtAf = dt * e.Af;
    // S = diag(a) + dt Af (diag(dmu_dr) - diag(dmu_db) H diag(a))
    Mat3 S = dtAf * (Mat3(e.dmu_dr.asDiagonal()) - e.dmu_db.asDiagonal() * c.H * a.asDiagonal());
    S.diagonal() += a;
    const Vec3 rhs = r1 - dtAf * e.dmu_db.cwiseProduct(c.K * r2 + c.H * r1);
    Vec6 dz;
    // By cofactors: no pivoting branches (S is dominated by its diagonal,
    // the rim inertia plus the slip stiffness); pivoting if that failed.
    dz.head<3>() = S.inverse() * rhs;
    if (!dz.head<3>().allFinite())
        dz.head<3>() = S.partialPivLu().solve(rhs);
    const Vec3 q = r1 - a.cwiseProduct(dz.head<3>());
    // B^-1 (r2 + Jb^T q) = B^-1 r2 + K^T q (B is symmetric), back to the field frame
    const Vec3 body = c.Binv * r2 + c.K.transpose() * q;
    dz.segment<2>(3) = fr.R * body.head<2>();
    dz(5) = body(2);
    return dz;
}

// Newton's iteration from z with the evaluation e there: leaves the root in
// z and the evaluation at it in e, or where it stopped (20 iterations, or a
// line search that could not reduce the residual).  Returns whether it
// converged with every full step reducing the residual.
// Residual (m/s, rad/s) at which a step is solved.  1e-7 would do for the
// physics (a robot moves 1e-10 m a step by it) and saves an iteration from
// a warm start (x1.15), but it changes every trajectory after the first
// collisions, and with it one member of the rout formation test brushed
// another at 0.18 m/s: kept at 1e-10 until that test's clearance is robust.
constexpr double kNewtonTol = 1e-10;

bool newton(const RobotModel &m, const StepFrame &fr, const Vec6 &z0, const Vec3 &u, double dt, RobotState &s,
            Vec6 &z, Eval &e)
{
    Eval e1;
    bool clean = true;
    for (int it = 0; it < 20; it++) {
        if (e.g.cwiseAbs().maxCoeff() <= kNewtonTol)
            return clean;
        const Vec6 dz = newton_step(fr, e, dt);
        double alpha = 1;
        Vec6 z1 = z + dz;
        evaluate(m, fr, z0, z1, u, dt, s, &e1);
        const double g_norm2 = e.g.squaredNorm();
        while (e1.g.squaredNorm() >= g_norm2 && alpha > 1e-3) {
            alpha *= 0.5;
            z1 = z + alpha * dz;
            evaluate(m, fr, z0, z1, u, dt, s, &e1);
            clean = false;
        }
        z = z1;
        e = e1;
        if (alpha * dz.cwiseAbs().maxCoeff() < 1e-9)
            return clean;
    }
    return false;
}

}  // namespace

// Backward Euler in the six velocities, solved by Newton's method: the slip
// curve saturates, so a single linearisation would overshoot the adhesion
// limit on a voltage step.  Beyond its peak mu(s) falls, so the implicit
// equations can have other roots far from the current state (a wheel at
// rest was thrown to -1.3 m/s in one step by 0.15 V); a backtracking line
// search on the residual keeps Newton on the root next to the state.
// Warm start: the iteration begins at the velocities plus the last step's
// change (1e-5..1e-4 from the root instead of 1e-3..1e-2: 2.0 iterations a
// step instead of 3.0).  Only a start that nearly solves the equations
// already is kept, and only an iteration that never needed the line search:
// otherwise the step is solved from the state itself, as without it, so the
// root is the one next to the state.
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
        s.last_dz.setZero();
        return;
    }
    const StepFrame fr = step_frame(m, s, dt);
    // Each evaluation leaves its slips and forces in s and its Jacobian's
    // parts in e: the last one is at the solution.
    constexpr double kWarmResidual = 1e-3;  // m/s: a tenth of a cold start's
    Eval e;
    Vec6 z = z0 + s.last_dz;
    bool warm = false;
    if (!s.last_dz.isZero(0)) {
        evaluate(m, fr, z0, z, u, dt, s, &e);
        warm = e.g.cwiseAbs().maxCoeff() < kWarmResidual && newton(m, fr, z0, u, dt, s, z, e);
    }
    if (!warm) {
        z = z0;
        evaluate(m, fr, z0, z, u, dt, s, &e);
        newton(m, fr, z0, u, dt, s, z, e);
    }
    s.last_dz = z - z0;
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
    s.last_dz.setZero();
}

}  // namespace sim
