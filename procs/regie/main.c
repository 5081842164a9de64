/* regie: the team level of one team (docs/regie.md).  In: OBJECTS (answered
 * each frame), REFEREE, USER_<team>.  Out: ACTIONS_<team> every OBJECTS frame
 * (frame_utime set; else on change and at 10 Hz), REGIE_STATE_<team> (play,
 * stance, roles, why) on change and at 10 Hz. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "regie.h"
#include "xb_params.h"
#include "xb_msg.h"
#include "xb_msg_types.h"
#include "xb_proc.h"

typedef struct {
    xb_proc_t proc;
    team_config_t team_cfg;
    regie_t regie;
    char channel[32], state_channel[40], source[64];
    int64_t seq, state_seq, last_actions, last_state;
    xb_robot_action_t sent[REGIE_MAX_ROBOTS];
    double sent_params[REGIE_MAX_ROBOTS][REGIE_MAX_PARAMS];
    int num_sent;
    char last_play[64];
} regie_proc_t;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: regie --team YELLOW|BLUE [OPTIONS]\n"
            "The team level: plays, roles (Hungarian assignment), strategy agent; ACTIONS_<team>.\n\n"
            "  --team YELLOW|BLUE   the team this regie plays for\n"
            "  --config FILE        team file: plays and strategy (default config/teams/bold.cfg)\n"
            "  --field FILE         field config (default config/field-ssl2008.cfg)\n"
            "  --robot FILE         robot config for the radius (default config/robot-lukas.cfg)\n"
            "  --name NAME          source name in ACTIONS (default regie-<team>)\n"
            "  --list               print the plays of the team file and exit\n"
            "  --lcm-url URL        LCM provider (default $LCM_DEFAULT_URL)\n"
            XB_PROC_TIME_USAGE
            "  --help\n\n"
            "A person pins a play with USER_<team> (kind REGIE, name = the play; \"auto\" releases).\n");
}

static void copy_sent(regie_proc_t *rp)
{
    const regie_t *g = &rp->regie;
    rp->num_sent = g->num_actions;
    for (int i = 0; i < g->num_actions; i++) {
        rp->sent[i] = g->actions[i];
        memcpy(rp->sent_params[i], g->params[i], sizeof rp->sent_params[i]);
        rp->sent[i].params = rp->sent_params[i];
    }
}

static void publish(regie_proc_t *rp, int64_t now)
{
    regie_t *g = &rp->regie;
    int64_t t = g->now;
    /* A frame-driven decision goes out every frame: actions waits for the
     * ACTIONS of each OBJECTS frame before it answers (docs/DEVELOPING.md
     * "Lockstep"), so a frame without them would stall it. */
    if (g->frame_utime > 0 || regie_actions_differ(g->actions, g->num_actions, rp->sent, rp->num_sent) ||
        t - rp->last_actions >= 100000) {
        xb_action_cmd_t m;
        regie_action_msg(g, &m);
        m.utime = now, m.seq = rp->seq++, m.source = rp->source;
        xb_proc_publish(&rp->proc, rp->channel, XB_MSG(action_cmd_t), &m);
        rp->last_actions = t;
        copy_sent(rp);
    }
    if (g->state_changed || t - rp->last_state >= 100000) {
        xb_regie_state_t s;
        regie_state_msg(g, &s);
        s.utime = now, s.seq = rp->state_seq++;
        xb_proc_publish(&rp->proc, rp->state_channel, XB_MSG(regie_state_t), &s);
        rp->last_state = t;
        if (strcmp(s.play, rp->last_play)) {
            fprintf(stderr, "regie %s: play %s (%s)\n", rp->source, s.play, s.why);
            snprintf(rp->last_play, sizeof rp->last_play, "%s", s.play);
        }
    }
}

static void on_objects(void *user, const char *channel, const void *m, int64_t recv_utime)
{
    (void)channel, (void)recv_utime;
    regie_proc_t *rp = user;
    const xb_objects_t *msg = m;
    int dropped = regie_frame(&rp->regie, msg);
    if (dropped)
        xb_proc_bad_input(&rp->proc, "OBJECTS: %d robots/ball with bad values ignored", dropped);
    publish(rp, xb_proc_now(&rp->proc));
    xb_proc_answered(&rp->proc, msg->frame_utime);
}

static void on_referee(void *user, const char *channel, const void *m, int64_t recv_utime)
{
    (void)channel, (void)recv_utime;
    regie_proc_t *rp = user;
    regie_referee(&rp->regie, m);
}

static void on_user(void *user, const char *channel, const void *m, int64_t recv_utime)
{
    (void)recv_utime;
    regie_proc_t *rp = user;
    char err[200];
    if (regie_user(&rp->regie, m, err, sizeof err))
        xb_proc_bad_input(&rp->proc, "%s: %s", channel, err);
}

int main(int argc, char **argv)
{
    static regie_proc_t rp;
    const char *url = NULL, *name = NULL, *team_s = NULL;
    char config[512], field_path[512], robot_path[512], err[400];
    snprintf(config, sizeof config, "%s/teams/bold.cfg", xb_config_dir());
    snprintf(field_path, sizeof field_path, "%s/field-ssl2008.cfg", xb_config_dir());
    snprintf(robot_path, sizeof robot_path, "%s/robot-lukas.cfg", xb_config_dir());
    int list = 0;
    static const struct option opts[] = {
        {"team", required_argument, 0, 't'},  {"config", required_argument, 0, 'c'},
        {"field", required_argument, 0, 'f'}, {"robot", required_argument, 0, 'r'},
        {"name", required_argument, 0, 'n'},  {"list", no_argument, 0, 'L'},
        {"lcm-url", required_argument, 0, 'u'}, {"help", no_argument, 0, 'h'},
        XB_PROC_TIME_LONGOPTS,                {0, 0, 0, 0}};
    int o;
    while ((o = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (o) {
        case 't': team_s = optarg; break;
        case 'c': snprintf(config, sizeof config, "%s", optarg); break;
        case 'f': snprintf(field_path, sizeof field_path, "%s", optarg); break;
        case 'r': snprintf(robot_path, sizeof robot_path, "%s", optarg); break;
        case 'n': name = optarg; break;
        case 'L': list = 1; break;
        case 'u': url = optarg; break;
        case 'h': usage(stdout); return 0;
        default:
            if (xb_proc_time_option(o, optarg) > 0)
                break;
            usage(stderr);
            return 2;
        }
    }
    int team = !team_s ? (list ? 0 : -1) : !strcasecmp(team_s, "YELLOW") ? 0 : !strcasecmp(team_s, "BLUE") ? 1 : -1;
    if (team < 0 || optind < argc) {
        fprintf(stderr, "regie: --team YELLOW|BLUE is required (see --help)\n");
        return 2;
    }
    if (team_config_load(&rp.team_cfg, config, err, sizeof err)) {
        fprintf(stderr, "regie: %s\n", err);
        return 1;
    }
    if (list) {
        for (int i = 0; i < rp.team_cfg.book.count; i++) {
            const play_t *p = &rp.team_cfg.book.plays[i];
            printf("%-16s priority %-5g robots %d..%-2d %d roles  %s\n", p->name, p->priority, p->min_robots,
                   p->max_robots, p->num_roles, p->file);
        }
        team_config_free(&rp.team_cfg);
        return 0;
    }
    xb_field_params_t field;
    xb_camera_params_t cam;
    xb_robot_params_t robot;
    if (xb_load_field_params(field_path, &field, &cam, err, sizeof err) ||
        xb_load_robot_params(robot_path, &robot, err, sizeof err)) {
        fprintf(stderr, "regie: %s\n", err);
        team_config_free(&rp.team_cfg);
        return 1;
    }
    const char *tname = team ? "BLUE" : "YELLOW";
    snprintf(rp.channel, sizeof rp.channel, "ACTIONS_%s", tname);
    snprintf(rp.state_channel, sizeof rp.state_channel, "REGIE_STATE_%s", tname);
    snprintf(rp.source, sizeof rp.source, "%s", name ? name : team ? "regie-BLUE" : "regie-YELLOW");
    regie_init(&rp.regie, &rp.team_cfg, &field, robot.radius, team);
    if (xb_proc_init(&rp.proc, rp.source, url)) {
        team_config_free(&rp.team_cfg);
        return 1;
    }
    char user_channel[32];
    snprintf(user_channel, sizeof user_channel, "USER_%s", tname);
    if (xb_proc_subscribe(&rp.proc, "OBJECTS", XB_MSG(objects_t), on_objects, &rp) ||
        xb_proc_subscribe(&rp.proc, "REFEREE", XB_MSG(referee_t), on_referee, &rp) ||
        xb_proc_subscribe(&rp.proc, user_channel, XB_MSG(user_cmd_t), on_user, &rp)) {
        xb_proc_destroy(&rp.proc);
        team_config_free(&rp.team_cfg);
        return 1;
    }
    char publishes[80];
    snprintf(publishes, sizeof publishes, "%s,%s", rp.channel, rp.state_channel);
    xb_proc_lockstep_join(&rp.proc, "OBJECTS", publishes);
    int rc = xb_proc_run(&rp.proc);
    xb_proc_destroy(&rp.proc);
    team_config_free(&rp.team_cfg);
    return rc;
}
