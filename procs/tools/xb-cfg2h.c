/* xb-cfg2h: writes the robot parameters of a config file as a C header, so
 * the firmware (which has no file system) compiles in the very numbers the
 * host processes load.  Usage: xb-cfg2h ROBOT.cfg > xb_robot_defaults.h */
#include <stdio.h>
#include <string.h>

#include "xb_params.h"

static void def(const char *name, double v) { printf("#define XB_ROBOT_%s %#.9gf\n", name, v); /* "#": always a point, so "2" becomes "2.00000000f", not the invalid "2f" */ }

int main(int argc, char **argv)
{
    if (argc != 2 || !strcmp(argv[1], "--help")) {
        fprintf(argc == 2 ? stdout : stderr, "usage: xb-cfg2h ROBOT.cfg > header.h\n");
        return argc == 2 ? 0 : 2;
    }
    xb_robot_params_t p;
    char err[256];
    if (xb_load_robot_params(argv[1], &p, err, sizeof err)) {
        fprintf(stderr, "xb-cfg2h: %s\n", err);
        return 1;
    }
    printf("/* Generated from %s by xb-cfg2h. Do not edit. */\n#ifndef XB_ROBOT_DEFAULTS_H\n"
           "#define XB_ROBOT_DEFAULTS_H\n", argv[1]);
    def("MASS", p.mass);
    def("INERTIA", p.inertia);
    def("RADIUS", p.radius);
    def("WHEEL_RADIUS", p.wheel_radius);
    def("WHEEL_A", p.wheel_a);
    def("WHEEL_B", p.wheel_b);
    def("COG_HEIGHT", p.cog_height);
    def("COG_X", p.cog_x);
    def("COG_Y", p.cog_y);
    def("BATTERY_VOLTAGE", p.battery_voltage);
    def("MOTOR_RESISTANCE", p.motor.resistance);
    def("MOTOR_TORQUE_CONSTANT", p.motor.torque_constant);
    def("MOTOR_GEAR_RATIO", p.motor.gear_ratio);
    def("MOTOR_ROTOR_INERTIA", p.motor.rotor_inertia);
    def("MOTOR_VISCOUS", p.motor.viscous);
    def("MOTOR_COULOMB", p.motor.coulomb);
    printf("#define XB_ROBOT_ENCODER_CPR %d\n", p.motor.encoder_cpr);
    def("MU_MAX", p.adhesion.mu_max);
    def("SLIP_AT_MAX", p.adhesion.slip_at_max);
    def("MU_SLIDE", p.adhesion.mu_slide);
    def("KICKER_VOLTAGE", p.kicker.voltage);
    def("KICKER_BALL_SPEED", p.kicker.ball_speed);
    def("KICKER_BALL_SPEED_MAX", p.kicker.ball_speed_max);
    def("KICKER_RECHARGE_TIME", p.kicker.recharge_time);
    def("LOOP_PERIOD", p.control.loop_period);
    def("GENERATOR_PERIOD", p.control.generator_period);
    printf("#define XB_ROBOT_WATCHDOG_MS %d\n", p.control.watchdog_ms);
    def("MAX_SPEED", p.control.max_speed);
    def("MAX_ACCEL", p.control.max_accel);
    def("WHEEL_KP", p.control.wheel_kp);
    def("WHEEL_KI", p.control.wheel_ki);
    def("POSITION_KP", p.control.position_kp);
    def("LOCAL_GAIN", p.control.local_gain);
    printf("#endif\n");
    return 0;
}
