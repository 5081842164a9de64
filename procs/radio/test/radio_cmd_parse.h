/* radio-cmd's command language: a robot_command_t written as key=value
 * words ("id=2 level=body_velocity vx=0.5 dribbler=on"), a STATUS pattern
 * ("id=2 level=4"), and the one-line log of a published command. */
#ifndef RADIO_CMD_PARSE_H
#define RADIO_CMD_PARSE_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "xb_robot_command_t.h"
#include "xb_robot_status_t.h"

#define CMDP_MAX 16

/* track must hold 4 elements; c->track points into it.  0, or -1 with err. */
int cmdp_parse_command(const char *text, xb_robot_command_t *c, xb_track_element_t *track, char *err, size_t errlen);

/* Adds v to the numeric field named key (no-op for an unknown key). */
void cmdp_command_add(xb_robot_command_t *c, const char *key, double v);

/* "K id=I level=L v=a,b,c kick=K dribbler=D" with v the values of the level. */
void cmdp_log_command(FILE *f, int64_t k, const xb_robot_command_t *c);

typedef struct {
    int team, id, level, watchdog, busy; /* -1 = any */
} cmdp_status_match_t;

int cmdp_parse_status_match(const char *text, cmdp_status_match_t *m, char *err, size_t errlen);
bool cmdp_status_matches(const cmdp_status_match_t *m, const xb_robot_status_t *s);
#endif
