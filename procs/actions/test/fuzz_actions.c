/* libFuzzer target: any bytes as a sequence of the actions process's inputs
 * — OBJECTS, ACTIONS_YELLOW, USER_YELLOW, PATHS — through the checked decoder
 * with finite values (as the harness hands them over, fuzz_records.h) into
 * the action core with the shipped config/actions.cfg, a frame answered
 * after each OBJECTS.  Every command must carry finite numbers; no crash, no
 * sanitizer report. */
#include <math.h>
#include <stdint.h>

#include "act_core.h"
#include "fuzz_records.h"
#include "xb_msg_types.h"

static void ignore(void *ctx, const char *msg) { (void)ctx, (void)msg; }

static void check_commands(const xb_robot_cmd_t *m)
{
    for (int i = 0; i < m->num_commands; i++) {
        const xb_robot_command_t *c = &m->commands[i];
        must(isfinite(c->vx) && isfinite(c->vy) && isfinite(c->omega));
        must(!c->pose_valid || (isfinite(c->pose_x) && isfinite(c->pose_y) && isfinite(c->pose_phi)));
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static act_config_t cfg;
    static act_core_t core; /* large (the planner's tables) */
    static int loaded;
    if (!loaded++) {
        char err[512];
        must(act_config_load(XB_SOURCE_CONFIG_DIR "/actions.cfg", &cfg, err, sizeof err) == 0);
    }
    act_core_init(&core, &cfg, 0, 0xffff, "fuzz", ignore, NULL);
    int64_t now = 1000000000;
    /* records: a kind byte (which input), then a message record */
    for (size_t at = 0; at < size; now += 20000) {
        int kind = data[at++] % 4;
        union {
            xb_objects_t objects;
            xb_action_cmd_t actions;
            xb_user_cmd_t user;
            xb_paths_t paths;
        } m;
        const xb_msg_type_t *t = kind == 0 ? &xb_msg_objects_t : kind == 1 ? &xb_msg_action_cmd_t
                                 : kind == 2 ? &xb_msg_user_cmd_t : &xb_msg_paths_t;
        int got = fuzz_next_msg(t, data, size, &at, &m);
        if (got < 0)
            break;
        if (got > 0)
            continue;
        if (kind == 0) {
            act_output_t out;
            act_core_on_objects(&core, &m.objects, now, &out);
            check_commands(&out.cmd);
        } else if (kind == 1) {
            must(act_core_on_actions(&core, &m.actions) >= 0);
        } else if (kind == 2) {
            act_core_on_user(&core, &m.user);
        } else {
            act_core_on_paths(&core, &m.paths);
        }
        xb_msg_free(t, &m);
    }
    act_core_free(&core);
    return 0;
}
