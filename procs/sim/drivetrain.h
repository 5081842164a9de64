/* Drive train of one wheel, §3.4.1 and §3.4.3 (eq. 3.16-3.21, 3.29).
 *
 * The armature inductance is neglected (eq. 3.18), so a wheel obeys
 *   K_J dv_r/dt = K_U u - K_Omega v_r - f_C sgn(v_r) - f_r
 * with v_r = r omega the rim speed and f_r the force the ground takes from
 * the rim.  The coefficients come from the motor parameters of
 * config/robot-*.cfg; each wheel has its own set (eq. 3.29). */
#ifndef SIM_DRIVETRAIN_H
#define SIM_DRIVETRAIN_H
extern "C" {
#include "xb_params.h"
}

namespace sim {

struct WheelCoeffs {
    double K_U;      // N per V
    double K_Omega;  // N per m/s of rim speed (back-EMF + viscous)
    double K_J;      // kg, rotating parts reduced to the rim
    double f_C;      // N, Coulomb friction at the rim
};

// Eq. 3.19-3.21; the back-EMF constant equals the torque constant in SI units.
// wheel_mass enters J_g as a solid cylinder of the wheel radius.
WheelCoeffs wheel_coeffs(const xb_motor_params_t &m, double wheel_radius, double wheel_mass);

// Rim force the motor produces at rim speed v_r (everything but inertia);
// the Coulomb term is smoothed over |v_r| < v_c so that a stopped wheel does
// not chatter.  dF_dv receives the derivative for the implicit integrator.
double motor_force(const WheelCoeffs &c, double u, double v_r, double v_c, double *dF_dv);

}  // namespace sim
#endif
