/* actions-cmd: give any robot any action from the shell (docs/actions.md).
 * Publishes one action_cmd_t on ACTIONS_<team> (as regie does; resent a few
 * times against loss, or held at 10 Hz), or with --user the viewer's
 * USER_<team> command (KIND_ACTION, which overrides regie, or `release`).
 * --wait S follows ACTION_STATE_<team> until the robot's action is DONE or
 * FAILED and exits 0, 3 (failed) or 4 (timeout). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "act_cli.h"
#include "act_core.h"
#include "xb_msg_types.h"
#include "xb_proc.h"

typedef struct {
    xb_proc_t proc;
    int team, id, repeat, sent;
    double wait, hold;
    bool user;
    char channel[64], state_channel[64], source[64];
    act_cli_action_t act;
    int64_t seq, start, wait_end, hold_end, first_sent;
    int status, last_status, last_phase;
    bool seen;
    int rc;
} cmd_t;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: actions-cmd --team YELLOW|BLUE --id N [options] ACTION [ARGS...]\n"
            "Gives robot N an action (docs/actions.md) on ACTIONS_<team>; angles in degrees, metres.\n\n"
            "  stop\n"
            "  goto X Y [PHI] [speed=V] [tol=M] [atol=DEG]\n"
            "  follow-object ball|TEAM:ID [dist=M] [defend=X,Y]\n"
            "  find-space X0,Y0 X1,Y1 TX,TY [width=M]\n"
            "  shoot [X,Y] [speed=V]                 (aim default: the +x goal)\n"
            "  receive-pass [redirect=X,Y] [from=TEAM:ID]\n"
            "  line-defence X0,Y0 X1,Y1 PHI [ref=ball|TEAM:ID]\n"
            "  fetch-ball [line=X0,Y0,X1,Y1] [bring=X,Y]\n"
            "  follow-path X,Y X,Y ... [speed=V] [tol=M] | recorded TEAM:ID | drawn | planned X Y [PHI]\n"
            "  pass MATE_ID [speed=V] [at=X,Y]\n"
            "  member FORMATION_ID\n"
            "  raw CODE [target=X,Y,PHI] [ref=TEAM:ID] [params=V,V,...]\n"
            "  release                              (with --user: back to regie's action)\n"
            "  every action takes flags=N (1 ball obstacle, 2 defence areas, 4 0.5 m from the ball,\n"
            "  8 at most 1.5 m/s, 16 no kick)\n\n"
            "Options:\n"
            "  --team T          YELLOW or BLUE (required)\n"
            "  --id N            robot id 0..15 (required)\n"
            "  --user            send as the viewer on USER_<team> (KIND_ACTION: overrides regie; no parameters)\n"
            "  --channel NAME    publish on NAME instead of ACTIONS_<team>\n"
            "  --repeat N        send N times, 0.1 s apart (default 3)\n"
            "  --hold S          resend at 10 Hz for S seconds (as regie does)\n"
            "  --wait S          follow ACTION_STATE_<team> up to S seconds until DONE (exit 0),\n"
            "                    FAILED (exit 3) or the time is up (exit 4), printing each change\n"
            "  --lcm-url URL     LCM provider (default LCM_DEFAULT_URL)\n"
            XB_PROC_TIME_USAGE
            "  --help\n"
            "Times (--hold, --wait, the repeats) run on the set's clock: the simulator's under launch.\n");
}

static void send_once(cmd_t *c, int64_t now)
{
    if (c->user) {
        xb_user_cmd_t u = {0};
        int8_t id = (int8_t)c->id;
        u.utime = now;
        u.seq = c->seq++;
        u.team = (int8_t)c->team;
        u.num_ids = 1;
        u.ids = &id;
        u.name = (char *)"";
        const bool release = c->act.a.action < 0;
        u.kind = release ? XB_USER_CMD_T_KIND_RELEASE : XB_USER_CMD_T_KIND_ACTION;
        u.action = release ? 0 : c->act.a.action;
        u.target_x = c->act.a.target_x;
        u.target_y = c->act.a.target_y;
        u.target_phi = c->act.a.target_phi;
        xb_proc_publish(&c->proc, c->channel, XB_MSG(user_cmd_t), &u);
    } else {
        xb_action_cmd_t m = {0};
        m.utime = now;
        m.seq = c->seq++;
        m.team = (int8_t)c->team;
        m.source = c->source;
        m.num_actions = 1;
        m.actions = &c->act.a;
        xb_proc_publish(&c->proc, c->channel, XB_MSG(action_cmd_t), &m);
    }
    if (c->sent++ == 0)
        c->first_sent = now;
}

static void on_tick(void *ctx, int64_t now)
{
    cmd_t *c = ctx;
    if (c->start == 0) { /* the first tick: the set's clock runs */
        c->start = now;
        c->hold_end = now + (int64_t)(c->hold * 1e6);
        c->wait_end = now + (int64_t)(c->wait * 1e6);
    }
    const bool more = c->sent < c->repeat || (c->hold > 0 && now < c->hold_end);
    if (more)
        send_once(c, now);
    if (!more && c->wait <= 0)
        xb_proc_stop();
    if (c->wait > 0 && now > c->wait_end) {
        fprintf(stderr, "actions-cmd: robot %d: no DONE within %.1f s\n", c->id, c->wait);
        c->rc = 4;
        xb_proc_stop();
    }
}

static void on_state(void *ctx, const char *ch, const void *msg, int64_t recv)
{
    (void)ch, (void)recv;
    cmd_t *c = ctx;
    const xb_action_state_t *m = msg;
    if (m->team != c->team || c->sent == 0 || m->utime < c->first_sent)
        return;
    for (int i = 0; i < m->num_robots; i++) {
        const xb_robot_action_state_t *r = &m->robots[i];
        if (r->id != c->id || r->action != c->act.a.action)
            continue;
        if (!c->seen || r->status != c->last_status || r->phase != c->last_phase)
            printf("%s %s phase %d '%s' target (%.3f, %.3f, %.1f deg) error %.3f m%s%s\n", act_action_name(r->action),
                   r->status == XB_ROBOT_ACTION_STATE_T_STATUS_DONE      ? "DONE"
                   : r->status == XB_ROBOT_ACTION_STATE_T_STATUS_FAILED  ? "FAILED"
                   : r->status == XB_ROBOT_ACTION_STATE_T_STATUS_STOPPED ? "STOPPED"
                                                                         : "RUNNING",
                   r->phase, r->phase_name, r->target_x, r->target_y, r->target_phi * 57.29577951308232, r->error,
                   r->reason[0] ? ": " : "", r->reason);
        fflush(stdout);
        c->seen = true;
        c->last_status = r->status;
        c->last_phase = r->phase;
        if (c->wait > 0 && r->status == XB_ROBOT_ACTION_STATE_T_STATUS_DONE) {
            c->rc = 0;
            xb_proc_stop();
        } else if (c->wait > 0 && r->status == XB_ROBOT_ACTION_STATE_T_STATUS_FAILED) {
            c->rc = 3;
            xb_proc_stop();
        }
    }
}

int main(int argc, char **argv)
{
    enum { TEAM = 1, ID, USER, CHANNEL, REPEAT, HOLD, WAIT, URL, HELP };
    static const struct option opts[] = {
        {"team", required_argument, 0, TEAM},     {"id", required_argument, 0, ID},
        {"user", no_argument, 0, USER},           {"channel", required_argument, 0, CHANNEL},
        {"repeat", required_argument, 0, REPEAT}, {"hold", required_argument, 0, HOLD},
        {"wait", required_argument, 0, WAIT},     {"lcm-url", required_argument, 0, URL},
        {"help", no_argument, 0, HELP},           XB_PROC_TIME_LONGOPTS, {0, 0, 0, 0}};
    static cmd_t c;
    c.team = c.id = -1;
    c.repeat = 3;
    const char *url = NULL;
    int o;
    char *end;
    /* "+": options end at the action (its arguments may start with '-') */
    while ((o = getopt_long(argc, argv, "+", opts, NULL)) != -1) {
        switch (o) {
        case TEAM:
            c.team = !strcasecmp(optarg, "YELLOW") ? 0 : !strcasecmp(optarg, "BLUE") ? 1 : -2;
            break;
        case ID:
            c.id = (int)strtol(optarg, &end, 10);
            if (*end || c.id < 0 || c.id > 15) {
                fprintf(stderr, "actions-cmd: --id must be 0..15\n");
                return 2;
            }
            break;
        case USER: c.user = true; break;
        case CHANNEL: snprintf(c.channel, sizeof c.channel, "%s", optarg); break;
        case REPEAT: c.repeat = atoi(optarg); break;
        case HOLD: c.hold = strtod(optarg, NULL); break;
        case WAIT: c.wait = strtod(optarg, NULL); break;
        case URL: url = optarg; break;
        case HELP: usage(stdout); return 0;
        default:
            if (xb_proc_time_option(o, optarg) > 0)
                break;
            usage(stderr);
            return 2;
        }
    }
    if (c.team < 0 || c.id < 0 || optind >= argc) {
        fprintf(stderr, "actions-cmd: --team YELLOW|BLUE, --id N and an action are required (--help)\n");
        return 2;
    }
    char err[256];
    if (c.user && !strcmp(argv[optind], "release")) {
        c.act.a.action = -1;
    } else if (act_cli_parse(argc - optind, argv + optind, c.team, c.id, &c.act, err, sizeof err)) {
        fprintf(stderr, "actions-cmd: %s\n", err);
        return 2;
    }
    const char *tn = c.team ? "BLUE" : "YELLOW";
    if (!c.channel[0])
        snprintf(c.channel, sizeof c.channel, "%s_%s", c.user ? "USER" : "ACTIONS", tn);
    snprintf(c.state_channel, sizeof c.state_channel, "ACTION_STATE_%s", tn);
    snprintf(c.source, sizeof c.source, "actions-cmd");
    if (xb_proc_init(&c.proc, "actions-cmd", url))
        return 1;
    if (c.wait > 0 && xb_proc_subscribe(&c.proc, c.state_channel, XB_MSG(action_state_t), on_state, &c)) {
        xb_proc_destroy(&c.proc);
        return 1;
    }
    /* sent from the timer: it runs once the set's clock does (the simulator's in a simulation) */
    xb_proc_add_timer(&c.proc, 0.1, on_tick, &c);
    xb_proc_run(&c.proc);
    xb_proc_destroy(&c.proc);
    return c.rc;
}
