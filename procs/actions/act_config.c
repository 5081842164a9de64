#include "act_config.h"

#include <libconfig.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

void act_config_defaults(act_config_t *c)
{
    memset(c, 0, sizeof *c);
    c->planner = ACT_PLANNER_BANGBANG;
    c->plan = (act_planner_params_t){.vmax = 2.0, .amax = 3.0, .wmax = 6.0, .alpha_max = 15.0, .lookahead = 0.02,
                                     .horizon = 3.0, .random_samples = 12, .emergency = 1.6};
    c->cat = (act_catalogue_params_t){.reach = 1.0, .speed = 1.2, .margin = 0.08, .replan_dist = 0.1};
    c->margin = 0.04;
    c->cmd_trust = 0.5;
    c->ref_reset = 0.05;
    c->pos_gain = 3.0;
    c->angle_gain = 4.0;
    c->turn_latency = 0.03;
    c->final_dist = 0;
    c->final_speed = 0.5;
    c->mate_margin = 0.05;
    c->opponent_decel = 2.0;
    c->opponent_react = 0.5;
    c->opponent_accel = 3.0;
    c->opponent_speed_margin = 0.06;
    c->opponent_grow = 0.1;
    c->opponent_grow_max = 0.06;
    c->ball_margin = 0.06;
    c->ball_far_margin = 0.6;
    c->boundary_margin = 0.02;
    c->field_margin = 0.3;
    c->defence_margin = 0.05;
    c->pos_tolerance = 0.02;
    c->angle_tolerance = 0.0349;
    c->stop_speed = 1.5;
    c->kick_speed_max = 0;
    c->ball_roll_decel = 0.34;
    c->ball_slide_decel = 3.4;
    c->pass_speed = 1.0;
    c->dribble_speed = 1.0;
    c->dribble_accel = 1.5;
    c->dribble_omega = 2.0;
    c->shot_approach = 0.5;
    c->shot_approach_max = 1.2;
    c->kicker_front = 0.07;
    c->shot_element = true;
    c->pose_fix = true;
    c->paths_every = 5;
    c->max_path_points = 2000;
    c->path_lateral_gain = 5.0;
    c->path_lat_accel = 1.5;
    snprintf(c->robot_config, sizeof c->robot_config, "robot-lukas.cfg");
    snprintf(c->field_config, sizeof c->field_config, "field-ssl2008.cfg");
}

typedef struct {
    const char *name;
    int type; /* 0 double, 1 int, 2 bool, 3 string */
    void *at;
    size_t len;
} entry_t;

static int store(const entry_t *e, const config_setting_t *s, const char *path, char *err, size_t errlen)
{
    const int t = config_setting_type(s);
    const bool num = t == CONFIG_TYPE_FLOAT || t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64;
    if ((e->type == 0 && !num) || (e->type == 1 && t != CONFIG_TYPE_INT && t != CONFIG_TYPE_INT64) ||
        (e->type == 2 && t != CONFIG_TYPE_BOOL) || (e->type == 3 && t != CONFIG_TYPE_STRING)) {
        snprintf(err, errlen, "%s:%d: setting '%s' has the wrong type", path, config_setting_source_line(s), e->name);
        return -1;
    }
    if (e->type == 0)
        *(double *)e->at = t == CONFIG_TYPE_FLOAT ? config_setting_get_float(s) : (double)config_setting_get_int64(s);
    else if (e->type == 1)
        *(int *)e->at = config_setting_get_int(s);
    else if (e->type == 2)
        *(bool *)e->at = config_setting_get_bool(s);
    else
        snprintf((char *)e->at, e->len, "%s", config_setting_get_string(s));
    return 0;
}

/* Resolves name beside the file at `beside`, else in the config directory. */
static void resolve(char *out, size_t len, const char *beside, const char *name)
{
    if (name[0] == '/')
        return;
    char buf[512];
    const char *slash = beside ? strrchr(beside, '/') : NULL;
    if (slash) {
        snprintf(buf, sizeof buf, "%.*s/%s", (int)(slash - beside), beside, name);
        if (access(buf, R_OK) == 0) {
            snprintf(out, len, "%s", buf);
            return;
        }
    }
    snprintf(buf, sizeof buf, "%s/%s", xb_config_dir(), name);
    snprintf(out, len, "%s", buf);
}

static int check_values(const act_config_t *c, const char *path, char *err, size_t errlen)
{
    const act_planner_params_t *p = &c->plan;
    if (!(p->vmax > 0 && p->amax > 0 && p->wmax > 0 && p->alpha_max > 0 && p->lookahead >= 0 && p->horizon > 0.2 &&
          p->random_samples >= 0 && p->random_samples <= 200 && p->emergency >= 1 && c->margin >= 0 && c->opponent_decel > 0 &&
          c->cat.reach > 0.1 && c->cat.speed > 0 && c->paths_every > 0 && c->max_path_points >= 2 &&
          c->max_path_points <= 100000 && c->kick_speed_max >= 0 && c->ball_roll_decel > 0 &&
          c->dribble_speed > 0 && c->dribble_accel > 0 && c->shot_approach > 0 &&
          c->shot_approach_max >= c->shot_approach)) {
        snprintf(err, errlen, "%s: a setting is out of range (speeds, accelerations and counts must be > 0)",
                 path ? path : "actions defaults");
        return -1;
    }
    return 0;
}

int act_config_load(const char *path, act_config_t *c, char *err, size_t errlen)
{
    act_config_defaults(c);
    char planner[32] = "bangbang";
    if (path) {
        const entry_t tab[] = {
            {"planner", 3, planner, sizeof planner},
            {"robot_config", 3, c->robot_config, sizeof c->robot_config},
            {"field_config", 3, c->field_config, sizeof c->field_config},
            {"speed", 0, &c->plan.vmax, 0}, {"accel", 0, &c->plan.amax, 0},
            {"omega", 0, &c->plan.wmax, 0}, {"alpha", 0, &c->plan.alpha_max, 0},
            {"lookahead", 0, &c->plan.lookahead, 0}, {"horizon", 0, &c->plan.horizon, 0},
            {"random_samples", 1, &c->plan.random_samples, 0}, {"emergency", 0, &c->plan.emergency, 0},
            {"catalogue_reach", 0, &c->cat.reach, 0}, {"catalogue_speed", 0, &c->cat.speed, 0},
            {"catalogue_margin", 0, &c->cat.margin, 0}, {"catalogue_replan", 0, &c->cat.replan_dist, 0},
            {"margin", 0, &c->margin, 0}, {"cmd_trust", 0, &c->cmd_trust, 0},
            {"ref_reset", 0, &c->ref_reset, 0}, {"pos_gain", 0, &c->pos_gain, 0}, {"angle_gain", 0, &c->angle_gain, 0},
            {"final_dist", 0, &c->final_dist, 0}, {"final_speed", 0, &c->final_speed, 0},
            {"turn_latency", 0, &c->turn_latency, 0}, {"mate_margin", 0, &c->mate_margin, 0},
            {"opponent_decel", 0, &c->opponent_decel, 0},
            {"opponent_react", 0, &c->opponent_react, 0}, {"opponent_accel", 0, &c->opponent_accel, 0},
            {"opponent_speed_margin", 0, &c->opponent_speed_margin, 0}, {"opponent_grow", 0, &c->opponent_grow, 0},
            {"opponent_grow_max", 0, &c->opponent_grow_max, 0},
            {"ball_margin", 0, &c->ball_margin, 0}, {"ball_far_margin", 0, &c->ball_far_margin, 0},
            {"boundary_margin", 0, &c->boundary_margin, 0}, {"field_margin", 0, &c->field_margin, 0},
            {"defence_margin", 0, &c->defence_margin, 0},
            {"pos_tolerance", 0, &c->pos_tolerance, 0}, {"angle_tolerance", 0, &c->angle_tolerance, 0},
            {"stop_speed", 0, &c->stop_speed, 0}, {"kick_speed_max", 0, &c->kick_speed_max, 0},
            {"ball_roll_decel", 0, &c->ball_roll_decel, 0}, {"ball_slide_decel", 0, &c->ball_slide_decel, 0},
            {"pass_speed", 0, &c->pass_speed, 0}, {"dribble_speed", 0, &c->dribble_speed, 0},
            {"dribble_accel", 0, &c->dribble_accel, 0}, {"dribble_omega", 0, &c->dribble_omega, 0}, {"shot_approach", 0, &c->shot_approach, 0}, {"shot_approach_max", 0, &c->shot_approach_max, 0},
            {"kicker_front", 0, &c->kicker_front, 0},
            {"shot_element", 2, &c->shot_element, 0}, {"pose_fix", 2, &c->pose_fix, 0}, {"paths_every", 1, &c->paths_every, 0},
            {"max_path_points", 1, &c->max_path_points, 0}, {"path_lateral_gain", 0, &c->path_lateral_gain, 0},
            {"path_lat_accel", 0, &c->path_lat_accel, 0},
        };
        config_t lc;
        config_init(&lc);
        if (config_read_file(&lc, path) != CONFIG_TRUE) {
            if (config_error_type(&lc) == CONFIG_ERR_FILE_IO)
                snprintf(err, errlen, "%s: cannot read file", path);
            else
                snprintf(err, errlen, "%s:%d: %s", path, config_error_line(&lc), config_error_text(&lc));
            config_destroy(&lc);
            return -1;
        }
        const config_setting_t *g = config_lookup(&lc, "actions");
        int rc = 0;
        if (!g || !config_setting_is_group(g)) {
            snprintf(err, errlen, "%s: no group 'actions'", path);
            rc = -1;
        }
        for (int i = 0; rc == 0 && i < config_setting_length(g); i++) {
            const config_setting_t *s = config_setting_get_elem(g, i);
            const char *name = config_setting_name(s);
            size_t k = 0;
            while (k < sizeof tab / sizeof *tab && strcmp(tab[k].name, name))
                k++;
            if (k == sizeof tab / sizeof *tab) {
                snprintf(err, errlen, "%s:%d: unknown setting 'actions.%s'", path, config_setting_source_line(s), name);
                rc = -1;
            } else {
                rc = store(&tab[k], s, path, err, errlen);
            }
        }
        config_destroy(&lc);
        if (rc)
            return -1;
        if (strcmp(planner, "bangbang") == 0)
            c->planner = ACT_PLANNER_BANGBANG;
        else if (strcmp(planner, "catalogue") == 0)
            c->planner = ACT_PLANNER_CATALOGUE;
        else {
            snprintf(err, errlen, "%s: planner '%s' is neither \"bangbang\" nor \"catalogue\"", path, planner);
            return -1;
        }
    }
    if (check_values(c, path, err, errlen))
        return -1;
    char rp[512], fp[512];
    snprintf(rp, sizeof rp, "%s", c->robot_config);
    snprintf(fp, sizeof fp, "%s", c->field_config);
    resolve(rp, sizeof rp, path, c->robot_config);
    resolve(fp, sizeof fp, path, c->field_config);
    snprintf(c->robot_config, sizeof c->robot_config, "%s", rp);
    snprintf(c->field_config, sizeof c->field_config, "%s", fp);
    xb_camera_params_t cam;
    if (xb_load_robot_params(c->robot_config, &c->robot, err, errlen) ||
        xb_load_field_params(c->field_config, &c->field, &cam, err, errlen))
        return -1;
    if (c->kick_speed_max <= 0)
        c->kick_speed_max = c->robot.kicker.ball_speed;
    if (c->plan.vmax > c->robot.control.max_speed)
        c->plan.vmax = c->robot.control.max_speed;
    return 0;
}
