/* formation-cmd: formations from the shell (docs/formations.md), as the
 * viewer makes them.  Publishes on USER_<team>:
 *   group NAME ID,ID,...    KIND_FORMATION: these robots as the structure
 *                           NAME (block, line, rout, optionally :line,
 *                           :wedge, :circle, :grid) or the stored formation
 *                           config/formations/NAME.cfg
 *   move NAME X Y [PHI]     KIND_FORMATION_MOVE: the formation's virtual
 *                           object to the pose (degrees)
 * or on ACTIONS_<team>, as regie gives a robot an action:
 *   action VID WORDS...     the virtual object VID takes the action (goto,
 *                           follow-path, stop in actions-cmd's words)
 * Sent once --at seconds after the set's clock starts (the robots must be
 * seen when a formation is grouped), --repeat times 0.1 s apart. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "act_cli.h"
#include "xb_action_cmd_t.h"
#include "xb_msg_types.h"
#include "xb_user_cmd_t.h"
#include "xb_proc.h"

typedef struct {
    xb_proc_t proc;
    int team, repeat, sent, kind; /* kind: USER kind, or -1 for an action */
    double at;
    char channel[64], name[64];
    int8_t ids[16];
    int n_ids;
    double x, y, phi;
    act_cli_action_t act;
    int64_t start, seq;
} fcmd_t;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: formation-cmd --team YELLOW|BLUE [options] COMMAND [ARGS...]\n"
            "Formations (docs/formations.md) from the shell; metres, degrees.\n\n"
            "  group NAME ID,ID,...   robots as structure NAME (block|line|rout[:line|:wedge|:circle|:grid])\n"
            "                         or as the stored formation config/formations/NAME.cfg (USER_<team>)\n"
            "  move NAME X Y [PHI]    the formation's virtual object to the pose (USER_<team>)\n"
            "  action VID WORDS...    the virtual object VID (16..) takes an action in actions-cmd's\n"
            "                         words: goto X Y [PHI] | follow-path X,Y X,Y ... [speed=V] | stop\n\n"
            "Options:\n"
            "  --team T          YELLOW or BLUE (required)\n"
            "  --at S            send S seconds after the set's clock starts (default 0)\n"
            "  --repeat N        send N times, 0.1 s apart (default 1: a grouping is not repeated)\n"
            "  --lcm-url URL     LCM provider (default LCM_DEFAULT_URL)\n"
            XB_PROC_TIME_USAGE
            "  --help\n");
}

static void send_once(fcmd_t *c, int64_t now)
{
    if (c->kind < 0) {
        xb_action_cmd_t m = {.utime = now, .seq = c->seq++, .team = (int8_t)c->team, .source = (char *)"formation-cmd",
                             .num_actions = 1, .actions = &c->act.a};
        xb_proc_publish(&c->proc, c->channel, XB_MSG(action_cmd_t), &m);
        return;
    }
    xb_user_cmd_t u = {.utime = now, .seq = c->seq++, .team = (int8_t)c->team, .kind = (int8_t)c->kind,
                       .num_ids = c->n_ids, .ids = c->ids, .target_x = c->x, .target_y = c->y,
                       .target_phi = c->phi, .name = c->name};
    xb_proc_publish(&c->proc, c->channel, XB_MSG(user_cmd_t), &u);
}

static void on_tick(void *ctx, int64_t now)
{
    fcmd_t *c = ctx;
    if (c->start == 0)
        c->start = now;
    if (now - c->start < (int64_t)(c->at * 1e6))
        return;
    if (c->sent++ < c->repeat)
        send_once(c, now);
    else
        xb_proc_stop();
}

static int parse_ids(const char *s, fcmd_t *c)
{
    char *end;
    for (c->n_ids = 0; *s && c->n_ids < 16; c->n_ids++) {
        const long v = strtol(s, &end, 10);
        if (end == s || v < 0 || v > 15 || (*end && *end != ','))
            return -1;
        c->ids[c->n_ids] = (int8_t)v;
        s = *end ? end + 1 : end;
    }
    return *s || c->n_ids < 2 ? -1 : 0;
}

static int parse_command(int argc, char **argv, fcmd_t *c, char *err, size_t len)
{
    char *end;
    if (!strcmp(argv[0], "group") && argc == 3) {
        c->kind = XB_USER_CMD_T_KIND_FORMATION;
        snprintf(c->name, sizeof c->name, "%s", argv[1]);
        if (parse_ids(argv[2], c))
            return snprintf(err, len, "group: ids are 2..15 numbers 0..15, e.g. 0,1,2,3,4"), -1;
        return 0;
    }
    if (!strcmp(argv[0], "move") && (argc == 4 || argc == 5)) {
        c->kind = XB_USER_CMD_T_KIND_FORMATION_MOVE;
        snprintf(c->name, sizeof c->name, "%s", argv[1]);
        c->x = strtod(argv[2], &end);
        bool bad = *end;
        c->y = strtod(argv[3], &end);
        bad = bad || *end;
        c->phi = argc == 5 ? strtod(argv[4], &end) * 0.017453292519943295 : 0;
        if (bad || (argc == 5 && *end))
            return snprintf(err, len, "move: NAME X Y [PHI] in metres and degrees"), -1;
        return 0;
    }
    if (!strcmp(argv[0], "action") && argc >= 3) {
        c->kind = -1;
        const long vid = strtol(argv[1], &end, 10);
        if (*end || vid < 16 || vid > 127)
            return snprintf(err, len, "action: the virtual id is 16..127"), -1;
        if (act_cli_parse(argc - 2, argv + 2, c->team, 0, &c->act, err, len))
            return -1;
        c->act.a.id = (int8_t)vid;
        return 0;
    }
    return snprintf(err, len, "unknown command or wrong arguments (--help)"), -1;
}

int main(int argc, char **argv)
{
    enum { TEAM = 1, AT, REPEAT, URL, HELP };
    static const struct option opts[] = {{"team", required_argument, 0, TEAM},  {"at", required_argument, 0, AT},
                                         {"repeat", required_argument, 0, REPEAT}, {"lcm-url", required_argument, 0, URL},
                                         {"help", no_argument, 0, HELP},           XB_PROC_TIME_LONGOPTS,
                                         {0, 0, 0, 0}};
    static fcmd_t c;
    c.team = -1;
    c.repeat = 1;
    const char *url = NULL;
    int o;
    char *end;
    while ((o = getopt_long(argc, argv, "+", opts, NULL)) != -1) {
        switch (o) {
        case TEAM: c.team = !strcasecmp(optarg, "YELLOW") ? 0 : !strcasecmp(optarg, "BLUE") ? 1 : -2; break;
        case AT:
            c.at = strtod(optarg, &end);
            if (*end || !(c.at >= 0) || c.at > 3600) {
                fprintf(stderr, "formation-cmd: --at must be 0..3600 seconds\n");
                return 2;
            }
            break;
        case REPEAT:
            c.repeat = (int)strtol(optarg, &end, 10);
            if (*end || c.repeat < 1 || c.repeat > 100) {
                fprintf(stderr, "formation-cmd: --repeat must be 1..100\n");
                return 2;
            }
            break;
        case URL: url = optarg; break;
        case HELP: usage(stdout); return 0;
        default:
            if (xb_proc_time_option(o, optarg) > 0)
                break;
            usage(stderr);
            return 2;
        }
    }
    if (c.team < 0 || optind >= argc) {
        fprintf(stderr, "formation-cmd: --team YELLOW|BLUE and a command are required (--help)\n");
        return 2;
    }
    char err[256];
    if (parse_command(argc - optind, argv + optind, &c, err, sizeof err)) {
        fprintf(stderr, "formation-cmd: %s\n", err);
        return 2;
    }
    snprintf(c.channel, sizeof c.channel, "%s_%s", c.kind < 0 ? "ACTIONS" : "USER", c.team ? "BLUE" : "YELLOW");
    if (xb_proc_init(&c.proc, "formation-cmd", url))
        return 1;
    xb_proc_add_timer(&c.proc, 0.1, on_tick, &c);
    xb_proc_run(&c.proc);
    xb_proc_destroy(&c.proc);
    return 0;
}
