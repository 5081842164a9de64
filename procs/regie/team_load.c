/* Team files and the strategy agent (team.h). */
#include "xb_config.h"
#include <libgen.h>
#include <stdio.h>
#include <string.h>

#include "regie_vars.h"
#include "team.h"

static int read_stances(team_config_t *t, const config_setting_t *list, const char *path, char *err, size_t errlen)
{
    int n = list ? config_setting_length(list) : 0;
    if (n < 1 || n > TEAM_MAX_STANCE_RULES) {
        snprintf(err, errlen, "%s: team.strategy.stances must list 1..%d rules", path, TEAM_MAX_STANCE_RULES);
        return -1;
    }
    for (int i = 0; i < n; i++) {
        const config_setting_t *r = config_setting_get_elem(list, (unsigned)i);
        const char *stance = NULL, *when = NULL;
        stance_rule_t *sr = &t->stance_rules[i];
        if (config_setting_lookup_string(r, "stance", &stance) != CONFIG_TRUE || (sr->stance = stance_code(stance)) < 0) {
            snprintf(err, errlen, "%s: stance rule %d: 'stance' must be defensive, moderate or attacking", path, i + 1);
            return -1;
        }
        if (config_setting_lookup_string(r, "if", &when) == CONFIG_TRUE) {
            char why[300];
            if (expr_compile(&sr->when, when, &regie_vars, why, sizeof why)) {
                snprintf(err, errlen, "%s: stance rule %d: 'if': %s", path, i + 1, why);
                return -1;
            }
            snprintf(sr->text, sizeof sr->text, "%s", when);
        } else {
            snprintf(sr->text, sizeof sr->text, "otherwise");
        }
        t->num_stance_rules = i + 1;
    }
    return 0;
}

int team_config_load(team_config_t *t, const char *path, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    config_t cfg;
    if (xb_config_read(&cfg, path, err, errlen))
        return -1;
    const char *name = "team";
    config_lookup_string(&cfg, "team.name", &name);
    snprintf(t->name, sizeof t->name, "%s", name);
    t->hysteresis = 0.3;
    t->strategy_period = 1.0;
    t->initial_stance = 1;
    config_lookup_float(&cfg, "team.hysteresis", &t->hysteresis);
    config_lookup_int(&cfg, "team.keeper", &t->keeper);
    config_lookup_float(&cfg, "team.strategy.period", &t->strategy_period);
    int rc = 0;
    if (!(t->hysteresis >= 0 && t->hysteresis <= 5) || t->keeper < 0 || t->keeper > 15 ||
        !(t->strategy_period >= 0.02 && t->strategy_period <= 600)) {
        snprintf(err, errlen, "%s: team.hysteresis must be 0..5 m, team.keeper 0..15, team.strategy.period 0.02..600 s",
                 path);
        rc = -1;
    }
    const char *initial = NULL;
    if (!rc && config_lookup_string(&cfg, "team.strategy.initial", &initial) == CONFIG_TRUE &&
        (t->initial_stance = stance_code(initial)) < 0) {
        snprintf(err, errlen, "%s: team.strategy.initial must be defensive, moderate or attacking", path);
        rc = -1;
    }
    if (!rc)
        rc = read_stances(t, config_lookup(&cfg, "team.strategy.stances"), path, err, errlen);
    const config_setting_t *plays = config_lookup(&cfg, "team.plays");
    int n = plays ? config_setting_length(plays) : 0;
    if (!rc && n < 1) {
        snprintf(err, errlen, "%s: team.plays must list play files", path);
        rc = -1;
    }
    char dir[512];
    snprintf(dir, sizeof dir, "%s", path);
    char *d = dirname(dir);
    for (int i = 0; i < n && !rc; i++) {
        const char *f = config_setting_get_string_elem(plays, i);
        char file[1024];
        if (!f) {
            snprintf(err, errlen, "%s: team.plays entry %d is not a string", path, i + 1);
            rc = -1;
            break;
        }
        snprintf(file, sizeof file, "%s%s%s", f[0] == '/' ? "" : d, f[0] == '/' ? "" : "/", f);
        rc = playbook_load_file(&t->book, file, err, errlen);
    }
    config_destroy(&cfg);
    if (rc)
        team_config_free(t);
    return rc;
}

void team_config_free(team_config_t *t)
{
    playbook_free(&t->book);
    for (int i = 0; i < TEAM_MAX_STANCE_RULES; i++)
        expr_free(&t->stance_rules[i].when);
    t->num_stance_rules = 0;
}

void strategy_init(strategy_t *s, const team_config_t *t)
{
    memset(s, 0, sizeof *s);
    s->stance = t->initial_stance;
    snprintf(s->why, sizeof s->why, "initial");
}

int strategy_frame(strategy_t *s, const team_config_t *t, double *vals, int64_t now)
{
    s->poss_sum += vals[V_possession];
    s->ball_x_sum += vals[V_ball_x];
    s->samples++;
    if (s->last_utime && now - s->last_utime < (int64_t)(t->strategy_period * 1e6)) {
        vals[V_poss_avg] = s->poss_avg, vals[V_ball_x_avg] = s->ball_x_avg;
        return 0;
    }
    s->last_utime = now;
    s->poss_avg = s->poss_sum / s->samples;
    s->ball_x_avg = s->ball_x_sum / s->samples;
    s->poss_sum = s->ball_x_sum = 0;
    s->samples = 0;
    vals[V_poss_avg] = s->poss_avg, vals[V_ball_x_avg] = s->ball_x_avg;
    int before = s->stance;
    for (int i = 0; i < t->num_stance_rules; i++) {
        const stance_rule_t *r = &t->stance_rules[i];
        if (!expr_defined(&r->when) || expr_eval(&r->when, vals) != 0) {
            s->stance = r->stance;
            snprintf(s->why, sizeof s->why, "%s: %s", stance_names[r->stance], r->text);
            break;
        }
    }
    return s->stance != before;
}
