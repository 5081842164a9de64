/* Probe target of the live viewer (probe_targets.h): every channel its LCM
 * thread subscribes to but FRAME.  The viewer answers nothing on LCM (it
 * draws), so counting and survival are checked, and its PROC_STATUS
 * loop_time_max is its drawing time.  FRAME is left out: the viewer keeps at
 * most 2 queued (lcm_subscription_set_queue_capacity, the newest image is
 * all it draws), so LCM drops probes there uncounted by design; the FRAME
 * decode path has the fuzz target fuzz_viewer.  Time probes 10 s or a day
 * behind are shown, not refused: the viewer's clock is the receive time, a
 * message's utime is never adopted (uncounted_kinds). */
#include <string.h>

#include "probe_gen.h"
#include "probe_msgs.h"
#include "xb_action_state_t.h"
#include "xb_formation_t.h"
#include "xb_msg_types.h"
#include "xb_referee_t.h"
#include "xb_robot_status_t.h"
#include "xb_segments_t.h"

#define ENCODE(T, m, buf, cap) xb_##T##_encode(buf, 0, cap, m)

static int action_state(int64_t now, uint8_t *buf, int cap)
{
    xb_robot_action_state_t r = {.id = 0, .action = 1, .phase = 0, .phase_name = "drive",
                                 .status = XB_ROBOT_ACTION_STATE_T_STATUS_RUNNING, .target_x = 0.5, .target_y = 0.2,
                                 .target_phi = 0.1, .error = 0.05, .reason = "probe"};
    xb_action_state_t m = {.utime = now, .team = 0, .frame_utime = now - 20000, .num_robots = 1, .robots = &r};
    return ENCODE(action_state_t, &m, buf, cap);
}

static int formation(int64_t now, uint8_t *buf, int cap)
{
    xb_formation_bond_t b = {.id = 1, .ref_id = 0, .angle = 0.5, .distance = 0.4, .orientation = 0,
                             .free_mask = 0, .mask_x = 0, .mask_y = 0, .mask_phi = 0};
    xb_formation_t m = {.utime = now, .team = 0, .name = "probe", .structure = XB_FORMATION_T_STRUCTURE_BLOCK,
                        .parent_id = -1, .virtual_id = 0, .x = -1, .y = 0, .phi = 0, .num_bonds = 1, .bonds = &b};
    return ENCODE(formation_t, &m, buf, cap);
}

static int segments(int64_t now, uint8_t *buf, int cap)
{
    xb_segment_t s = {.color_class = XB_SEGMENT_T_CLASS_ORANGE, .cx = 40.5, .cy = 30.5, .pixels = 12,
                      .x0 = 38, .y0 = 28, .x1 = 43, .y1 = 33};
    xb_segments_t m = {.utime = now, .frame_utime = now - 10000, .camera_id = 0, .num_segments = 1, .segments = &s};
    return ENCODE(segments_t, &m, buf, cap);
}

static int robot_status(int64_t now, uint8_t *buf, int cap)
{
    xb_robot_status_t m;
    memset(&m, 0, sizeof m);
    m.utime = now, m.team = 0, m.id = 0, m.battery = 15.5, m.kicker_voltage = 180, m.accepted = 3;
    return ENCODE(robot_status_t, &m, buf, cap);
}

static int viewer_base(int k, int64_t now, uint8_t *buf, int cap)
{
    const char *what;
    switch (k) {
    case 0: return probe_objects_v(0, &what, now, 0, -0.5, buf, cap);
    case 1: return probe_detections_v(0, &what, now - 10000, now, 0, buf, cap);
    case 2: return probe_sim_truth(now, buf, cap);
    case 3: return segments(now, buf, cap);
    case 4: return probe_paths(now, buf, cap);
    case 5: return probe_referee(now, XB_REFEREE_T_COMMAND_STOP, buf, cap);
    case 6: return probe_proc_status(now, buf, cap);
    case 7: return robot_status(now, buf, cap);
    case 8: return formation(now, buf, cap);
    case 9: return action_state(now, buf, cap);
    case 10: return probe_regie_state(now, buf, cap);
    default: return probe_commands(now, 0, buf, cap);
    }
}

const probe_target_t probe_viewer_target = {
    "viewer",
    12,
    {{"OBJECTS", XB_MSG(objects_t)},
     {"DETECTIONS", XB_MSG(detections_t)},
     {"SIM_TRUTH", XB_MSG(sim_truth_t)},
     {"SEGMENTS", XB_MSG(segments_t)},
     {"PATHS", XB_MSG(paths_t)},
     {"REFEREE", XB_MSG(referee_t)},
     {"PROC_STATUS", XB_MSG(proc_status_t)},
     {"STATUS", XB_MSG(robot_status_t)},
     {"FORMATION_YELLOW", XB_MSG(formation_t)},
     {"ACTION_STATE_YELLOW", XB_MSG(action_state_t)},
     {"REGIE_STATE_YELLOW", XB_MSG(regie_state_t)},
     {"COMMANDS_YELLOW", XB_MSG(robot_cmd_t)}},
    viewer_base,
    NULL,
    NULL,
    NULL,
    NULL,
    NULL,
    0,
    1u << PROBE_TIME,
};
