#include "drivetrain.h"

#include <cmath>

namespace sim {

WheelCoeffs wheel_coeffs(const xb_motor_params_t &m, double r, double wheel_mass)
{
    const double u = m.gear_ratio, ke = m.torque_constant;
    const double J_g = m.rotor_inertia + 0.5 * wheel_mass * r * r / (u * u);  // eq. 3.19
    WheelCoeffs c;
    c.K_U = m.torque_constant * u / (m.resistance * r);
    c.K_J = J_g * u * u / (r * r);
    c.K_Omega = u * u / (r * r) * (m.torque_constant * ke / m.resistance + m.viscous);
    c.f_C = m.coulomb / r;  // config gives the Coulomb torque at the wheel
    return c;
}

double motor_force(const WheelCoeffs &c, double u, double v_r, double v_c, double *dF_dv)
{
    double sgn, dsgn = 0;
    if (v_r > v_c)
        sgn = 1;
    else if (v_r < -v_c)
        sgn = -1;
    else {
        sgn = v_r / v_c;
        dsgn = 1 / v_c;
    }
    if (dF_dv)
        *dF_dv = -c.K_Omega - c.f_C * dsgn;
    return c.K_U * u - c.K_Omega * v_r - c.f_C * sgn;
}

}  // namespace sim
