/* referee: the automatic referee of a simulated match (docs/referee.md).
 * In: OBJECTS (the world, answered each frame), SIM_TRUTH (contacts),
 * USER_REFEREE (a person's commands).  Out: REFEREE on every change and at
 * 10 Hz, SIM_CONTROL (the simulator places the ball for a restart). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "referee.h"
#include "xb_objects_t.h"
#include "xb_params.h"
#include "xb_msg.h"
#include "xb_msg_types.h"
#include "xb_proc.h"
#include "xb_referee_t.h"
#include "xb_sim_control_t.h"
#include "xb_sim_truth_t.h"
#include "xb_user_cmd_t.h"

#define MAX_QUEUED_CONTACTS 64

typedef struct {
    xb_proc_t proc;
    referee_t ref;
    /* simulator contacts, applied with the next OBJECTS frame (the order of the
     * two channels' arrival then does not change a decision) */
    xb_sim_contact_t queued[MAX_QUEUED_CONTACTS];
    int num_queued;
    bool sim_contacts;
    int64_t seq, control_seq, last_publish;
    char last_reason[160];
} referee_proc_t;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: referee [OPTIONS]\n"
            "The automatic referee of a simulated match: REFEREE on every change and at 10 Hz.\n\n"
            "  --field FILE         field config (default config/field-ssl2008.cfg)\n"
            "  --config FILE        referee settings over the defaults (procs/referee/referee.cfg)\n"
            "  --half S             length of a half, s (default 300)\n"
            "  --break S            half-time break, s (default 10)\n"
            "  --yellow NAME, --blue NAME   team names\n"
            "  --keeper-yellow N, --keeper-blue N   keeper ids (default 0)\n"
            "  --robots N           robots allowed per team (default 11)\n"
            "  --first-kickoff yellow|blue  (default yellow)\n"
            "  --contacts objects|sim|both  where robot crashes come from (default objects;\n"
            "                       sim = SIM_TRUTH contacts)\n"
            "  --placement sim|team ball placement by the simulator (SIM_CONTROL) or the team\n"
            "  --halt               start halted; a person resumes (referee-cmd resume)\n"
            "  --force-start        the ball is in play from the first frame (free play, tests)\n"
            "  --lcm-url URL        LCM provider (default $LCM_DEFAULT_URL)\n"
            XB_PROC_TIME_USAGE
            "  --help\n\n"
            "A person commands it on USER_REFEREE (user_cmd_t, kind REFEREE, name = the command):\n"
            "  halt | stop | resume | force-start | normal-start | kickoff TEAM | free TEAM [X Y]\n"
            "  | penalty TEAM | place TEAM X Y | goal TEAM      (referee-cmd sends them)\n");
}

static void publish(referee_proc_t *rp, int64_t now)
{
    xb_referee_t m;
    xb_referee_team_t teams[2];
    referee_message(&rp->ref, &m, teams);
    m.utime = now;
    m.seq = rp->seq++;
    xb_proc_publish(&rp->proc, "REFEREE", XB_MSG(referee_t), &m);
    rp->last_publish = now;
    rp->ref.changed = false;
    if (strcmp(rp->ref.reason, rp->last_reason)) {
        fprintf(stderr, "referee: %d:%d %s\n", rp->ref.score[0], rp->ref.score[1], rp->ref.reason);
        snprintf(rp->last_reason, sizeof rp->last_reason, "%s", rp->ref.reason);
    }
}

static void publish_placement(referee_proc_t *rp, int64_t now)
{
    if (!rp->ref.place_ball)
        return;
    rp->ref.place_ball = false;
    xb_sim_control_t c = {.utime = now, .seq = rp->control_seq++, .num_robots = 0, .robots = NULL,
                          .ball_valid = true, .ball_x = rp->ref.place_x, .ball_y = rp->ref.place_y,
                          .ball_z = rp->ref.cfg.field.ball_radius};
    xb_proc_publish(&rp->proc, "SIM_CONTROL", XB_MSG(sim_control_t), &c);
}

static void on_objects(void *user, const char *channel, const void *m, int64_t recv_utime)
{
    (void)channel, (void)recv_utime;
    referee_proc_t *rp = user;
    const xb_objects_t *msg = m;
    int dropped = referee_frame(&rp->ref, msg);
    for (int i = 0; i < rp->num_queued; i++) {
        const xb_sim_contact_t *c = &rp->queued[i];
        referee_contact(&rp->ref, c->team_a, c->id_a, c->team_b, c->id_b, c->rel_speed, c->x, c->y);
    }
    rp->num_queued = 0;
    if (dropped)
        xb_proc_bad_input(&rp->proc, "OBJECTS: %d robots/ball with bad values ignored", dropped);
    int64_t now = xb_proc_now(&rp->proc);
    publish_placement(rp, now);
    if (rp->ref.changed)
        publish(rp, now);
    xb_proc_answered(&rp->proc, msg->frame_utime);
}

static void on_truth(void *user, const char *channel, const void *m, int64_t recv_utime)
{
    (void)channel, (void)recv_utime;
    referee_proc_t *rp = user;
    const xb_sim_truth_t *msg = m;
    if (!rp->sim_contacts)
        return;
    for (int i = 0; i < msg->num_contacts; i++) {
        const xb_sim_contact_t *c = &msg->contacts[i];
        if (c->kind != XB_SIM_CONTACT_T_KIND_ROBOT_ROBOT)
            continue;
        if (rp->num_queued == MAX_QUEUED_CONTACTS) {
            xb_proc_bad_input(&rp->proc, "SIM_TRUTH: more than %d contacts between two frames", MAX_QUEUED_CONTACTS);
            break;
        }
        rp->queued[rp->num_queued++] = *c;
    }
}

static void on_user(void *user, const char *channel, const void *m, int64_t recv_utime)
{
    (void)channel, (void)recv_utime;
    referee_proc_t *rp = user;
    const xb_user_cmd_t *msg = m;
    if (msg->kind != XB_USER_CMD_T_KIND_REFEREE) {
        xb_proc_bad_input(&rp->proc, "USER_REFEREE: kind %d is not REFEREE", msg->kind);
        return;
    }
    char err[200];
    if (referee_manual(&rp->ref, msg->name, err, sizeof err)) {
        xb_proc_bad_input(&rp->proc, "USER_REFEREE: %s", err);
        return;
    }
    int64_t now = xb_proc_now(&rp->proc);
    publish_placement(rp, now);
    publish(rp, now);
}

static void on_tick(void *ctx, int64_t now)
{
    referee_proc_t *rp = ctx;
    if (now - rp->last_publish >= 95000)
        publish(rp, now);
}

static int parse_team(const char *s)
{
    return !strcasecmp(s, "yellow") ? 0 : !strcasecmp(s, "blue") ? 1 : -1;
}

static int parse_int(const char *s, int lo, int hi, int *out)
{
    char *e;
    long v = strtol(s, &e, 10);
    if (*e || v < lo || v > hi)
        return -1;
    *out = (int)v;
    return 0;
}

int main(int argc, char **argv)
{
    static referee_proc_t rp;
    const char *url = NULL, *config = NULL, *contacts = "objects", *placement = "sim";
    char field_path[512], err[300];
    snprintf(field_path, sizeof field_path, "%s/field-ssl2008.cfg", xb_config_dir());
    const char *names[2] = {"YELLOW", "BLUE"};
    int keeper[2] = {0, 0}, robots = 11, first = 0, halt = 0, force = 0;
    double half = -1, brk = -1;
    static const struct option opts[] = {
        {"field", required_argument, 0, 'f'},  {"config", required_argument, 0, 'c'},
        {"half", required_argument, 0, 'H'},   {"break", required_argument, 0, 'B'},
        {"yellow", required_argument, 0, 'y'}, {"blue", required_argument, 0, 'b'},
        {"keeper-yellow", required_argument, 0, 'K'}, {"keeper-blue", required_argument, 0, 'k'},
        {"robots", required_argument, 0, 'n'}, {"first-kickoff", required_argument, 0, 'F'},
        {"contacts", required_argument, 0, 'C'}, {"placement", required_argument, 0, 'P'},
        {"halt", no_argument, 0, 'h'},         {"force-start", no_argument, 0, 'S'},
        {"lcm-url", required_argument, 0, 'u'},
        {"help", no_argument, 0, '?'},         XB_PROC_TIME_LONGOPTS,
        {0, 0, 0, 0}};
    int o, li = 0;
    while ((o = getopt_long(argc, argv, "", opts, &li)) != -1) {
        char *e = NULL;
        switch (o) {
        case 'f': snprintf(field_path, sizeof field_path, "%s", optarg); break;
        case 'c': config = optarg; break;
        case 'H': half = strtod(optarg, &e); if (*e || !(half > 0 && half <= 7200)) goto bad; break;
        case 'B': brk = strtod(optarg, &e); if (*e || !(brk >= 0 && brk <= 3600)) goto bad; break;
        case 'y': names[0] = optarg; break;
        case 'b': names[1] = optarg; break;
        case 'K': if (parse_int(optarg, 0, 15, &keeper[0])) goto bad; break;
        case 'k': if (parse_int(optarg, 0, 15, &keeper[1])) goto bad; break;
        case 'n': if (parse_int(optarg, 1, 16, &robots)) goto bad; break;
        case 'F': if ((first = parse_team(optarg)) < 0) goto bad; break;
        case 'C': contacts = optarg; if (strcmp(contacts, "objects") && strcmp(contacts, "sim") && strcmp(contacts, "both")) goto bad; break;
        case 'P': placement = optarg; if (strcmp(placement, "sim") && strcmp(placement, "team")) goto bad; break;
        case 'h': halt = 1; break;
        case 'S': force = 1; break;
        case 'u': url = optarg; break;
        case '?':
            if (optind > 0 && argv[optind - 1] && !strcmp(argv[optind - 1], "--help")) {
                usage(stdout);
                return 0;
            }
            usage(stderr);
            return 2;
        default: {
            int t = xb_proc_time_option(o, optarg);
            if (t > 0)
                break;
            if (t == 0)
                usage(stderr);
            return 2;
        }
        }
        continue;
    bad:
        fprintf(stderr, "referee: bad value '%s' for --%s (see --help)\n", optarg, opts[li].name);
        return 2;
    }
    if (optind < argc) {
        fprintf(stderr, "referee: unexpected argument '%s' (see --help)\n", argv[optind]);
        return 2;
    }
    xb_field_params_t field;
    xb_camera_params_t cam;
    if (xb_load_field_params(field_path, &field, &cam, err, sizeof err)) {
        fprintf(stderr, "referee: %s\n", err);
        return 1;
    }
    referee_config_t cfg;
    referee_config_default(&cfg, &field);
    if (config && referee_config_load(&cfg, config, err, sizeof err)) {
        fprintf(stderr, "referee: %s\n", err);
        return 1;
    }
    for (int k = 0; k < 2; k++) {
        snprintf(cfg.team_name[k], sizeof cfg.team_name[k], "%s", names[k]);
        cfg.keeper[k] = keeper[k];
    }
    cfg.max_bots = robots;
    cfg.first_kickoff = first;
    if (half > 0)
        cfg.half_s = half;
    if (brk >= 0)
        cfg.break_s = brk;
    cfg.contacts_from_objects = strcmp(contacts, "sim") != 0;
    cfg.placement_by_team = !strcmp(placement, "team");
    rp.sim_contacts = strcmp(contacts, "objects") != 0;
    referee_init(&rp.ref, &cfg);
    if (halt)
        referee_manual(&rp.ref, "halt", err, sizeof err);
    else if (force)
        referee_manual(&rp.ref, "force-start", err, sizeof err);
    if (xb_proc_init(&rp.proc, "referee", url))
        return 1;
    if (xb_proc_subscribe(&rp.proc, "OBJECTS", XB_MSG(objects_t), on_objects, &rp) ||
        xb_proc_subscribe(&rp.proc, "SIM_TRUTH", XB_MSG(sim_truth_t), on_truth, &rp) ||
        xb_proc_subscribe(&rp.proc, "USER_REFEREE", XB_MSG(user_cmd_t), on_user, &rp)) {
        xb_proc_destroy(&rp.proc);
        return 1;
    }
    xb_proc_add_timer(&rp.proc, 0.1, on_tick, &rp);
    xb_proc_lockstep_join(&rp.proc, "OBJECTS", "REFEREE,SIM_CONTROL");
    int rc = xb_proc_run(&rp.proc);
    xb_proc_destroy(&rp.proc);
    return rc;
}
