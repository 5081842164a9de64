#include "xb_params.h"
#include "xb_config.h"

#include "xb_cfg.h"

#include <libconfig.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef XB_SOURCE_CONFIG_DIR
#define XB_SOURCE_CONFIG_DIR "config"
#endif

const char *xb_config_dir(void)
{
    const char *d = getenv("XB_CONFIG_DIR");
    return d && *d ? d : XB_SOURCE_CONFIG_DIR;
}

#define MAX_SETTINGS 64

/* Every setting read is recorded: whatever else the file holds is a typo
 * (xb_cfg_check_known), never a silently ignored value. */
typedef struct {
    const config_t *cfg;
    const char *path;
    char *err;
    size_t errlen;
    int failed;
    const char *read[MAX_SETTINGS + 1];
    int num_read;
} reader_t;

static void record(reader_t *r, const char *key)
{
    if (r->num_read < MAX_SETTINGS)
        r->read[r->num_read++] = key;
    r->read[r->num_read] = NULL;
}

/* After the last read: no setting the loader did not ask for. */
static void no_unknown(reader_t *r)
{
    if (!r->failed && xb_cfg_check_known(r->cfg, r->path, r->read, r->err, r->errlen))
        r->failed = 1;
}

/* Accepts integers where a float is expected: "mass = 2;" must not be an error. */
static double get_num(reader_t *r, const char *key)
{
    record(r, key);
    const config_setting_t *s = config_lookup(r->cfg, key);
    int t = s ? config_setting_type(s) : CONFIG_TYPE_NONE;
    if (t == CONFIG_TYPE_FLOAT)
        return config_setting_get_float(s);
    if (t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64)
        return (double)config_setting_get_int64(s);
    if (!r->failed)
        snprintf(r->err, r->errlen, "%s: missing or non-numeric setting '%s'", r->path, key);
    r->failed = 1;
    return 0.0;
}

int xb_config_read(config_t *cfg, const char *path, char *err, size_t errlen)
{
    config_init(cfg);
    if (config_read_file(cfg, path) == CONFIG_TRUE)
        return 0;
    if (config_error_type(cfg) == CONFIG_ERR_FILE_IO)
        snprintf(err, errlen, "%s: cannot read file", path);
    else
        snprintf(err, errlen, "%s:%d: %s", path, config_error_line(cfg), config_error_text(cfg));
    config_destroy(cfg);
    return -1;
}

int xb_load_robot_params(const char *path, xb_robot_params_t *p, char *err, size_t errlen)
{
    config_t cfg;
    if (xb_config_read(&cfg, path, err, errlen))
        return -1;
    reader_t r = {.cfg = &cfg, .path = path, .err = err, .errlen = errlen};
    memset(p, 0, sizeof *p);
    p->mass = get_num(&r, "robot.mass");
    p->inertia = get_num(&r, "robot.inertia");
    p->radius = get_num(&r, "robot.radius");
    p->height = get_num(&r, "robot.height");
    p->wheel_radius = get_num(&r, "robot.wheel_radius");
    p->wheel_a = get_num(&r, "robot.wheel_a");
    p->wheel_b = get_num(&r, "robot.wheel_b");
    p->cog_height = get_num(&r, "robot.cog_height");
    p->cog_x = get_num(&r, "robot.cog_x");
    p->cog_y = get_num(&r, "robot.cog_y");
    p->battery_voltage = get_num(&r, "robot.battery_voltage");
    p->motor.resistance = get_num(&r, "robot.motor.resistance");
    p->motor.torque_constant = get_num(&r, "robot.motor.torque_constant");
    p->motor.gear_ratio = get_num(&r, "robot.motor.gear_ratio");
    p->motor.rotor_inertia = get_num(&r, "robot.motor.rotor_inertia");
    p->motor.viscous = get_num(&r, "robot.motor.viscous");
    p->motor.coulomb = get_num(&r, "robot.motor.coulomb");
    p->motor.encoder_cpr = (int)get_num(&r, "robot.motor.encoder_cpr");
    p->adhesion.mu_max = get_num(&r, "robot.adhesion.mu_max");
    p->adhesion.slip_at_max = get_num(&r, "robot.adhesion.slip_at_max");
    p->adhesion.mu_slide = get_num(&r, "robot.adhesion.mu_slide");
    p->kicker.voltage = get_num(&r, "robot.kicker.voltage");
    p->kicker.ball_speed = get_num(&r, "robot.kicker.ball_speed");
    p->kicker.ball_speed_max = get_num(&r, "robot.kicker.ball_speed_max");
    p->kicker.recharge_time = get_num(&r, "robot.kicker.recharge_time");
    p->control.loop_period = get_num(&r, "robot.control.loop_period");
    p->control.generator_period = get_num(&r, "robot.control.generator_period");
    p->control.watchdog_ms = (int)get_num(&r, "robot.control.watchdog_ms");
    p->control.max_speed = get_num(&r, "robot.control.max_speed");
    p->control.max_accel = get_num(&r, "robot.control.max_accel");
    p->control.wheel_kp = get_num(&r, "robot.control.wheel_kp");
    p->control.wheel_ki = get_num(&r, "robot.control.wheel_ki");
    p->control.position_kp = get_num(&r, "robot.control.position_kp");
    p->control.local_gain = get_num(&r, "robot.control.local_gain");
    if (!r.failed && (p->wheel_a <= 0 || p->wheel_radius <= 0 || p->mass <= 0)) {
        snprintf(err, errlen, "%s: wheel_a, wheel_radius and mass must be positive", path);
        r.failed = 1;
    }
    no_unknown(&r);
    config_destroy(&cfg);
    return r.failed ? -1 : 0;
}

int xb_load_field_params(const char *path, xb_field_params_t *f, xb_camera_params_t *c, char *err,
                         size_t errlen)
{
    config_t cfg;
    if (xb_config_read(&cfg, path, err, errlen))
        return -1;
    reader_t r = {.cfg = &cfg, .path = path, .err = err, .errlen = errlen};
    memset(f, 0, sizeof *f);
    memset(c, 0, sizeof *c);
    const char *name = NULL;
    record(&r, "field.name");
    if (config_lookup_string(&cfg, "field.name", &name) == CONFIG_TRUE)
        snprintf(f->name, sizeof f->name, "%s", name);
    f->length = get_num(&r, "field.length");
    f->width = get_num(&r, "field.width");
    f->boundary = get_num(&r, "field.boundary");
    f->line_width = get_num(&r, "field.line_width");
    f->goal_width = get_num(&r, "field.goal_width");
    f->goal_depth = get_num(&r, "field.goal_depth");
    f->center_circle_radius = get_num(&r, "field.center_circle_radius");
    f->defense_radius = get_num(&r, "field.defense_radius");
    f->defense_stretch = get_num(&r, "field.defense_stretch");
    f->ball_radius = get_num(&r, "field.ball_radius");
    f->ball_mass = get_num(&r, "field.ball_mass");
    const char *shape = "rounded";
    record(&r, "field.defense_shape");
    config_lookup_string(&cfg, "field.defense_shape", &shape);
    f->defense_rect = !strcmp(shape, "rectangle");
    if (!f->defense_rect && strcmp(shape, "rounded") && !r.failed) {
        snprintf(err, errlen, "%s: field.defense_shape must be \"rounded\" or \"rectangle\"", path);
        r.failed = 1;
    }
    c->width = (int)get_num(&r, "camera.width");
    c->height = (int)get_num(&r, "camera.height");
    c->fps = get_num(&r, "camera.fps");
    c->shutter = get_num(&r, "camera.shutter");
    c->height_above_field = get_num(&r, "camera.height_above_field");
    no_unknown(&r);
    config_destroy(&cfg);
    return r.failed ? -1 : 0;
}
