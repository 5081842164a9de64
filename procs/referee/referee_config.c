/* Referee settings: SSL rule values and simulation times, overridable from a
 * libconfig file (procs/referee/referee.cfg documents every key). */
#include "xb_config.h"
#include <stdio.h>
#include <string.h>

#include "referee.h"

void referee_config_default(referee_config_t *c, const xb_field_params_t *field)
{
    memset(c, 0, sizeof *c);
    c->field = *field;
    snprintf(c->team_name[0], sizeof c->team_name[0], "YELLOW");
    snprintf(c->team_name[1], sizeof c->team_name[1], "BLUE");
    c->keeper[0] = c->keeper[1] = 0;
    c->max_bots = 11;
    c->blue_on_positive = true;
    c->first_kickoff = 0;
    c->half_s = 300;
    c->break_s = 10;
    c->start_delay_s = 1;
    c->ball_speed_max = 6.5;
    c->crash_speed = 1.5;
    c->crash_fault_diff = 0.3;
    c->robot_radius = 0.09;
    c->stop_distance = 0.5;
    c->stop_speed = 1.5;
    c->halt_speed = 0.2;
    c->stop_grace_s = 2;
    c->stop_persist_s = 0.1;
    c->stop_min_s = 2;
    c->stop_max_s = 10;
    c->prepare_min_s = 1;
    c->prepare_max_s = 5;
    c->restart_time_s = 10;
    c->no_progress_s = 10;
    c->placement_time_s = 30;
    c->placement_tol = 0.15;
    c->placement_by_team = false;
    c->line_margin = 0.2;
    c->area_margin = 0.3;
    c->goal_kick_distance = 0.5;
    c->penalty_distance = field->defense_radius + 0.25;
    c->contacts_from_objects = true;
}

typedef struct {
    const char *key;
    double *value;
    double min, max;
} num_key_t;

int referee_config_load(referee_config_t *c, const char *path, char *err, size_t errlen)
{
    config_t cfg;
    if (xb_config_read(&cfg, path, err, errlen))
        return -1;
    num_key_t keys[] = {
        {"half", &c->half_s, 1, 7200}, {"break", &c->break_s, 0, 3600}, {"start_delay", &c->start_delay_s, 0, 600},
        {"ball_speed_max", &c->ball_speed_max, 0.5, 50}, {"crash_speed", &c->crash_speed, 0, 20},
        {"crash_fault_diff", &c->crash_fault_diff, 0, 20}, {"robot_radius", &c->robot_radius, 0.01, 1},
        {"stop_distance", &c->stop_distance, 0, 5}, {"stop_speed", &c->stop_speed, 0, 20},
        {"halt_speed", &c->halt_speed, 0, 20}, {"stop_grace", &c->stop_grace_s, 0, 60},
        {"stop_persist", &c->stop_persist_s, 0, 10},
        {"stop_min", &c->stop_min_s, 0, 60}, {"stop_max", &c->stop_max_s, 0, 600},
        {"prepare_min", &c->prepare_min_s, 0, 60}, {"prepare_max", &c->prepare_max_s, 0, 600},
        {"restart_time", &c->restart_time_s, 0.1, 600}, {"no_progress", &c->no_progress_s, 0.1, 600},
        {"placement_time", &c->placement_time_s, 0.1, 600}, {"placement_tolerance", &c->placement_tol, 0.01, 2},
        {"line_margin", &c->line_margin, 0, 2}, {"area_margin", &c->area_margin, 0, 3},
        {"goal_kick_distance", &c->goal_kick_distance, 0, 5}, {"penalty_distance", &c->penalty_distance, 0, 10},
    };
    int rc = 0;
    char key[96];
    for (size_t i = 0; i < sizeof keys / sizeof keys[0] && !rc; i++) {
        snprintf(key, sizeof key, "referee.%s", keys[i].key);
        const config_setting_t *s = config_lookup(&cfg, key);
        if (!s)
            continue;
        int t = config_setting_type(s);
        double v = t == CONFIG_TYPE_FLOAT ? config_setting_get_float(s)
                   : (t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64) ? (double)config_setting_get_int64(s)
                                                                      : -1e300;
        if (!(v >= keys[i].min && v <= keys[i].max)) {
            snprintf(err, errlen, "%s: %s must be a number in [%g, %g]", path, key, keys[i].min, keys[i].max);
            rc = -1;
        } else {
            *keys[i].value = v;
        }
    }
    int b;
    if (!rc && config_lookup_bool(&cfg, "referee.placement_by_team", &b) == CONFIG_TRUE)
        c->placement_by_team = b;
    if (!rc && config_lookup_bool(&cfg, "referee.contacts_from_objects", &b) == CONFIG_TRUE)
        c->contacts_from_objects = b;
    config_destroy(&cfg);
    return rc;
}
