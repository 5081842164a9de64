/* Robot, field and camera parameters, loaded from libconfig files
 * (config/robot-lukas.cfg, config/field-*.cfg).  Host only; the firmware
 * gets the same numbers compiled in through build/gen/xb_robot_defaults.h. */
#ifndef XB_PARAMS_H
#define XB_PARAMS_H
#include <stddef.h>

typedef struct {
    double resistance, torque_constant, gear_ratio, rotor_inertia, viscous, coulomb;
    int encoder_cpr;
} xb_motor_params_t;

typedef struct {
    double mass, inertia, radius, height;
    double wheel_radius, wheel_a, wheel_b;
    double cog_height, cog_x, cog_y;
    double battery_voltage;
    xb_motor_params_t motor;
    struct { double mu_max, slip_at_max, mu_slide; } adhesion;
    struct { double voltage, ball_speed, ball_speed_max, recharge_time; } kicker;
    struct {
        double loop_period, generator_period;
        int watchdog_ms;
        double max_speed, max_accel, wheel_kp, wheel_ki, position_kp, local_gain;
    } control;
} xb_robot_params_t;

typedef struct {
    char name[32];
    double length, width, boundary, line_width;
    double goal_width, goal_depth, center_circle_radius, defense_radius, defense_stretch;
    double ball_radius, ball_mass;
    /* Defence-area shape: 0 = rounded (SSL 2008: points within defense_radius of the
     * goal-line stretch), 1 = rectangle (defense_radius deep, defense_stretch wide).
     * Optional setting field.defense_shape = "rounded" | "rectangle", default rounded. */
    int defense_rect;
} xb_field_params_t;

typedef struct {
    int width, height;
    double fps, shutter, height_above_field;
} xb_camera_params_t;

/* Each returns 0, or -1 with a one-line reason (naming the file and the
 * setting) in err.  Every setting is required: a typo never silently falls
 * back to a default. */
int xb_load_robot_params(const char *path, xb_robot_params_t *out, char *err, size_t errlen);
int xb_load_field_params(const char *path, xb_field_params_t *field, xb_camera_params_t *camera,
                         char *err, size_t errlen);

/* Where the shipped config files are: $XB_CONFIG_DIR, else the source tree's config/. */
const char *xb_config_dir(void);
#endif
