/* control: manual control of one robot at any control level (§1.4, §4.4).
 * Publishes COMMANDS_<team> like an agent, so the radio treats it the same. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <termios.h>
#include <unistd.h>

#include "control_cmd.h"
#include "control_run.h"
#include "teleop.h"
#include "xb_objects_t.h"
#include "xb_msg_types.h"
#include "xb_opt.h"
#include "xb_proc.h"
#include "xb_robot_cmd_t.h"

typedef struct {
    xb_proc_t proc;
    int team, id;
    char source[64], channel[32];
    int64_t seq;
    script_t script;
    control_run_t run;
    teleop_t teleop;
    int use_teleop;
    int64_t end_utime;    /* 0 = none */
    double duration;      /* teleop: seconds from the first tick */
    double period_s;      /* the fallback timer's period */
    int64_t last_frame;   /* xb_proc_now of the newest OBJECTS, 0 = none yet */
    char last_step[160];
} control_t;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: control [OPTIONS] COMMAND...\n"
            "Sends one robot commands of any control level on COMMANDS_<team>.\n\n"
            "Commands (robot frame +x forward, +y left; V, rad/s, rad, m, m/s, s):\n"
            "  stop | voltage V1 V2 V3 | wheel-speed W1 W2 W3 | wheel-position P1 P2 P3\n"
            "  velocity VX VY OMEGA | position DX DY DPHI\n"
            "  lissajous AX AY TX TY [phase=R] [periods=N] [rotation=W]\n"
            "  circle DIAMETER PERIOD [rotation=W] [periods=N]     (rotation = pirouette)\n"
            "  track KIND LENGTH DIRECTION END_PHI [width=M] [start=R] [speed=V] [chain]\n"
            "        KIND: straight arc ellipse avoid-early avoid-late avoid-long dribble shot\n"
            "  kick [SPEED] | dribble on|off|auto\n"
            "  poses X,Y,PHI_DEG ...     drive to field poses in turn (needs OBJECTS)\n"
            "  script FILE               run a file of 'SECONDS COMMAND...' lines\n"
            "  teleop                    keyboard: w/s a/d q/e, space stop, k kick, f dribbler, x quit\n\n"
            "Options:\n"
            "  --team YELLOW|BLUE   team (default YELLOW)\n"
            "  --id N               robot id 0..15 (default 0)\n"
            "  --rate HZ            publication rate while no OBJECTS arrive (default 50); with\n"
            "                       OBJECTS it answers each frame at once, stamped with its frame_utime\n"
            "  --duration S         hold a single command S seconds (default until Ctrl-C);\n"
            "                       with poses: the timeout (default 60)\n"
            "  --lcm-url URL        LCM provider (default $LCM_DEFAULT_URL)\n"
            XB_PROC_TIME_USAGE
            "  --help\n");
}

static void publish(control_t *c, const xb_robot_command_t *cmd, int64_t now, int64_t frame_utime)
{
    xb_robot_command_t one = *cmd;
    one.id = (int8_t)c->id;
    xb_robot_cmd_t msg = {.utime = now, .seq = c->seq++, .team = (int8_t)c->team, .source = c->source,
                          .frame_utime = frame_utime, .num_commands = 1, .commands = &one};
    xb_proc_publish(&c->proc, c->channel, XB_MSG(robot_cmd_t), &msg);
}

/* One command for time now, answering frame_utime (0: from the timer). */
static void command(control_t *c, int64_t now, int64_t frame_utime)
{
    xb_robot_command_t cmd;
    if (c->use_teleop) {
        if (c->duration > 0 && !c->end_utime)
            c->end_utime = now + (int64_t)(c->duration * 1e6);
        teleop_command(&c->teleop, &cmd);
        control_run_attach_pose(&c->run, now, &cmd);
        publish(c, &cmd, now, frame_utime);
        if (c->teleop.quit || (c->end_utime && now >= c->end_utime))
            xb_proc_stop();
        return;
    }
    if (!control_run_tick(&c->run, now, &cmd)) {
        memset(&cmd, 0, sizeof cmd);
        cmd.level = XB_ROBOT_COMMAND_T_LEVEL_STOP;
        publish(c, &cmd, now, frame_utime);
        xb_proc_stop();
        return;
    }
    const char *d = control_run_describe(&c->run);
    if (strcmp(d, c->last_step)) {
        fprintf(stderr, "control: %s %d: %s\n", c->team ? "BLUE" : "YELLOW", c->id, d);
        snprintf(c->last_step, sizeof c->last_step, "%s", d);
    }
    publish(c, &cmd, now, frame_utime);
}

/* Frame-driven (DESIGN.md §8): each OBJECTS is answered at once. */
static void on_objects(void *user, const char *channel, const void *m, int64_t recv_utime)
{
    (void)recv_utime;
    control_t *c = user;
    const xb_objects_t *msg = m;
    int64_t now = xb_proc_now(&c->proc);
    char why[200];
    if (control_run_objects(&c->run, msg, c->team, c->id, now, why, sizeof why) < 0)
        xb_proc_bad_input(&c->proc, "%s: %s", channel, why);
    c->last_frame = now;
    /* Without the set's time yet (no CLOCK) a command could carry no time. */
    if (!xb_proc_stopping() && xb_proc_clock_running(&c->proc))
        command(c, now, msg->frame_utime);
    xb_proc_answered(&c->proc, msg->frame_utime);
}

/* The fallback: without OBJECTS for two periods, the timer commands. */
static void on_tick(void *ctx, int64_t now)
{
    control_t *c = ctx;
    if (c->last_frame && (double)(now - c->last_frame) < 2 * c->period_s * 1e6)
        return;
    if (!xb_proc_stopping())
        command(c, now, 0);
}

static void on_key(void *ctx, int fd)
{
    control_t *c = ctx;
    char key;
    if (read(fd, &key, 1) == 1)
        teleop_key(&c->teleop, key);
}

/* Builds the script from the command words; 0, or -1 after printing why. */
static int build_script(control_t *c, int argc, char **argv, double duration)
{
    char err[256];
    if (argc >= 1 && !strcmp(argv[0], "script")) {
        if (argc != 2 || script_load(argv[1], &c->script, err, sizeof err)) {
            fprintf(stderr, "control: %s\n", argc != 2 ? "'script' needs one FILE" : err);
            return -1;
        }
        return 0;
    }
    int poses = argc >= 1 && !strcmp(argv[0], "poses");
    double secs = duration > 0 ? duration : (poses ? 60.0 : 1e9);
    c->script.n = 1;
    if (script_parse_step(argc, argv, secs, &c->script.step[0], err, sizeof err)) {
        fprintf(stderr, "control: %s (see --help)\n", err);
        return -1;
    }
    return 0;
}

static int parse_team(const char *s)
{
    if (!strcasecmp(s, "YELLOW"))
        return 0;
    if (!strcasecmp(s, "BLUE"))
        return 1;
    return -1;
}

int main(int argc, char **argv)
{
    static control_t c;
    const char *url = NULL;
    double rate = 50, duration = 0;
    static const struct option opts[] = {{"team", required_argument, 0, 't'}, {"id", required_argument, 0, 'i'},
                                         {"rate", required_argument, 0, 'r'}, {"duration", required_argument, 0, 'd'},
                                         {"lcm-url", required_argument, 0, 'u'}, {"help", no_argument, 0, 'h'},
                                         XB_PROC_TIME_LONGOPTS, {0}};
    int o;
    while ((o = getopt_long(argc, argv, "+", opts, NULL)) != -1) {
        switch (o) {
        case 't':
            if ((c.team = parse_team(optarg)) < 0) {
                fprintf(stderr, "control: --team '%s' is neither YELLOW nor BLUE\n", optarg);
                return 1;
            }
            break;
        case 'i':
            if (xb_opt_int("control", "--id", optarg, 0, 15, &c.id))
                return 1;
            break;
        case 'r':
            if (xb_opt_double("control", "--rate", optarg, 0.1, 1000, &rate))
                return 1;
            break;
        case 'd':
            if (xb_opt_double("control", "--duration", optarg, 0, 1e7, &duration))
                return 1;
            break;
        case 'u': url = optarg; break;
        case 'h': usage(stdout); return 0;
        default:
            if (xb_proc_time_option(o, optarg) > 0)
                break;
            usage(stderr);
            return 2;
        }
    }
    if (c.team < 0 || c.id < 0 || c.id > 15 || rate <= 0 || optind >= argc) {
        fprintf(stderr, "control: need --team YELLOW|BLUE, --id 0..15, a positive --rate and a command\n");
        usage(stderr);
        return 2;
    }
    c.use_teleop = !strcmp(argv[optind], "teleop");
    if (!c.use_teleop && build_script(&c, argc - optind, argv + optind, duration))
        return 2;
    snprintf(c.channel, sizeof c.channel, "COMMANDS_%s", c.team ? "BLUE" : "YELLOW");
    /* The source is the process name, not a pid: a lockstep run's COMMANDS
     * are then the same bytes every time. */
    char name[64];
    snprintf(name, sizeof name, "control-%s-%d", c.team ? "blue" : "yellow", c.id);
    snprintf(c.source, sizeof c.source, "%s", name);
    if (xb_proc_init(&c.proc, name, url))
        return 1;
    control_run_init(&c.run, &c.script);
    teleop_init(&c.teleop);
    if (c.use_teleop)
        c.duration = duration;
    c.period_s = 1.0 / rate;
    if (xb_proc_subscribe(&c.proc, "OBJECTS", XB_MSG(objects_t), on_objects, &c)) {
        xb_proc_destroy(&c.proc);
        return 1;
    }
    xb_proc_lockstep_join(&c.proc, "OBJECTS", c.channel);
    xb_proc_add_timer(&c.proc, c.period_s, on_tick, &c);
    struct termios saved;
    int raw = c.use_teleop && isatty(0) && tcgetattr(0, &saved) == 0;
    if (raw) {
        struct termios t = saved;
        t.c_lflag &= (tcflag_t) ~(ICANON | ECHO);
        tcsetattr(0, TCSANOW, &t);
        fprintf(stderr, "control: teleop: w/s a/d q/e, space stop, k kick, f dribbler, x quit\n");
    }
    if (c.use_teleop)
        xb_proc_watch_fd(&c.proc, 0, on_key, &c);
    int rc = xb_proc_run(&c.proc);
    xb_robot_command_t stop = {.level = XB_ROBOT_COMMAND_T_LEVEL_STOP};
    publish(&c, &stop, xb_proc_now(&c.proc), 0); /* never leave a robot driving */
    if (raw)
        tcsetattr(0, TCSANOW, &saved);
    if (c.run.timeouts)
        fprintf(stderr, "control: %d pose step(s) ended by timeout\n", c.run.timeouts);
    xb_proc_destroy(&c.proc);
    return rc ? 1 : (c.run.timeouts ? 3 : 0);
}
