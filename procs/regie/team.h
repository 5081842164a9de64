/* A team configuration (config/teams/NAME.cfg): its plays, the assignment's
 * hysteresis, and the strategy agent's stance rules (§4.7.1: the planning
 * level above the regie, at a slower rate). */
#ifndef REGIE_TEAM_H
#define REGIE_TEAM_H
#include <stdint.h>

#include "expr.h"
#include "play.h"

#define TEAM_MAX_STANCE_RULES 12

typedef struct {
    expr_t when;
    int stance;
    char text[120];
} stance_rule_t;

typedef struct {
    char name[32];
    playbook_t book;
    double hysteresis;       /* m: a robot keeps its role unless another saves more than this */
    int keeper;              /* keeper id when no referee names one */
    double strategy_period;  /* s between stance decisions */
    int initial_stance;
    stance_rule_t stance_rules[TEAM_MAX_STANCE_RULES];
    int num_stance_rules;
} team_config_t;

/* Loads a team file and the play files it names (relative to the team
 * file's directory); 0, or -1 with a one-line reason. */
int team_config_load(team_config_t *t, const char *path, char *err, size_t errlen);
void team_config_free(team_config_t *t);

/* The strategy agent: samples possession and ball position every frame and
 * chooses a stance every strategy_period from the first rule that holds. */
typedef struct {
    int stance;
    int64_t last_utime;      /* 0 = not yet decided */
    double poss_sum, ball_x_sum;
    int samples;
    double poss_avg, ball_x_avg;
    char why[140];
} strategy_t;

void strategy_init(strategy_t *s, const team_config_t *t);
/* One frame: vals holds the regie variables (possession, ball_x ...); on a
 * decision the averages go into vals and the stance may change; returns 1 on
 * a change of stance. */
int strategy_frame(strategy_t *s, const team_config_t *t, double *vals, int64_t now);
#endif
