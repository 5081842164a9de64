/* radio-cmd: test agent for the radio.  Publishes robot_cmd_t on a
 * COMMANDS_* channel at a rate for a while, commands written as key=value
 * lists; optionally sweeps one value so every publication is distinct, logs
 * what it published, prints the STATUS messages it hears and waits for one
 * that matches.  See docs/radio.md ("Tests"). */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>

#include "radio_cmd_parse.h"
#include "xb_msg_types.h"
#include "xb_proc.h"
#include "xb_robot_cmd_t.h"
#include "xb_robot_status_t.h"

typedef struct {
    const char *channel, *source, *log_path, *wait;
    int team;
    double rate, duration;
    xb_robot_command_t cmd[CMDP_MAX];
    xb_track_element_t track[CMDP_MAX][4];
    int n;
    char sweep_key[32];
    double sweep_step;
    bool print_status;
    cmdp_status_match_t want;
    bool have_want, matched;
    FILE *log;
    int64_t statuses;
} cmd_app_t;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: radio-cmd --channel CH --team YELLOW|BLUE --cmd 'id=0 level=body_velocity vx=0.5' [...]\n"
            "  --cmd LIST        one robot's command as key=value words (repeatable); keys:\n"
            "                    id level w0 w1 w2 vx vy omega dx dy dphi kick kick_speed dribbler\n"
            "                    stop_on_ball amp_x amp_y period_x period_y phase start_x end_x start_y\n"
            "                    end_y periods rotation track=kind:length:direction:end_phi:start_phi:width:speed:chain\n"
            "  --rate HZ         publications per second (default 50)\n"
            "  --duration S      how long (default 1; 0 = publish once)\n"
            "  --sweep KEY=STEP  publication k adds k*STEP to KEY of every command\n"
            "  --source NAME     agent name in the message (default radio-cmd)\n"
            "  --log FILE        every published command, one line each\n"
            "  --status          print every STATUS heard\n"
            "  --wait-status 'id=0 level=4 team=0': exit 0 once such a STATUS is heard after the\n"
            "                    first publication, else exit 3 at the end\n"
            "  --lcm-url URL\n");
}

static void on_status(void *ctx, const char *ch, const void *msg, int64_t recv_utime)
{
    (void)ch;
    (void)recv_utime;
    cmd_app_t *a = ctx;
    const xb_robot_status_t *s = msg;
    a->statuses++;
    if (a->print_status)
        printf("status team=%d id=%d level=%d watchdog=%d ball=%d busy=%d battery=%.1f accepted=%d rejected=%d "
               "wheel=%.2f,%.2f,%.2f utime=%lld\n",
               s->team, s->id, s->level, s->watchdog, s->ball, s->busy, s->battery, s->accepted, s->rejected,
               s->wheel_speed[0], s->wheel_speed[1], s->wheel_speed[2], (long long)s->utime);
    if (a->have_want && cmdp_status_matches(&a->want, s))
        a->matched = true;
}

static int parse(int argc, char **argv, cmd_app_t *a, const char **url)
{
    static const struct option opts[] = {
        {"channel", required_argument, 0, 'c'}, {"team", required_argument, 0, 't'},
        {"cmd", required_argument, 0, 'm'},     {"rate", required_argument, 0, 'r'},
        {"duration", required_argument, 0, 'd'}, {"sweep", required_argument, 0, 's'},
        {"source", required_argument, 0, 'S'},  {"log", required_argument, 0, 'L'},
        {"status", no_argument, 0, 'p'},        {"wait-status", required_argument, 0, 'w'},
        {"lcm-url", required_argument, 0, 'u'}, {"help", no_argument, 0, 'h'}, {0, 0, 0, 0},
    };
    a->rate = 50;
    a->duration = 1;
    a->source = "radio-cmd";
    a->team = -1;
    char err[200];
    int c;
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case 'c': a->channel = optarg; break;
        case 't': a->team = !strcmp(optarg, "YELLOW") ? 0 : !strcmp(optarg, "BLUE") ? 1 : -1; break;
        case 'm':
            if (a->n == CMDP_MAX || cmdp_parse_command(optarg, &a->cmd[a->n], a->track[a->n], err, sizeof err)) {
                fprintf(stderr, "radio-cmd: --cmd '%s': %s\n", optarg, a->n == CMDP_MAX ? "too many" : err);
                return -1;
            }
            a->n++;
            break;
        case 'r': a->rate = atof(optarg); break;
        case 'd': a->duration = atof(optarg); break;
        case 's':
            if (sscanf(optarg, "%31[^=]=%lf", a->sweep_key, &a->sweep_step) != 2) {
                fprintf(stderr, "radio-cmd: --sweep wants KEY=STEP\n");
                return -1;
            }
            break;
        case 'S': a->source = optarg; break;
        case 'L': a->log_path = optarg; break;
        case 'p': a->print_status = true; break;
        case 'w':
            if (cmdp_parse_status_match(optarg, &a->want, err, sizeof err)) {
                fprintf(stderr, "radio-cmd: --wait-status '%s': %s\n", optarg, err);
                return -1;
            }
            a->have_want = true;
            break;
        case 'u': *url = optarg; break;
        case 'h': usage(stdout); exit(0);
        default: usage(stderr); return -1;
        }
    }
    if (!a->channel || a->team < 0 || a->n == 0 || !(a->rate > 0) || optind != argc) {
        usage(stderr);
        return -1;
    }
    return 0;
}

static void publish(cmd_app_t *a, xb_proc_t *p, int64_t k)
{
    xb_robot_command_t cmds[CMDP_MAX];
    memcpy(cmds, a->cmd, sizeof cmds[0] * (size_t)a->n);
    for (int i = 0; i < a->n; i++)
        if (a->sweep_key[0])
            cmdp_command_add(&cmds[i], a->sweep_key, a->sweep_step * (double)k);
    xb_robot_cmd_t m = {.utime = xb_now_utime(), .seq = k, .team = (int8_t)a->team, .source = (char *)a->source,
                        .num_commands = a->n, .commands = cmds};
    xb_robot_cmd_t_publish(p->lcm, a->channel, &m);
    for (int i = 0; a->log && i < a->n; i++)
        cmdp_log_command(a->log, k, &cmds[i]);
}

static void run(cmd_app_t *a, xb_proc_t *p)
{
    int fd = lcm_get_fileno(p->lcm);
    int64_t period = (int64_t)(1e6 / a->rate), start = xb_now_utime(), next = start;
    int64_t end = start + (int64_t)(a->duration * 1e6), k = 0;
    while (!xb_proc_stopping() && !(a->matched && a->have_want)) {
        int64_t now = xb_now_utime();
        if (now >= next) {
            if (k > 0 && now > end)
                break;
            publish(a, p, k++);
            next += period;
        }
        int64_t wait = next - xb_now_utime();
        struct timeval tv = {(time_t)(wait > 0 ? wait / 1000000 : 0), (suseconds_t)(wait > 0 ? wait % 1000000 : 0)};
        fd_set fds;
        FD_ZERO(&fds);
        FD_SET(fd, &fds);
        if (select(fd + 1, &fds, NULL, NULL, &tv) > 0)
            lcm_handle(p->lcm);
    }
    fprintf(stderr, "radio-cmd: %s: published %lld, heard %lld STATUS\n", a->channel, (long long)k,
            (long long)a->statuses);
}

int main(int argc, char **argv)
{
    static cmd_app_t a;
    const char *url = NULL;
    if (parse(argc, argv, &a, &url))
        return 2;
    if (a.log_path && !(a.log = fopen(a.log_path, "w"))) {
        fprintf(stderr, "radio-cmd: cannot write %s\n", a.log_path);
        return 1;
    }
    xb_proc_t p;
    if (xb_proc_init(&p, "radio-cmd", url))
        return 1;
    if (xb_proc_subscribe(&p, "STATUS", XB_MSG(robot_status_t), on_status, &a)) {
        xb_proc_destroy(&p);
        return 1;
    }
    setvbuf(stdout, NULL, _IOLBF, 0);
    run(&a, &p);
    if (a.log)
        fclose(a.log);
    xb_proc_destroy(&p);
    return a.have_want && !a.matched ? 3 : 0;
}
