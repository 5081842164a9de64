#include "radio_config.h"

#include <libconfig.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "xb_cfg.h"
#include "xb_params.h"

static const char *const team_names[RADIO_TEAMS] = {"YELLOW", "BLUE"};

int radio_team_from_name(const char *name)
{
    for (int t = 0; t < RADIO_TEAMS; t++)
        if (name && !strcmp(name, team_names[t]))
            return t;
    return -1;
}

const char *radio_team_name(int team) { return team >= 0 && team < RADIO_TEAMS ? team_names[team] : "?"; }

void radio_config_defaults(radio_config_t *c)
{
    memset(c, 0, sizeof *c);
    c->cycle = 0.02;
    c->max_age = 0.1;
    c->command_timeout = 0.25;
    c->frame_deadline = 0.004;
    c->ack_timeout = 0.06;
    c->ack_retries = 3;
    c->aux_refresh = 1.0;
    c->keepalive = 0.1;
    c->polls_per_cycle = 1;
    radio_limits_none(&c->limits);
}

const radio_owner_t *radio_owner_find(const radio_config_t *c, const char *channel)
{
    for (int i = 0; i < c->num_owners; i++)
        if (!strcmp(c->owners[i].channel, channel))
            return &c->owners[i];
    return NULL;
}

int radio_config_add_owner(radio_config_t *c, const char *channel, int team, uint16_t ids, char *err,
                           size_t errlen)
{
    if (c->num_owners >= RADIO_MAX_CHANNELS || !channel || strlen(channel) >= sizeof c->owners[0].channel ||
        team < 0 || team >= RADIO_TEAMS) {
        snprintf(err, errlen, "bad channel entry '%s' (or more than %d channels)", channel ? channel : "",
                 RADIO_MAX_CHANNELS);
        return -1;
    }
    for (int i = 0; i < c->num_owners; i++) {
        const radio_owner_t *o = &c->owners[i];
        if (!strcmp(o->channel, channel)) {
            snprintf(err, errlen, "channel %s listed twice", channel);
            return -1;
        }
        if (o->team == team && (o->ids & ids)) {
            snprintf(err, errlen, "channels %s and %s both claim a %s robot (ids mask 0x%04x)", o->channel,
                     channel, radio_team_name(team), o->ids & ids);
            return -1;
        }
    }
    radio_owner_t *o = &c->owners[c->num_owners++];
    snprintf(o->channel, sizeof o->channel, "%s", channel);
    o->team = team;
    o->ids = ids;
    return 0;
}

/* Optional numeric setting: absent keeps the default, wrong type is an error. */
static int opt_num(const config_t *cfg, const char *key, double *v, const char *path, char *err, size_t errlen)
{
    const config_setting_t *s = config_lookup(cfg, key);
    if (!s)
        return 0;
    int t = config_setting_type(s);
    if (t == CONFIG_TYPE_FLOAT)
        *v = config_setting_get_float(s);
    else if (t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64)
        *v = (double)config_setting_get_int64(s);
    else {
        snprintf(err, errlen, "%s: setting '%s' is not a number", path, key);
        return -1;
    }
    return 0;
}

static int read_ids(config_setting_t *list, uint16_t *ids)
{
    *ids = 0;
    if (!list || !config_setting_is_array(list))
        return -1;
    for (int i = 0; i < config_setting_length(list); i++) {
        const config_setting_t *e = config_setting_get_elem(list, (unsigned)i);
        if (config_setting_type(e) != CONFIG_TYPE_INT)
            return -1;
        int id = config_setting_get_int(e);
        if (id < 0 || id > 15)
            return -1;
        *ids |= (uint16_t)(1u << id);
    }
    return 0;
}

static int read_channels(const config_t *cfg, radio_config_t *c, const char *path, char *err, size_t errlen)
{
    const config_setting_t *chs = config_lookup(cfg, "radio.channels");
    if (!chs || !config_setting_is_list(chs) || config_setting_length(chs) == 0) {
        snprintf(err, errlen, "%s: missing or empty list 'radio.channels'", path);
        return -1;
    }
    for (int i = 0; i < config_setting_length(chs); i++) {
        config_setting_t *e = config_setting_get_elem(chs, (unsigned)i);
        const char *name = NULL, *team = NULL;
        uint16_t ids;
        config_setting_lookup_string(e, "channel", &name);
        config_setting_lookup_string(e, "team", &team);
        if (!name || radio_team_from_name(team) < 0 || read_ids(config_setting_lookup(e, "ids"), &ids)) {
            snprintf(err, errlen, "%s: radio.channels[%d] needs channel (string), team (YELLOW|BLUE), ids ([0..15])",
                     path, i);
            return -1;
        }
        char why[200];
        if (radio_config_add_owner(c, name, radio_team_from_name(team), ids, why, sizeof why)) {
            snprintf(err, errlen, "%s: radio.channels[%d]: %s", path, i, why);
            return -1;
        }
    }
    return 0;
}

static int read_timing(const config_t *cfg, radio_config_t *c, const char *path, char *err, size_t errlen)
{
    double retries = c->ack_retries, polls = c->polls_per_cycle;
    int ack_all = 0;
    if (opt_num(cfg, "radio.cycle", &c->cycle, path, err, errlen) ||
        opt_num(cfg, "radio.command_timeout", &c->command_timeout, path, err, errlen) ||
        opt_num(cfg, "radio.max_age", &c->max_age, path, err, errlen) ||
        opt_num(cfg, "radio.frame_deadline", &c->frame_deadline, path, err, errlen) ||
        opt_num(cfg, "radio.ack_timeout", &c->ack_timeout, path, err, errlen) ||
        opt_num(cfg, "radio.ack_retries", &retries, path, err, errlen) ||
        opt_num(cfg, "radio.aux_refresh", &c->aux_refresh, path, err, errlen) ||
        opt_num(cfg, "radio.keepalive", &c->keepalive, path, err, errlen) ||
        opt_num(cfg, "radio.polls_per_cycle", &polls, path, err, errlen))
        return -1;
    if (config_lookup_bool(cfg, "radio.ack_all", &ack_all) == CONFIG_TRUE)
        c->ack_all = ack_all != 0;
    if (!(retries >= 0 && retries <= 10 && retries == (int)retries && polls >= 0 && polls <= 4 &&
          polls == (int)polls)) {
        snprintf(err, errlen, "%s: radio.ack_retries (0..10) and radio.polls_per_cycle (0..4) want whole numbers",
                 path);
        return -1;
    }
    c->ack_retries = (int)retries;
    c->polls_per_cycle = (int)polls;
    int ack_all_type = config_lookup(cfg, "radio.ack_all") ? config_setting_type(config_lookup(cfg, "radio.ack_all"))
                                                            : CONFIG_TYPE_BOOL;
    if (ack_all_type != CONFIG_TYPE_BOOL) {
        snprintf(err, errlen, "%s: setting 'radio.ack_all' is not true or false", path);
        return -1;
    }
    /* A robot keeps its last command until command_timeout: a long one would
     * let a dead agent's robot drive on, hence the upper bounds. */
    if (!(c->cycle >= 0.001 && c->cycle <= 1.0) || !(c->command_timeout > c->cycle && c->command_timeout <= 1.0) ||
        !(c->max_age > c->cycle && c->max_age <= 1.0) || !(c->frame_deadline >= 0 && c->frame_deadline < c->cycle) ||
        !(c->ack_timeout > 0 && c->ack_timeout <= 1.0) || !(c->aux_refresh > 0 && c->aux_refresh <= 60) ||
        !(c->keepalive > 0 && c->keepalive <= 1.0)) {
        snprintf(err, errlen, "%s: radio timing out of range (need 1 ms <= cycle <= 1 s, cycle < command_timeout "
                 "<= 1 s, cycle < max_age <= 1 s, 0 <= frame_deadline < cycle, 0 < ack_timeout <= 1 s, "
                 "ack_retries 0..10, polls_per_cycle 0..4, 0 < aux_refresh <= 60 s, 0 < keepalive <= 1 s)", path);
        return -1;
    }
    return 0;
}

static const char *const known_settings[] = {
    "radio", "radio.cycle", "radio.command_timeout", "radio.max_age", "radio.frame_deadline", "radio.ack_timeout", "radio.ack_retries", "radio.aux_refresh",
    "radio.keepalive", "radio.polls_per_cycle", "radio.ack_all", "radio.robot_config", "radio.channels",
    "radio.channels.[].channel", "radio.channels.[].team", "radio.channels.[].ids", NULL};

/* The robot file: beside the radio config, else in the config directory. */
static int read_limits(const config_t *cfg, radio_config_t *c, const char *path, char *err, size_t errlen)
{
    const char *name = "robot-lukas.cfg";
    config_lookup_string(cfg, "radio.robot_config", &name);
    char file[1024];
    const char *slash = strrchr(path, '/');
    if (name[0] == '/')
        snprintf(file, sizeof file, "%s", name);
    else
        snprintf(file, sizeof file, "%.*s/%s", slash ? (int)(slash - path) : 1, slash ? path : ".", name);
    if (name[0] != '/' && access(file, R_OK) != 0)
        snprintf(file, sizeof file, "%s/%s", xb_config_dir(), name);
    xb_robot_params_t robot;
    if (xb_load_robot_params(file, &robot, err, errlen))
        return -1;
    radio_limits_from_robot(&robot, &c->limits);
    return 0;
}

int radio_config_load(const char *path, radio_config_t *c, char *err, size_t errlen)
{
    radio_config_defaults(c);
    config_t cfg;
    config_init(&cfg);
    int rc = -1;
    if (config_read_file(&cfg, path) != CONFIG_TRUE) {
        if (config_error_type(&cfg) == CONFIG_ERR_FILE_IO)
            snprintf(err, errlen, "%s: cannot read file", path);
        else
            snprintf(err, errlen, "%s:%d: %s", path, config_error_line(&cfg), config_error_text(&cfg));
    } else if (!xb_cfg_check_known(&cfg, path, known_settings, err, errlen) &&
               !read_timing(&cfg, c, path, err, errlen) && !read_channels(&cfg, c, path, err, errlen) &&
               !read_limits(&cfg, c, path, err, errlen)) {
        rc = 0;
    }
    config_destroy(&cfg);
    return rc;
}
