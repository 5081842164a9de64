/* actions-cmd's language: an action written as words, turned into one
 * robot_action_t with the parameters of docs/actions.md.
 *
 *   stop
 *   goto X Y [PHI_DEG] [speed=V] [tol=M] [atol=DEG]
 *   follow-object ball|TEAM:ID [dist=M] [defend=X,Y]
 *   find-space X0,Y0 X1,Y1 TX,TY [width=M]
 *   shoot [X,Y] [speed=V]                      (default aim: the +x goal centre)
 *   receive-pass [redirect=X,Y] [from=TEAM:ID]
 *   line-defence X0,Y0 X1,Y1 PHI_DEG [ref=ball|TEAM:ID]
 *   fetch-ball [line=X0,Y0,X1,Y1] [bring=X,Y]
 *   follow-path X,Y X,Y ... [speed=V] [tol=M] | follow-path recorded TEAM:ID | follow-path drawn
 *                                              | follow-path planned X Y [PHI_DEG]
 *   pass MATE_ID [speed=V] [at=X,Y]
 *   member FORMATION_ID
 *   raw CODE [target=X,Y,PHI] [ref=TEAM:ID] [params=V,V,...]
 * Every action also takes flags=N (the bit mask of docs/actions.md).
 * Teams are YELLOW/BLUE or 0/1; angles in degrees.  Pure: no I/O. */
#ifndef ACT_CLI_H
#define ACT_CLI_H
#include <stddef.h>

#include "xb_robot_action_t.h"

#define ACT_CLI_MAX_PARAMS 1024

typedef struct {
    xb_robot_action_t a;
    double params[ACT_CLI_MAX_PARAMS];
} act_cli_action_t;

/* Parses argv[0..argc) for robot id of team; 0, or -1 with the reason in err. */
int act_cli_parse(int argc, char **argv, int team, int id, act_cli_action_t *out, char *err, size_t errlen);
#endif
