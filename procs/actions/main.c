/* actions: the action layer as a process (thesis §4.7, docs/actions.md).
 * One per team, or per robot group with --ids.  Subscribes OBJECTS,
 * ACTIONS_<team>, USER_<team>, PATHS; answers every OBJECTS at once with
 * COMMANDS_<team> (frame_utime set), ACTION_STATE_<team> and, every
 * paths_every frames, the planned paths on PATHS; its formations
 * (docs/formations.md) on FORMATION_<team> at 10 Hz and on change. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "act_core.h"
#include "act_sync.h"
#include "formation_set.h"
#include "xb_msg_types.h"
#include "xb_proc.h"

typedef struct {
    xb_proc_t proc;
    act_core_t core;
    fm_set_t formations;
    char ch_actions[48], ch_user[48], ch_cmd[48], ch_state[48], ch_formation[48];
    act_sync_t sync;
    xb_objects_t *pending; /* OBJECTS waiting for regie's ACTIONS of its frame (act_sync.h) */
} app_t;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: actions --team YELLOW|BLUE [options]\n"
            "The action layer (docs/actions.md): turns the actions on ACTIONS_<team> (and USER_<team>)\n"
            "into COMMANDS_<team>, once per OBJECTS frame, with the planner and collision checks.\n"
            "  --team T        YELLOW or BLUE (required)\n"
            "  --ids LIST      the robots of this process, e.g. 0,1,2 or 0-5 (default all 16)\n"
            "  --config FILE   parameters (default config/actions.cfg)\n"
            "  --planner P     bangbang (default) or catalogue: overrides the config\n"
            "  --name NAME     process name on PROC_STATUS and robot_cmd_t.source (default actions-<team>)\n"
            "  --formations DIR where the formation files are that USER_<team> names (default config/formations)\n"
            "  --lcm-url URL   LCM provider (default LCM_DEFAULT_URL)\n"
            XB_PROC_TIME_USAGE
            "  --help          this text\n"
            "In: OBJECTS, ACTIONS_<team>, USER_<team>, PATHS.  Out: COMMANDS_<team>, ACTION_STATE_<team>, PATHS,\n"
            "FORMATION_<team>, PROC_STATUS.\n");
}

static int parse_ids(const char *s, uint16_t *mask)
{
    *mask = 0;
    while (*s) {
        char *end;
        long a = strtol(s, &end, 10), b = a;
        if (end == s)
            return -1;
        s = end;
        if (*s == '-') {
            b = strtol(s + 1, &end, 10);
            if (end == s + 1)
                return -1;
            s = end;
        }
        if (a < 0 || b > 15 || a > b)
            return -1;
        for (long i = a; i <= b; i++)
            *mask |= (uint16_t)(1u << i);
        if (*s == ',')
            s++;
        else if (*s)
            return -1;
    }
    return *mask ? 0 : -1;
}

static void on_report(void *ctx, const char *msg)
{
    app_t *a = ctx;
    xb_proc_bad_input(&a->proc, "%s", msg);
}

/* One frame: commands, action state, planned paths, then the answer. */
static void answer(app_t *a, const xb_objects_t *m)
{
    act_output_t out;
    act_core_on_objects(&a->core, m, xb_proc_now(&a->proc), &out);
    xb_proc_publish(&a->proc, a->ch_cmd, XB_MSG(robot_cmd_t), &out.cmd);
    xb_proc_publish(&a->proc, a->ch_state, XB_MSG(action_state_t), &out.state);
    if (out.paths_due && out.paths.num_paths > 0)
        xb_proc_publish(&a->proc, "PATHS", XB_MSG(paths_t), &out.paths);
    xb_formation_t f;
    for (int k = 0; k < FM_SET_MAX; k++)
        if (fm_set_message(&a->formations, k, xb_proc_now(&a->proc), false, &f))
            xb_proc_publish(&a->proc, a->ch_formation, XB_MSG(formation_t), &f);
    xb_proc_answered(&a->proc, m->frame_utime);
}

static void answer_pending(app_t *a)
{
    if (!a->pending)
        return;
    answer(a, a->pending);
    xb_objects_t_destroy(a->pending);
    a->pending = NULL;
}

static void on_objects(void *ctx, const char *ch, const void *msg, int64_t recv)
{
    (void)ch, (void)recv;
    app_t *a = ctx;
    const xb_objects_t *m = msg;
    answer_pending(a); /* a newer frame lets the held one go */
    if (act_sync_ready(&a->sync, m->frame_utime, xb_proc_now(&a->proc)))
        answer(a, m);
    else
        a->pending = xb_objects_t_copy(m);
}

static void on_actions(void *ctx, const char *ch, const void *msg, int64_t recv)
{
    (void)ch, (void)recv;
    app_t *a = ctx;
    const xb_action_cmd_t *m = msg;
    act_core_on_actions(&a->core, m);
    act_sync_actions(&a->sync, m->frame_utime, xb_proc_now(&a->proc));
    if (a->pending && act_sync_ready(&a->sync, a->pending->frame_utime, xb_proc_now(&a->proc)))
        answer_pending(a);
}

static void on_user(void *ctx, const char *ch, const void *msg, int64_t recv)
{
    (void)ch, (void)recv;
    app_t *a = ctx;
    act_core_on_user(&a->core, msg);
}

static void on_paths(void *ctx, const char *ch, const void *msg, int64_t recv)
{
    (void)ch, (void)recv;
    app_t *a = ctx;
    act_core_on_paths(&a->core, msg);
}

int main(int argc, char **argv)
{
    enum { TEAM = 1, IDS, CONFIG, PLANNER, NAME, URL, FORMATIONS, HELP };
    static const struct option opts[] = {{"team", required_argument, 0, TEAM},    {"ids", required_argument, 0, IDS},
                                         {"config", required_argument, 0, CONFIG}, {"planner", required_argument, 0, PLANNER},
                                         {"name", required_argument, 0, NAME},    {"lcm-url", required_argument, 0, URL},
                                         {"formations", required_argument, 0, FORMATIONS},
                                         {"help", no_argument, 0, HELP},          XB_PROC_TIME_LONGOPTS,
                                         {0, 0, 0, 0}};
    int team = -1, c;
    uint16_t ids = 0xFFFF;
    const char *config = NULL, *planner = NULL, *name = NULL, *url = NULL, *formations = NULL;
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case TEAM:
            team = strcasecmp(optarg, "YELLOW") == 0 ? 0 : strcasecmp(optarg, "BLUE") == 0 ? 1 : -2;
            break;
        case IDS:
            if (parse_ids(optarg, &ids)) {
                fprintf(stderr, "actions: bad --ids '%s' (e.g. 0,1,2 or 0-5, ids 0..15)\n", optarg);
                return 2;
            }
            break;
        case CONFIG: config = optarg; break;
        case PLANNER: planner = optarg; break;
        case NAME: name = optarg; break;
        case URL: url = optarg; break;
        case FORMATIONS: formations = optarg; break;
        case HELP: usage(stdout); return 0;
        default:
            if (xb_proc_time_option(c, optarg) > 0)
                break;
            usage(stderr);
            return 2;
        }
    }
    if (team < 0 || optind < argc) {
        fprintf(stderr, team == -2 ? "actions: --team must be YELLOW or BLUE\n" : "actions: --team YELLOW|BLUE is required\n");
        usage(stderr);
        return 2;
    }
    char def_config[512], err[512];
    snprintf(def_config, sizeof def_config, "%s/actions.cfg", xb_config_dir());
    act_config_t cfg;
    if (act_config_load(config ? config : def_config, &cfg, err, sizeof err)) {
        fprintf(stderr, "actions: %s\n", err);
        return 1;
    }
    if (planner) {
        if (strcmp(planner, "bangbang") && strcmp(planner, "catalogue")) {
            fprintf(stderr, "actions: --planner must be bangbang or catalogue\n");
            return 2;
        }
        cfg.planner = strcmp(planner, "catalogue") == 0 ? ACT_PLANNER_CATALOGUE : ACT_PLANNER_BANGBANG;
    }
    static app_t a; /* large (the planner's tables): not on the stack */
    const char *tn = team ? "BLUE" : "YELLOW";
    char pname[64];
    snprintf(pname, sizeof pname, "%s", name ? name : "");
    if (!name)
        snprintf(pname, sizeof pname, "actions-%s", tn);
    if (xb_proc_init(&a.proc, pname, url))
        return 1;
    act_core_init(&a.core, &cfg, team, ids, pname, on_report, &a);
    fm_set_init(&a.formations, team);
    if (formations)
        snprintf(a.formations.dir, sizeof a.formations.dir, "%s", formations);
    else
        snprintf(a.formations.dir, sizeof a.formations.dir, "%s/formations", xb_config_dir());
    a.core.formations = &a.formations;
    snprintf(a.ch_actions, sizeof a.ch_actions, "ACTIONS_%s", tn);
    snprintf(a.ch_user, sizeof a.ch_user, "USER_%s", tn);
    snprintf(a.ch_cmd, sizeof a.ch_cmd, "COMMANDS_%s", tn);
    snprintf(a.ch_state, sizeof a.ch_state, "ACTION_STATE_%s", tn);
    snprintf(a.ch_formation, sizeof a.ch_formation, "FORMATION_%s", tn);
    if (xb_proc_subscribe(&a.proc, "OBJECTS", XB_MSG(objects_t), on_objects, &a) ||
        xb_proc_subscribe(&a.proc, a.ch_actions, XB_MSG(action_cmd_t), on_actions, &a) ||
        xb_proc_subscribe(&a.proc, a.ch_user, XB_MSG(user_cmd_t), on_user, &a) ||
        xb_proc_subscribe(&a.proc, "PATHS", XB_MSG(paths_t), on_paths, &a)) {
        fm_set_free(&a.formations);
        act_core_free(&a.core);
        xb_proc_destroy(&a.proc);
        return 1;
    }
    char publishes[160];
    snprintf(publishes, sizeof publishes, "%s,%s,PATHS", a.ch_cmd, a.ch_state);
    xb_proc_lockstep_join(&a.proc, "OBJECTS", publishes);
    fprintf(stderr, "%s: robots 0x%04x, planner %s, config %s\n", pname, ids,
            cfg.planner == ACT_PLANNER_CATALOGUE ? "catalogue" : "bangbang", config ? config : def_config);
    const int rc = xb_proc_run(&a.proc);
    if (a.pending)
        xb_objects_t_destroy(a.pending);
    fm_set_free(&a.formations);
    act_core_free(&a.core);
    xb_proc_destroy(&a.proc);
    return rc ? 1 : 0;
}
