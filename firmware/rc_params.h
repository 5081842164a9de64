/* RoboCon controller parameters: the robot model of §3.4 and the controller
 * gains, initialised from the generated xb_robot_defaults.h (config/robot-lukas.cfg)
 * and partly settable over the radio (XB_CMD_PARAM).  Derived motor
 * coefficients follow eq. 3.20/3.29: f_r = K_U u - K_Omega v_r - K_J dv_r/dt - f_C. */
#ifndef RC_PARAMS_H
#define RC_PARAMS_H
#include <stdbool.h>
#include <stdint.h>

typedef struct {
    /* body and wheels (thesis frame, §3.3.1) */
    float mass, inertia;      /* kg, kg m^2 */
    float wheel_r, a, b;      /* m */
    float cog_x, cog_y, cog_z; /* m, centre of gravity S(s_X, s_Y, s_Z) */
    /* drive train, identical motors (eq. 3.20) */
    float k_u;                /* N per V */
    float k_omega;            /* N per m/s of rim speed */
    float k_j;                /* kg, rotor and gear inertia seen at the rim */
    float f_coulomb;          /* N at the rim */
    float rad_per_count;      /* wheel angle per encoder count */
    float battery_nominal;    /* V, used while the measured battery reads implausibly low */
    /* control */
    float dt;                 /* s, control cycle (1.6 ms) */
    float speed_tau;          /* s, low-pass of the measured wheel speeds */
    uint32_t cycle_us, generator_us;
    float wheel_kp, wheel_ki; /* V per rad/s, V per rad */
    float position_kp;        /* 1/s */
    float local_gain;         /* m^0.5/s */
    float max_speed, max_accel; /* m/s, m/s^2 */
    float max_omega, max_alpha; /* rad/s, rad/s^2 */
    float body_kp, body_ki;   /* 1/s, 1/s^2: body velocity PI of the dynamics controller */
    float mu;                 /* adhesion limit used by the dynamics controller */
    float mu_peak;            /* peak of mu(s) (Abb. 3.20), for the slip the forces imply */
    float slip_peak;          /* slip of the mu(s) maximum */
    uint32_t watchdog_ms;     /* 0 disables */
    /* kicker (§3.2.2) */
    float kicker_voltage;     /* V, charge target */
    float kick_speed_lo, kick_speed_hi; /* m/s at 25 V and at 160 V, full pulse */
    float kick_pulse_max_ms;
} rc_params_t;

void rc_params_default(rc_params_t *p);
/* Applies an XB_PARAM_* value; false if id or value is not acceptable. */
bool rc_params_set(rc_params_t *p, uint8_t id, float value);
#endif
