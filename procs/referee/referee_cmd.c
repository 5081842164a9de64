/* referee-cmd: a person's command to the running referee, published once on
 * USER_REFEREE (checked here first with the referee's own parser). */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "referee.h"
#include "xb_msg.h"
#include "xb_msg_types.h"
#include "xb_proc.h"
#include "xb_user_cmd_t.h"

static void usage(FILE *f)
{
    fprintf(f, "usage: referee-cmd [--lcm-url URL] COMMAND...\n"
               "  halt | stop | resume | force-start | normal-start | kickoff TEAM | free TEAM [X Y]\n"
               "  | penalty TEAM | place TEAM X Y | goal TEAM        (TEAM = yellow | blue)\n");
}

int main(int argc, char **argv)
{
    const char *url = NULL;
    static const struct option opts[] = {{"lcm-url", required_argument, 0, 'u'}, {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    int o;
    while ((o = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        if (o == 'u')
            url = optarg;
        else {
            usage(o == 'h' ? stdout : stderr);
            return o == 'h' ? 0 : 2;
        }
    }
    char cmd[160] = "";
    for (int i = optind; i < argc; i++)
        snprintf(cmd + strlen(cmd), sizeof cmd - strlen(cmd), "%s%s", i > optind ? " " : "", argv[i]);
    /* the referee's parser decides what is a command */
    static referee_t probe;
    referee_config_t cfg;
    xb_field_params_t field = {.length = 6.05, .width = 4.05, .defense_radius = 0.5};
    referee_config_default(&cfg, &field);
    referee_init(&probe, &cfg);
    char err[240];
    if (!strcmp(cmd, "resume")) /* the probe must be halted for "resume" to mean something */
        referee_manual(&probe, "halt", err, sizeof err);
    if (referee_manual(&probe, cmd, err, sizeof err)) {
        fprintf(stderr, "referee-cmd: %s\n", err);
        return 2;
    }
    xb_proc_t p;
    if (xb_proc_init(&p, "referee-cmd", url))
        return 1;
    /* a one-shot tool: the set's clock if it runs already, else the wall clock */
    int64_t now = xb_proc_clock_running(&p) ? xb_proc_now(&p) : xb_now_utime();
    xb_user_cmd_t m = {.utime = now, .seq = 0, .kind = XB_USER_CMD_T_KIND_REFEREE, .team = -1,
                       .name = cmd, .ids = NULL, .path_x = NULL, .path_y = NULL};
    int rc = xb_proc_publish(&p, "USER_REFEREE", XB_MSG(user_cmd_t), &m);
    xb_proc_destroy(&p);
    return rc ? 1 : 0;
}
