/* A person's commands to the referee (USER_REFEREE, referee-cmd): halt, stop,
 * resume, and any restart, checked word by word. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "referee.h"

static int parse_team(const char *w)
{
    if (w && (!strcasecmp(w, "yellow") || !strcmp(w, "0")))
        return 0;
    if (w && (!strcasecmp(w, "blue") || !strcmp(w, "1")))
        return 1;
    return -1;
}

static int parse_xy(char **w, int n, double *x, double *y)
{
    if (n != 2)
        return n == 0 ? 0 : -1;
    char *e1, *e2;
    *x = strtod(w[0], &e1);
    *y = strtod(w[1], &e2);
    return (*e1 || *e2 || !isfinite(*x) || !isfinite(*y)) ? -1 : 1;
}

int referee_manual(referee_t *r, const char *cmd, char *err, size_t errlen)
{
    char buf[160], *w[6];
    int n = 0;
    snprintf(buf, sizeof buf, "%s", cmd ? cmd : "");
    for (char *s = strtok(buf, " \t\n"); s && n < 6; s = strtok(NULL, " \t\n"))
        w[n++] = s;
    if (n == 0) {
        snprintf(err, errlen, "empty referee command");
        return -1;
    }
    const int EV = XB_REFEREE_T_EVENT_MANUAL;
    int team = n > 1 ? parse_team(w[1]) : -1;
    double x = r->bx, y = r->by;
    if (!strcmp(w[0], "halt") && n == 1) {
        if (r->resume_command < 0) { /* not halted by a person yet: remember what to go back to */
            r->resume_command = r->command;
            r->resume_in_play = r->in_play;
            r->resume_next = r->next_command;
        }
        ref_command(r, XB_REFEREE_T_COMMAND_HALT, -1, EV, -1, -1, "halted by a person");
        return 0;
    }
    if (!strcmp(w[0], "resume") && n == 1) {
        if (r->command != XB_REFEREE_T_COMMAND_HALT || r->resume_command < 0) {
            snprintf(err, errlen, "resume: not halted by a person");
            return -1;
        }
        int was = r->resume_command, next = r->resume_next;
        bool in_play = r->resume_in_play;
        r->resume_command = -1;
        if (was == XB_REFEREE_T_COMMAND_HALT) /* the automatic HALT (match start, end) goes on */
            ref_command(r, XB_REFEREE_T_COMMAND_HALT, next, EV, -1, -1, "resumed by a person");
        else if (in_play)
            ref_command(r, XB_REFEREE_T_COMMAND_FORCE_START, -1, EV, -1, -1, "resumed by a person");
        else if (was == XB_REFEREE_T_COMMAND_STOP)
            ref_command(r, XB_REFEREE_T_COMMAND_STOP, next, EV, -1, -1, "resumed by a person");
        else
            ref_command(r, XB_REFEREE_T_COMMAND_STOP, was, EV, -1, -1, "resumed by a person: restart again");
        return 0;
    }
    if (!strcmp(w[0], "stop") && n == 1) {
        r->resume_command = -1;
        ref_command(r, XB_REFEREE_T_COMMAND_STOP, -1, EV, -1, -1, "stopped by a person");
        return 0;
    }
    if ((!strcmp(w[0], "force-start") || !strcmp(w[0], "normal-start")) && n == 1) {
        r->resume_command = -1;
        ref_command(r, w[0][0] == 'f' ? XB_REFEREE_T_COMMAND_FORCE_START : XB_REFEREE_T_COMMAND_NORMAL_START, -1, EV,
                    -1, -1, "%s by a person", w[0]);
        return 0;
    }
    if (team < 0) {
        snprintf(err, errlen, "unknown referee command '%s' (halt, stop, resume, force-start, normal-start, "
                              "kickoff|free|penalty|goal TEAM, place TEAM X Y)", cmd);
        return -1;
    }
    int have_xy = parse_xy(w + 2, n - 2, &x, &y);
    if (have_xy < 0) {
        snprintf(err, errlen, "'%s': X Y must be two numbers", cmd);
        return -1;
    }
    r->resume_command = -1;
    if (!strcmp(w[0], "kickoff") && n == 2) {
        r->designated_valid = true, r->dx = 0, r->dy = 0;
        ref_command(r, XB_REFEREE_T_COMMAND_STOP, XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_YELLOW + team, EV, team, -1,
                    "kick-off %s by a person", ref_team_name(team));
    } else if (!strcmp(w[0], "free")) {
        ref_foul_restart(r, EV, -1, -1, XB_REFEREE_T_COMMAND_DIRECT_FREE_YELLOW + team, x, y,
                         "free kick %s by a person", ref_team_name(team));
        r->event_team = team;
    } else if (!strcmp(w[0], "penalty") && n == 2) {
        int side = ref_side_of(r, 1 - team);
        r->designated_valid = true;
        r->dx = side * (r->cfg.field.length / 2 - r->cfg.penalty_distance), r->dy = 0;
        ref_command(r, XB_REFEREE_T_COMMAND_STOP, XB_REFEREE_T_COMMAND_PREPARE_PENALTY_YELLOW + team, EV, team, -1,
                    "penalty %s by a person", ref_team_name(team));
    } else if (!strcmp(w[0], "place") && have_xy == 1) {
        r->designated_valid = true, r->dx = x, r->dy = y;
        ref_command(r, XB_REFEREE_T_COMMAND_BALL_PLACEMENT_YELLOW + team, XB_REFEREE_T_COMMAND_DIRECT_FREE_YELLOW + team,
                    EV, team, -1, "ball placement %s to (%.2f, %.2f) by a person", ref_team_name(team), x, y);
    } else if (!strcmp(w[0], "goal") && n == 2) {
        r->score[team]++;
        r->designated_valid = true, r->dx = 0, r->dy = 0;
        ref_command(r, XB_REFEREE_T_COMMAND_STOP, XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_YELLOW + (1 - team),
                    XB_REFEREE_T_EVENT_GOAL, team, -1, "goal for %s given by a person", ref_team_name(team));
    } else {
        snprintf(err, errlen, "'%s': wrong arguments", cmd);
        return -1;
    }
    return 0;
}
