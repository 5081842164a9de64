/* Probe targets of the match processes (probe_targets.h): referee, regie,
 * actions, match-monitor and ssl-bridge.  The referee answers a person's
 * command on USER_REFEREE with a REFEREE message carrying it, actions every
 * OBJECTS frame with COMMANDS of that frame; regie, match-monitor and
 * ssl-bridge answer nothing on LCM that a single input decides at once
 * (regie publishes its state at most every 100 ms of frame time, ssl-bridge
 * sends UDP), so for them counting and survival are checked. */
#include <string.h>

#include "probe_msgs.h"
#include "xb_action_cmd_t.h"
#include "xb_msg_types.h"
#include "xb_paths_t.h"
#include "xb_referee_t.h"
#include "xb_regie_state_t.h"
#include "xb_robot_cmd_t.h"
#include "xb_sim_truth_t.h"
#include "xb_user_cmd_t.h"

#define ENCODE(T, m, buf, cap) xb_##T##_encode(buf, 0, cap, m)

int probe_referee(int64_t utime, int8_t command, uint8_t *buf, int cap)
{
    xb_referee_team_t team = {.name = "probe", .score = 0, .red_cards = 0, .yellow_cards = 0, .timeouts = 4,
                              .timeout_time = 300000000, .goalkeeper = 0, .max_allowed_bots = 11};
    xb_referee_t r = {.utime = utime, .stage = XB_REFEREE_T_STAGE_NORMAL_FIRST_HALF, .stage_time_left = 300000000,
                      .command = command, .command_counter = 1, .command_utime = utime, .yellow = team, .blue = team,
                      .next_command = -1, .event_team = -1, .event_robot = -1, .reason = "probe",
                      .action_time_left = -1};
    return ENCODE(referee_t, &r, buf, cap);
}

static int user_msg(int64_t utime, int8_t team, int8_t kind, const char *name, uint8_t *buf, int cap)
{
    int8_t ids[1] = {0};
    double px[1] = {0}, py[1] = {0};
    xb_user_cmd_t u = {.utime = utime, .team = team, .kind = kind, .num_ids = 1, .ids = ids, .num_points = 1,
                       .path_x = px, .path_y = py, .name = (char *)name};
    return ENCODE(user_cmd_t, &u, buf, cap);
}

int probe_sim_truth(int64_t utime, uint8_t *buf, int cap)
{
    xb_sim_robot_t r;
    memset(&r, 0, sizeof r);
    r.team = 0, r.id = 0, r.x = -0.5;
    xb_sim_contact_t c;
    memset(&c, 0, sizeof c);
    c.kind = XB_SIM_CONTACT_T_KIND_ROBOT_ROBOT, c.team_a = 0, c.id_a = 0, c.team_b = 1, c.id_b = 7, c.rel_speed = 0.1;
    xb_sim_truth_t t = {.utime = utime, .num_robots = 1, .robots = &r, .ball_x = 0.3, .ball_y = 0.1,
                        .ball_z = 0.0215, .num_contacts = 1, .contacts = &c};
    return ENCODE(sim_truth_t, &t, buf, cap);
}

static int objects_value(int k, int v, int64_t now, uint8_t *buf, int cap, const char **what)
{
    return k == 0 ? probe_objects_v(v, what, now, 0, -0.5, buf, cap) : 0;
}

/* ---- referee: OBJECTS, SIM_TRUTH, USER_REFEREE; answers halt / stop with REFEREE ---- */

static int referee_base(int k, int64_t now, uint8_t *buf, int cap)
{
    if (k == 0)
        return probe_objects_v(0, &(const char *){0}, now, 0, -0.5, buf, cap);
    if (k == 1)
        return probe_sim_truth(now, buf, cap);
    return user_msg(now, -1, XB_USER_CMD_T_KIND_REFEREE, "halt", buf, cap);
}

static int referee_follow(int64_t i, int64_t now, uint8_t *buf, int cap, const char **ch)
{
    *ch = "USER_REFEREE";
    return user_msg(now, -1, XB_USER_CMD_T_KIND_REFEREE, i % 2 ? "stop" : "halt", buf, cap);
}

static bool referee_answers(const void *m, int64_t i)
{
    const xb_referee_t *r = m;
    return r->command == (i % 2 ? XB_REFEREE_T_COMMAND_STOP : XB_REFEREE_T_COMMAND_HALT);
}

/* ---- regie (YELLOW): OBJECTS, REFEREE, USER_YELLOW ---- */

static int regie_base(int k, int64_t now, uint8_t *buf, int cap)
{
    if (k == 0)
        return probe_objects_v(0, &(const char *){0}, now, 0, -0.5, buf, cap);
    if (k == 1)
        return probe_referee(now, XB_REFEREE_T_COMMAND_STOP, buf, cap);
    return user_msg(now, 0, XB_USER_CMD_T_KIND_REGIE, "auto", buf, cap);
}

int probe_paths(int64_t now, uint8_t *buf, int cap)
{
    double x[2] = {0, 0.1}, y[2] = {0, 0.1};
    int64_t t[2] = {now - 20000, now};
    xb_path_t path = {.kind = XB_PATH_T_KIND_RECORDED, .object = XB_PATH_T_OBJECT_ROBOT, .team = 1, .id = 7,
                      .num_points = 2, .x = x, .y = y, .t = t};
    xb_paths_t m = {.utime = now, .num_paths = 1, .paths = &path};
    return ENCODE(paths_t, &m, buf, cap);
}

/* ---- actions (YELLOW): OBJECTS, ACTIONS_YELLOW, USER_YELLOW, PATHS; answers each frame with COMMANDS ---- */

static int64_t actions_frame[1 << 16];

static int actions_base(int k, int64_t now, uint8_t *buf, int cap)
{
    if (k == 0)
        return probe_objects_v(0, &(const char *){0}, now, 0, -0.5, buf, cap);
    if (k == 1) {
        double params[1] = {0.5};
        xb_robot_action_t a = {.id = 0, .action = XB_ROBOT_ACTION_T_ACTION_GOTO, .target_x = -0.5, .target_y = 0.5,
                               .target_phi = 0.3, .ref_team = -1, .ref_id = -1, .num_params = 1, .params = params};
        xb_action_cmd_t m = {.utime = now, .team = 0, .source = "probe", .frame_utime = now - 20000, .num_actions = 1,
                             .actions = &a};
        return ENCODE(action_cmd_t, &m, buf, cap);
    }
    if (k == 2)
        return user_msg(now, 0, XB_USER_CMD_T_KIND_TARGET, "", buf, cap);
    return probe_paths(now, buf, cap);
}

static int actions_follow(int64_t i, int64_t now, uint8_t *buf, int cap, const char **ch)
{
    *ch = "OBJECTS";
    actions_frame[i % (1 << 16)] = now - 20000; /* the frame_utime probe_objects_v stamps */
    return probe_objects_v(0, &(const char *){0}, now, i, i % 2 ? 0.5 : -0.5, buf, cap);
}

static bool actions_answers(const void *m, int64_t i)
{
    return ((const xb_robot_cmd_t *)m)->frame_utime == actions_frame[i % (1 << 16)];
}

/* ---- match-monitor: REFEREE, REGIE_STATE_YELLOW ---- */

static int monitor_base(int k, int64_t now, uint8_t *buf, int cap)
{
    if (k == 0)
        return probe_referee(now, XB_REFEREE_T_COMMAND_HALT, buf, cap);
    return probe_regie_state(now, buf, cap);
}

int probe_regie_state(int64_t now, uint8_t *buf, int cap)
{
    xb_regie_role_t role;
    memset(&role, 0, sizeof role);
    role.id = 0, role.role = "keeper", role.action = 1;
    xb_regie_state_t s = {.utime = now, .team = 0, .frame_utime = now - 20000, .play = "probe", .why = "probe",
                          .num_roles = 1, .roles = &role};
    return ENCODE(regie_state_t, &s, buf, cap);
}

/* ---- ssl-bridge (every LCM -> SSL direction): DETECTIONS, OBJECTS, REFEREE, COMMANDS_YELLOW ---- */

static int bridge_base(int k, int64_t now, uint8_t *buf, int cap)
{
    const char *what;
    switch (k) {
    case 0: return probe_detections_v(0, &what, now - 10000, now, 0, buf, cap);
    case 1: return probe_objects_v(0, &what, now, 0, -0.5, buf, cap);
    case 2: return probe_referee(now, XB_REFEREE_T_COMMAND_STOP, buf, cap);
    default: return probe_commands(now, 0, buf, cap);
    }
}

static int bridge_value(int k, int v, int64_t now, uint8_t *buf, int cap, const char **what)
{
    if (k == 0)
        return probe_detections_v(v, what, now - 10000, now, 0, buf, cap);
    return objects_value(k - 1, v, now, buf, cap, what);
}

const probe_target_t probe_match_targets[] = {
    {"referee", 3, {{"OBJECTS", XB_MSG(objects_t)}, {"SIM_TRUTH", XB_MSG(sim_truth_t)},
                    {"USER_REFEREE", XB_MSG(user_cmd_t)}},
     referee_base, referee_follow, "REFEREE", XB_MSG(referee_t), referee_answers, objects_value, 0, 0},
    {"regie-YELLOW", 3, {{"OBJECTS", XB_MSG(objects_t)}, {"REFEREE", XB_MSG(referee_t)},
                         {"USER_YELLOW", XB_MSG(user_cmd_t)}},
     regie_base, NULL, NULL, NULL, NULL, objects_value, 0, 0},
    {"actions-YELLOW", 4, {{"OBJECTS", XB_MSG(objects_t)}, {"ACTIONS_YELLOW", XB_MSG(action_cmd_t)},
                           {"USER_YELLOW", XB_MSG(user_cmd_t)}, {"PATHS", XB_MSG(paths_t)}},
     actions_base, actions_follow, "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), actions_answers, objects_value, 0, 0},
    {"match-monitor", 2, {{"REFEREE", XB_MSG(referee_t)}, {"REGIE_STATE_YELLOW", XB_MSG(regie_state_t)}},
     monitor_base, NULL, NULL, NULL, NULL, NULL, 0, 0},
    {"ssl-bridge", 4, {{"DETECTIONS", XB_MSG(detections_t)}, {"OBJECTS", XB_MSG(objects_t)},
                       {"REFEREE", XB_MSG(referee_t)}, {"COMMANDS_YELLOW", XB_MSG(robot_cmd_t)}},
     bridge_base, NULL, NULL, NULL, NULL, bridge_value, 0, 0},
};
const int probe_num_match_targets = sizeof probe_match_targets / sizeof probe_match_targets[0];
