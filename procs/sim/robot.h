/* Rigid-body model of one LUKAS robot, §3.4.3 (eq. 3.29-3.35, 3.40).
 *
 * The state is the centre of gravity S (field frame), the heading phi of the
 * robot's +x axis, their rates, and the three rim speeds v_r = r omega.
 * Internally everything is in the robot frame (+x forward, +y left): wheel 1
 * sits at (0, -a), wheel 2 at (0, +a), both driving along +x; wheel 3 sits at
 * (-b, 0) and drives along -y.  That is the thesis frame of Abb. 3.15 rotated
 * once (lib/xb_kinematics.h converts), so C, C~ and eq. 3.32 keep their form.
 *
 * step_dynamic(): wheel voltages in, one fixed step of the full model: the
 * drive trains (eq. 3.29), slip per wheel (eq. 3.30), mu(s) times the wheel
 * load (eq. 3.31) with the load transfer of eq. 3.32 solved as eq. 3.35, and
 * the body equations (eq. 3.34 about S).  The step is linearly implicit in the
 * six velocities, so the stiff slip curve stays stable at 1 kHz.
 * step_kinematic(): the no-slip, ideal-motor limit: the rim speeds are imposed
 * and the body moves with x_dot = C r omega (eq. 3.9). */
#ifndef SIM_ROBOT_H
#define SIM_ROBOT_H
#include <Eigen/Dense>
#include <limits>

#include "adhesion.h"
#include "drivetrain.h"
extern "C" {
#include "xb_params.h"
}

namespace sim {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat23 = Eigen::Matrix<double, 2, 3>;

struct RobotModel {
    xb_robot_params_t p;
    WheelCoeffs wheel[3];
    Adhesion adhesion;
    Mat23 pos;         // wheel contact points, robot frame, from the wheel-axes crossing
    Mat23 dir;         // unit drive directions
    Vec2 cog;          // centre of gravity, robot frame
    Mat3 F;            // load transfer f_Z = F f_r + G (eq. 3.32)
    Vec3 G;
    Vec3 arm;          // torque about S per unit rim force: (p_i - S) x d_i
    double v_coulomb;  // m/s, smoothing of sgn() in the Coulomb term
    double roller_damping;  // N per m/s across each wheel (omni-roller losses)
    // step_dynamic()'s constants for one step length, in the robot frame
    // (they do not depend on the heading), computed on the first step of
    // that length (a model is not changed after make_robot_model()):
    // B^-1 with B = diag(M, M, inertia) + dt roller damping, Jb B^-1 and
    // Jb B^-1 Jb^T (Jb: the body's ground-speed Jacobian); the masses of
    // the six velocities (K_J per wheel, M, M, inertia).
    struct NewtonConstants {
        double dt = std::numeric_limits<double>::quiet_NaN();
        Mat3 Binv, K, H;
        Eigen::Matrix<double, 6, 1> mass, inv_mass;
    };
    mutable NewtonConstants newton;
};

// Chosen values that xb_robot_params_t does not carry are arguments here.
RobotModel make_robot_model(const xb_robot_params_t &p, double wheel_mass = 0.03,
                            double roller_damping = 0.3);

struct RobotState {
    Vec2 cog_pos = Vec2::Zero();  // field frame, m
    double phi = 0;               // rad
    Vec2 cog_vel = Vec2::Zero();  // field frame, m/s
    double omega = 0;             // rad/s
    Vec3 v_r = Vec3::Zero();      // rim speeds, m/s
    Vec3 wheel_angle = Vec3::Zero();  // rad, integrated wheel rotation
    // Results of the last step, for SIM_TRUTH and tests.
    Vec3 slip = Vec3::Zero(), f_r = Vec3::Zero(), f_z = Vec3::Zero(), voltage = Vec3::Zero();
    // The last dynamic step's change of (v_r, V_x, V_y, omega): the next
    // step's Newton iteration starts from the velocities plus this.
    Eigen::Matrix<double, 6, 1> last_dz = Eigen::Matrix<double, 6, 1>::Zero();
    // robot_rotation()'s cache: rot(phi) for the phi it was computed at.
    mutable double rot_phi = std::numeric_limits<double>::quiet_NaN();
    mutable Eigen::Matrix2d rot = Eigen::Matrix2d::Identity();
};

// Rotation of the heading, robot frame -> field frame; the sine and cosine
// are computed once per value of s.phi (contacts ask many times a step).
const Eigen::Matrix2d &robot_rotation(const RobotState &s);

// Pose of the wheel-axes crossing (the jersey centre): x, y, phi.
Vec3 robot_pose(const RobotModel &m, const RobotState &s);
// Velocity of the wheel-axes crossing in the field frame, and omega.
Vec3 robot_velocity(const RobotModel &m, const RobotState &s);
// Places the robot at rest at the given pose.
void robot_place(const RobotModel &m, RobotState &s, double x, double y, double phi);
// Ground speed of each wheel along its drive direction (v_b of eq. 3.30).
Vec3 ground_speeds(const RobotModel &m, const RobotState &s);
// Wheel loads and rim forces for given mu per wheel (eq. 3.35, loads >= 0).
void wheel_forces(const RobotModel &m, const Vec3 &mu, Vec3 *f_r, Vec3 *f_z);

void step_dynamic(const RobotModel &m, RobotState &s, const Vec3 &u, double dt);
void step_kinematic(const RobotModel &m, RobotState &s, const Vec3 &wheel_omega, double dt);

}  // namespace sim
#endif
