#include "rc_params.h"

#include <math.h>

#include "xb_protocol.h"
#include "xb_robot_defaults.h"

#define RC_TWO_PI 6.28318531f

void rc_params_default(rc_params_t *p)
{
    const float gear = XB_ROBOT_MOTOR_GEAR_RATIO, r = XB_ROBOT_WHEEL_RADIUS;
    const float km = XB_ROBOT_MOTOR_TORQUE_CONSTANT, ra = XB_ROBOT_MOTOR_RESISTANCE;
    p->mass = XB_ROBOT_MASS;
    p->inertia = XB_ROBOT_INERTIA;
    p->wheel_r = r;
    p->a = XB_ROBOT_WHEEL_A;
    p->b = XB_ROBOT_WHEEL_B;
    p->cog_x = XB_ROBOT_COG_X;
    p->cog_y = XB_ROBOT_COG_Y;
    p->cog_z = XB_ROBOT_COG_HEIGHT;
    /* Substituted coefficients of eq. 3.20 (k_e = k_m in SI units). */
    p->k_u = km * gear / (ra * r);
    p->k_omega = gear * gear / (r * r) * (km * km / ra + XB_ROBOT_MOTOR_VISCOUS);
    p->k_j = XB_ROBOT_MOTOR_ROTOR_INERTIA * gear * gear / (r * r);
    p->f_coulomb = XB_ROBOT_MOTOR_COULOMB / r;
    p->rad_per_count = RC_TWO_PI / ((float)XB_ROBOT_ENCODER_CPR * gear);
    p->battery_nominal = XB_ROBOT_BATTERY_VOLTAGE;
    p->dt = XB_ROBOT_LOOP_PERIOD;
    p->speed_tau = 0.004f; /* chosen: 2.5 control cycles */
    p->cycle_us = (uint32_t)lroundf(XB_ROBOT_LOOP_PERIOD * 1e6f);
    p->generator_us = (uint32_t)lroundf(XB_ROBOT_GENERATOR_PERIOD * 1e6f);
    p->wheel_kp = XB_ROBOT_WHEEL_KP;
    p->wheel_ki = XB_ROBOT_WHEEL_KI;
    p->position_kp = XB_ROBOT_POSITION_KP;
    p->local_gain = XB_ROBOT_LOCAL_GAIN;
    p->max_speed = XB_ROBOT_MAX_SPEED;
    p->max_accel = XB_ROBOT_MAX_ACCEL;
    /* Rotation limits: chosen so the rim of the body disc moves no faster
     * (and accelerates no harder) than the translation limits allow. */
    p->max_omega = XB_ROBOT_MAX_SPEED / XB_ROBOT_RADIUS;
    p->max_alpha = XB_ROBOT_MAX_ACCEL / XB_ROBOT_RADIUS;
    /* Body velocity PI (chosen): 20 ms time constant, integral for model error. */
    p->body_kp = 50.0f;
    p->body_ki = 400.0f;
    /* Chosen: the dynamics controller keeps 10 % below the peak of mu(s).
     * Near the peak the slip grows without bound for a little more force,
     * so the slip the estimator expects from the forces is ill-determined
     * there; at the peak one frontal wheel ran away during a 4 m/s^2 start
     * and the robot turned by 2.3 degrees. */
    p->mu = 0.9f * XB_ROBOT_MU_MAX;
    p->mu_peak = XB_ROBOT_MU_MAX;
    p->slip_peak = XB_ROBOT_SLIP_AT_MAX;
    p->watchdog_ms = XB_ROBOT_WATCHDOG_MS;
    p->kicker_voltage = XB_ROBOT_KICKER_VOLTAGE;
    p->kick_speed_lo = XB_ROBOT_KICKER_BALL_SPEED;
    p->kick_speed_hi = XB_ROBOT_KICKER_BALL_SPEED_MAX;
    p->kick_pulse_max_ms = 10.0f; /* chosen: full solenoid pulse */
}

bool rc_params_set(rc_params_t *p, uint8_t id, float v)
{
    if (!isfinite(v) || v < 0.0f)
        return false;
    switch (id) {
    case XB_PARAM_WHEEL_KP: p->wheel_kp = v; return true;
    case XB_PARAM_WHEEL_KI: p->wheel_ki = v; return true;
    case XB_PARAM_POSITION_KP: p->position_kp = v; return true;
    case XB_PARAM_LOCAL_GAIN: p->local_gain = v; return true;
    case XB_PARAM_MAX_SPEED:
        if (v <= 0.0f)
            return false;
        p->max_speed = v;
        return true;
    case XB_PARAM_MAX_ACCEL:
        if (v <= 0.0f)
            return false;
        p->max_accel = v;
        return true;
    case XB_PARAM_WATCHDOG_MS:
        if (v > 60000.0f)
            return false;
        p->watchdog_ms = (uint32_t)v;
        return true;
    case XB_PARAM_MU:
        if (v > 2.0f)
            return false;
        p->mu = v;
        return true;
    default: return false;
    }
}
