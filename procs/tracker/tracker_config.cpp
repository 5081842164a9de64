/* Defaults and the libconfig loader of the tracker parameters.  The loader
 * walks the file rather than looking settings up, so that an unknown name is
 * reported instead of ignored. */
#include "tracker_config.h"

#include <libconfig.h>

#include <cstring>
#include <vector>

namespace xbt {

Config tracker_config_defaults()
{
    Config c{};
    RobotConfig &r = c.robot;
    r.pos_sigma = 0.004;
    r.phi_sigma = 0.0175;
    r.accel_noise = 0.001;
    r.jerk_noise = 0.05;
    r.accel_corr = 2.0;
    r.max_speed = 3.0;
    r.max_accel = 5.0;
    r.maneuver_accel = 20.0;
    r.alpha_noise = 0.005;
    r.gate_chi2 = 25.0;
    r.gate_min = 0.05;
    r.maneuver_chi2 = 16.0;
    r.adapt_chi2 = 3.0;
    r.adapt_max = 100.0;
    r.spare_dist = 0.09;
    r.reinit_frames = 3;
    r.confirm_frames = 3;
    r.coast_after = 0.03;
    r.coast_limit = 0.3;
    r.drop_timeout = 5.0;
    r.new_drop_timeout = 0.1;
    r.cmd_tau = 0.1;
    r.cmd_timeout = 0.1;
    r.cmd_accel = 3.0;
    r.cmd_alpha = 30.0;
    r.accel_tau = 0.05;

    BallConfig &b = c.ball;
    b.pos_sigma = 0.002;
    b.accel_noise = 0.01;
    b.roll_decel = 0.34;
    b.slide_decel = 3.4;
    b.rest_speed = 0.05;
    b.gate_dist = 0.5;
    b.maneuver_chi2 = 16.0;
    b.kick_dv = 0.5;
    b.kick_radius = 0.15;
    b.kick_settle_frames = 10;
    b.touch_radius = 0.125;
    b.robot_radius = 0.09;
    b.hold_depth = 0.04;
    b.hold_width = 0.035;
    b.hold_speed = 0.15;
    b.hold_frames = 3;
    b.lost_timeout = 1.0;

    c.actuation_latency = 0.0;
    c.latency_bound = 0.05;
    c.max_lag = 0.1;
    c.max_jump = 1.0;
    c.cameras = 1;
    c.frame_tolerance = 0.005;
    c.paths_every = 5;
    c.path_spacing = 0.05;
    c.path_points = 100;
    return c;
}

namespace {

struct Entry {
    const char *group; // "" = top level
    const char *name;
    double *d;
    int *i;
};

std::vector<Entry> entries(Config *c)
{
    RobotConfig &r = c->robot;
    BallConfig &b = c->ball;
    return {
        {"robot", "pos_sigma", &r.pos_sigma, nullptr},
        {"robot", "phi_sigma", &r.phi_sigma, nullptr},
        {"robot", "accel_noise", &r.accel_noise, nullptr},
        {"robot", "jerk_noise", &r.jerk_noise, nullptr},
        {"robot", "accel_corr", &r.accel_corr, nullptr},
        {"robot", "max_speed", &r.max_speed, nullptr},
        {"robot", "max_accel", &r.max_accel, nullptr},
        {"robot", "maneuver_accel", &r.maneuver_accel, nullptr},
        {"robot", "alpha_noise", &r.alpha_noise, nullptr},
        {"robot", "gate_chi2", &r.gate_chi2, nullptr},
        {"robot", "gate_min", &r.gate_min, nullptr},
        {"robot", "maneuver_chi2", &r.maneuver_chi2, nullptr},
        {"robot", "adapt_chi2", &r.adapt_chi2, nullptr},
        {"robot", "adapt_max", &r.adapt_max, nullptr},
        {"robot", "spare_dist", &r.spare_dist, nullptr},
        {"robot", "reinit_frames", nullptr, &r.reinit_frames},
        {"robot", "confirm_frames", nullptr, &r.confirm_frames},
        {"robot", "coast_after", &r.coast_after, nullptr},
        {"robot", "coast_limit", &r.coast_limit, nullptr},
        {"robot", "drop_timeout", &r.drop_timeout, nullptr},
        {"robot", "new_drop_timeout", &r.new_drop_timeout, nullptr},
        {"robot", "cmd_tau", &r.cmd_tau, nullptr},
        {"robot", "cmd_timeout", &r.cmd_timeout, nullptr},
        {"robot", "cmd_accel", &r.cmd_accel, nullptr},
        {"robot", "cmd_alpha", &r.cmd_alpha, nullptr},
        {"robot", "accel_tau", &r.accel_tau, nullptr},
        {"ball", "pos_sigma", &b.pos_sigma, nullptr},
        {"ball", "accel_noise", &b.accel_noise, nullptr},
        {"ball", "roll_decel", &b.roll_decel, nullptr},
        {"ball", "slide_decel", &b.slide_decel, nullptr},
        {"ball", "rest_speed", &b.rest_speed, nullptr},
        {"ball", "gate_dist", &b.gate_dist, nullptr},
        {"ball", "maneuver_chi2", &b.maneuver_chi2, nullptr},
        {"ball", "kick_dv", &b.kick_dv, nullptr},
        {"ball", "kick_radius", &b.kick_radius, nullptr},
        {"ball", "kick_settle_frames", nullptr, &b.kick_settle_frames},
        {"ball", "touch_radius", &b.touch_radius, nullptr},
        {"ball", "robot_radius", &b.robot_radius, nullptr},
        {"ball", "hold_depth", &b.hold_depth, nullptr},
        {"ball", "hold_width", &b.hold_width, nullptr},
        {"ball", "hold_speed", &b.hold_speed, nullptr},
        {"ball", "hold_frames", nullptr, &b.hold_frames},
        {"ball", "lost_timeout", &b.lost_timeout, nullptr},
        {"", "actuation_latency", &c->actuation_latency, nullptr},
        {"", "max_lag", &c->max_lag, nullptr},
        {"", "max_jump", &c->max_jump, nullptr},
        {"", "latency_bound", &c->latency_bound, nullptr},
        {"", "cameras", nullptr, &c->cameras},
        {"", "frame_tolerance", &c->frame_tolerance, nullptr},
        {"", "paths_every", nullptr, &c->paths_every},
        {"", "path_spacing", &c->path_spacing, nullptr},
        {"", "path_points", nullptr, &c->path_points},
    };
}

std::string where(const char *path, const config_setting_t *s)
{
    return std::string(path) + ":" + std::to_string(config_setting_source_line(s));
}

/* Stores one scalar setting s of group into the table; false = unknown or mistyped. */
bool store(const char *path, const char *group, config_setting_t *s, std::vector<Entry> &tab,
           std::string *err)
{
    const char *name = config_setting_name(s);
    for (Entry &e : tab) {
        if (strcmp(e.group, group) != 0 || strcmp(e.name, name) != 0)
            continue;
        int type = config_setting_type(s);
        if (e.i && type == CONFIG_TYPE_INT) {
            *e.i = config_setting_get_int(s);
            return true;
        }
        if (e.d && (type == CONFIG_TYPE_FLOAT || type == CONFIG_TYPE_INT)) {
            *e.d = type == CONFIG_TYPE_FLOAT ? config_setting_get_float(s) : config_setting_get_int(s);
            return true;
        }
        *err = where(path, s) + ": setting '" + name + "' wants " + (e.i ? "an integer" : "a number");
        return false;
    }
    *err = where(path, s) + ": unknown setting '" + (*group ? std::string(group) + "." : "") + name + "'";
    return false;
}

bool check(const Config &c, std::string *err)
{
    if (c.cameras < 1 || c.paths_every < 1 || c.path_points < 2 || c.path_spacing <= 0 ||
        c.robot.pos_sigma <= 0 || c.robot.phi_sigma <= 0 || c.ball.pos_sigma <= 0 ||
        c.robot.cmd_tau <= 0 || c.robot.cmd_accel <= 0 || c.robot.cmd_alpha <= 0 || c.latency_bound < 0 || !(c.max_jump > c.max_lag) || c.robot.confirm_frames < 1 || c.robot.reinit_frames < 1) {
        *err = "cameras, paths_every, confirm_frames, reinit_frames must be >= 1, path_points >= 2, "
               "sigmas, path_spacing, cmd_tau, cmd_accel, cmd_alpha > 0, latency_bound >= 0, max_jump > max_lag";
        return false;
    }
    return true;
}

} // namespace

int tracker_config_load(const char *path, Config *cfg, std::string *err)
{
    config_t lc;
    config_init(&lc);
    if (!config_read_file(&lc, path)) {
        if (config_error_type(&lc) == CONFIG_ERR_FILE_IO)
            *err = std::string("cannot read config file ") + path;
        else
            *err = std::string(path) + ":" + std::to_string(config_error_line(&lc)) + ": " +
                   config_error_text(&lc);
        config_destroy(&lc);
        return -1;
    }
    std::vector<Entry> tab = entries(cfg);
    config_setting_t *root = config_root_setting(&lc);
    bool ok = true;
    for (int i = 0; ok && i < config_setting_length(root); i++) {
        config_setting_t *s = config_setting_get_elem(root, i);
        if (!config_setting_is_group(s)) {
            ok = store(path, "", s, tab, err);
            continue;
        }
        const char *group = config_setting_name(s);
        if (strcmp(group, "robot") != 0 && strcmp(group, "ball") != 0) {
            *err = where(path, s) + ": unknown group '" + group + "'";
            ok = false;
        }
        for (int j = 0; ok && j < config_setting_length(s); j++)
            ok = store(path, group, config_setting_get_elem(s, j), tab, err);
    }
    config_destroy(&lc);
    if (ok && !check(*cfg, err)) {
        *err = std::string(path) + ": " + *err;
        ok = false;
    }
    return ok ? 0 : -1;
}

} // namespace xbt
