/* radio configuration (config/radio*.cfg, libconfig): the push-cycle timing
 * and the ownership table that says which robots (team, ids) each agent
 * channel may command.  A robot belongs to at most one channel, so two agents
 * can never fight over it and one team's agent can never reach the other
 * team's robots.  Host only, C11. */
#ifndef RADIO_CONFIG_H
#define RADIO_CONFIG_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "radio_limits.h"

#define RADIO_MAX_CHANNELS 16
#define RADIO_TEAMS 2
#define RADIO_ROBOTS 32 /* team (0 yellow, 1 blue) * 16 + id */

typedef struct {
    char channel[64]; /* exact LCM channel name, e.g. COMMANDS_YELLOW */
    int team;         /* 0 YELLOW, 1 BLUE */
    uint16_t ids;     /* bit i = robot id i may be commanded */
} radio_owner_t;

typedef struct {
    double cycle;           /* s, the keep-alive push cycle */
    double max_age;         /* s: a velocity-type command older than this is never pushed; STOP instead */
    double command_timeout; /* s without a command for a robot on a path level before it gets a STOP */
    double frame_deadline;  /* s a frame's commands wait for the agents still expected (not in lockstep) */
    double ack_timeout;     /* s before an unacknowledged one-shot command is resent */
    int ack_retries;        /* resends before giving up */
    double aux_refresh;     /* s, AUX resent this often even when unchanged */
    double keepalive;       /* s, longest silence towards an active robot (firmware watchdog) */
    int polls_per_cycle;    /* status requests (both pages) per cycle */
    bool ack_all;           /* ask for an ACK on every command, also velocity-type ones */
    radio_owner_t owners[RADIO_MAX_CHANNELS];
    int num_owners;
    radio_limits_t limits;  /* from radio.robot_config (default robot-lukas.cfg): commands are clamped to them */
} radio_config_t;

/* Parses "YELLOW"/"BLUE"; -1 otherwise. */
int radio_team_from_name(const char *name);
const char *radio_team_name(int team);

/* Fills defaults, then reads path and the robot file it names
 * (radio.robot_config, beside path or in xb_config_dir(); default
 * robot-lukas.cfg).  An unknown setting, a non-number or a value out of range
 * is an error.  Returns 0, or -1 with a one-line reason naming the file and
 * setting in err. */
int radio_config_load(const char *path, radio_config_t *c, char *err, size_t errlen);
void radio_config_defaults(radio_config_t *c);

/* Adds one channel's ownership; -1 with a reason when it is malformed or
 * claims a robot that another channel already owns. */
int radio_config_add_owner(radio_config_t *c, const char *channel, int team, uint16_t ids, char *err,
                           size_t errlen);

/* The owner entry for a channel, or NULL. */
const radio_owner_t *radio_owner_find(const radio_config_t *c, const char *channel);
#endif
