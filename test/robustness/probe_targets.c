/* The processes of the probe suite (probe_targets.h). */
#include "probe_targets.h"
#include "probe_msgs.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "xb_detections_t.h"
#include "xb_frame_t.h"
#include "xb_msg_types.h"
#include "xb_objects_t.h"
#include "xb_packet.h"
#include "xb_proc_status_t.h"
#include "xb_protocol.h"
#include "xb_radio_packet_t.h"
#include "xb_robot_cmd_t.h"
#include "xb_robot_status_t.h"

#define ENCODE(T, m, buf, cap) xb_##T##_encode(buf, 0, cap, m)

/* ---- messages ---- */

/* Value probes: variant v > 0 of a valid message breaks one value; its
 * description goes to *what.  Returns 0 past the last variant. */
#define VARIANT(n, text, change) \
    case n: change; *what = text; break;


static int detections(int64_t frame_utime, int64_t utime, int64_t seq, uint8_t *buf, int cap)
{
    const char *what;
    return probe_detections_v(0, &what, frame_utime, utime, seq, buf, cap);
}

int probe_detections_v(int v, const char **what, int64_t frame_utime, int64_t utime, int64_t seq, uint8_t *buf,
                       int cap)
{
    xb_robot_detection_t r[2] = {
        {.team = 0, .id = 1, .x = -1.0, .y = 0.5, .phi = 0.3, .confidence = 0.9, .markers_seen = 31, .pixel_x = 100,
         .pixel_y = 200},
        {.team = 1, .id = 4, .x = 1.5, .y = -0.2, .phi = -2.0, .confidence = 0.8, .markers_seen = 31, .pixel_x = 500,
         .pixel_y = 300}};
    xb_ball_detection_t b = {.x = 0.1, .y = 0.2, .z = 0.0215, .confidence = 0.7, .area = 40, .pixel_x = 380,
                             .pixel_y = 290};
    xb_detections_t d = {.utime = utime, .seq = seq, .frame_utime = frame_utime, .camera_id = 0, .num_robots = 2,
                         .robots = r, .num_balls = 1, .balls = &b};
    switch (v) {
    case 0: break;
    VARIANT(1, "robot team 7", r[0].team = 7)
    VARIANT(2, "robot id 99", r[0].id = 99)
    VARIANT(3, "robot x = 1e300", r[0].x = 1e300)
    VARIANT(4, "robot y = -40 (beyond every field)", r[1].y = -40)
    VARIANT(5, "ball x = 1e300", b.x = 1e300)
    default: return 0;
    }
    return ENCODE(detections_t, &d, buf, cap);
}

static int commands_v(int v, const char **what, int64_t utime, int8_t team, uint8_t *buf, int cap);

int probe_commands(int64_t utime, int8_t team, uint8_t *buf, int cap)
{
    const char *what;
    return commands_v(0, &what, utime, team, buf, cap);
}

static int commands_v(int v, const char **what, int64_t utime, int8_t team, uint8_t *buf, int cap)
{
    xb_track_element_t track = {.kind = 1, .length = 0.5, .direction = 0.3, .end_phi = 0.1, .width = 0.1, .speed = 0.5};
    xb_robot_command_t c[2];
    memset(c, 0, sizeof c);
    c[0] = (xb_robot_command_t){.id = 2, .level = XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY, .vx = 0.3, .vy = -0.1,
                                .omega = 0.5, .kick_mode = 0, .dribbler = 1};
    c[1] = (xb_robot_command_t){.id = 3, .level = XB_ROBOT_COMMAND_T_LEVEL_TRACK, .num_track = 1, .track = &track,
                                .lissajous = {.amp_x = 0.2, .amp_y = 0.2, .period_x = 2, .period_y = 2, .end_x = 1,
                                              .end_y = 1},
                                .pose_valid = 1, .pose_x = 0.5, .pose_y = 0.5, .pose_utime = utime - 30000};
    xb_robot_cmd_t m = {.utime = utime, .seq = 0, .team = team, .source = "probe", .frame_utime = utime - 20000,
                        .num_commands = 2, .commands = c};
    switch (v) {
    case 0: break;
    VARIANT(1, "the other team's robots on COMMANDS_YELLOW", m.team = 1)
    VARIANT(2, "robot id 99", c[0].id = 99)
    VARIANT(3, "robot id -1", c[0].id = -1)
    VARIANT(4, "vx = 1e300", c[0].vx = 1e300)
    VARIANT(5, "omega = -1e300", c[0].omega = -1e300)
    default: return 0;
    }
    return ENCODE(robot_cmd_t, &m, buf, cap);
}

/* What only the radio refuses: levels, kicker modes, absurd wire values. */
static int radio_commands_v(int v, const char **what, int64_t utime, uint8_t *buf, int cap)
{
    xb_robot_command_t c;
    memset(&c, 0, sizeof c);
    c.id = 1;
    c.level = XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY;
    xb_robot_cmd_t m = {.utime = utime, .team = 0, .source = "probe", .num_commands = 1, .commands = &c};
    switch (v) {
    VARIANT(1, "level 42", c.level = 42)
    VARIANT(2, "kick_mode 9", c.kick_mode = 9)
    VARIANT(3, "dribbler -3", c.dribbler = -3)
    VARIANT(4, "kick_speed 1e300", c.kick_speed = 1e300)
    VARIANT(5, "voltage 1e300", (c.level = XB_ROBOT_COMMAND_T_LEVEL_VOLTAGE, c.wheel[1] = 1e300))
    VARIANT(6, "local position dx = 1e300", (c.level = XB_ROBOT_COMMAND_T_LEVEL_LOCAL_POSITION, c.dx = 1e300))
    VARIANT(7, "track with num_track 0", c.level = XB_ROBOT_COMMAND_T_LEVEL_TRACK)
    default: return 0;
    }
    return ENCODE(robot_cmd_t, &m, buf, cap);
}

/* The framed bytes (sync + packet) of one protocol message. */
static int frame_msg(const xb_msg_t *m, uint8_t *out)
{
    xb_packet_t p[XB_MAX_PARTS];
    int n = xb_encode(m, 0, p);
    for (int k = 0; k < n; k++)
        xb_frame_packet(&p[k], out + k * XB_FRAME_LEN);
    return n > 0 ? n * XB_FRAME_LEN : 0;
}

static int packets(int64_t utime, int64_t seq, const xb_msg_t *m, uint8_t *buf, int cap)
{
    uint8_t bytes[XB_MAX_PARTS * XB_FRAME_LEN];
    xb_radio_packet_t p = {.utime = utime, .seq = seq, .num_bytes = frame_msg(m, bytes), .bytes = bytes};
    return ENCODE(radio_packet_t, &p, buf, cap);
}

/* A radio stream cut in a packet: not a multiple of 13 bytes. */
static int packets_cut_v(int v, const char **what, int64_t utime, const xb_msg_t *m, uint8_t *buf, int cap)
{
    uint8_t bytes[XB_MAX_PARTS * XB_FRAME_LEN];
    int n = frame_msg(m, bytes);
    if (v < 1 || v > 3)
        return 0;
    static const int cut[] = {0, 1, 12, 7};
    xb_radio_packet_t p = {.utime = utime, .num_bytes = v == 3 ? n + cut[v] : cut[v], .bytes = bytes};
    *what = v == 1 ? "1 byte" : v == 2 ? "12 bytes: a packet without its sync byte" : "a packet and 7 bytes";
    if (v == 3)
        memset(bytes + n, 0xA5, 7);
    return ENCODE(radio_packet_t, &p, buf, cap);
}

/* A robot's status page 0 whose battery voltage says which follow-up it is. */
static double battery_of(int64_t i) { return 10.0 + (double)(i % 100) * 0.1; }

static xb_msg_t status_reply(int64_t i)
{
    xb_msg_t m;
    memset(&m, 0, sizeof m);
    m.code = XB_CMD_STATUS;
    m.src = xb_robot_addr(0, (int)(i % 16));
    m.dst = XB_ADDR_MASTER;
    m.u.status.page = XB_STATUS_PAGE_BASIC;
    m.u.status.basic.level = XB_LEVEL_STOP;
    m.u.status.basic.battery = (float)battery_of(i);
    m.u.status.basic.kicker_voltage = 25;
    return m;
}

static xb_msg_t status_request(void)
{
    xb_msg_t m;
    memset(&m, 0, sizeof m);
    m.code = XB_CMD_STATUS_REQUEST;
    m.dst = xb_robot_addr(0, 0);
    m.src = XB_ADDR_MASTER;
    m.u.status_page = XB_STATUS_PAGE_BASIC;
    return m;
}

/* The robot of control's pose step, alternately left and right of its target
 * (0, 0, 0): the commanded vx changes sign with every follow-up. */
static double side_of(int64_t i) { return i % 2 ? 0.5 : -0.5; }


static int objects(int64_t utime, int64_t seq, double x, uint8_t *buf, int cap)
{
    const char *what;
    return probe_objects_v(0, &what, utime, seq, x, buf, cap);
}

int probe_objects_v(int v, const char **what, int64_t utime, int64_t seq, double x, uint8_t *buf, int cap)
{
    xb_robot_state_t r[2];
    memset(r, 0, sizeof r);
    r[0] = (xb_robot_state_t){.team = 0, .id = 0, .track_state = 1, .x = x, .y = 0, .phi = 0, .pos_sigma = 0.002,
                              .phi_sigma = 0.01, .last_seen_utime = utime - 20000, .age = 3};
    r[1] = (xb_robot_state_t){.team = 1, .id = 7, .track_state = 1, .x = 1.0, .y = 1.0, .phi = 1.0, .vx = 0.2,
                              .pos_sigma = 0.002, .phi_sigma = 0.01, .last_seen_utime = utime - 20000, .age = 3};
    xb_objects_t o = {.utime = utime, .seq = seq, .frame_utime = utime - 20000, .predict_utime = utime,
                      .latency = 0.02, .num_robots = 2, .robots = r,
                      .ball = {.valid = 1, .visible = 1, .x = 0.3, .y = 0.1, .z = 0.0215, .last_touch_team = -1,
                               .last_touch_id = -1, .last_seen_utime = utime - 20000}};
    switch (v) {
    case 0: break;
    VARIANT(1, "x = 1e300 (full speed towards it?)", r[0].x = 1e300)
    VARIANT(2, "phi = 1e300", r[0].phi = 1e300)
    VARIANT(3, "vx = 1e300", r[0].vx = 1e300)
    VARIANT(4, "y = 25 m (beyond every field)", r[0].y = 25)
    default: return 0;
    }
    return ENCODE(objects_t, &o, buf, cap);
}

#define FRAME_W 96
#define FRAME_H 72

static int frame_v(int v, const char **what, int64_t utime, int64_t seq, uint8_t *buf, int cap);

static int frame(int64_t utime, int64_t seq, uint8_t *buf, int cap)
{
    const char *what;
    return frame_v(0, &what, utime, seq, buf, cap);
}

static int frame_v(int v, const char **what, int64_t utime, int64_t seq, uint8_t *buf, int cap)
{
    static uint8_t px[FRAME_W * FRAME_H * 3];
    for (size_t k = 0; k < sizeof px; k++)
        px[k] = (uint8_t)(k * 13 + (size_t)seq);
    xb_frame_t f = {.utime = utime, .seq = seq, .camera_id = 0, .width = FRAME_W, .height = FRAME_H,
                    .stride = FRAME_W * 3, .pixel_format = XB_FRAME_T_PIXEL_RGB8, .size = sizeof px, .data = px};
    switch (v) {
    case 0: break;
    VARIANT(1, "width 0", f.width = 0)
    VARIANT(2, "width -1", f.width = -1)
    VARIANT(3, "width 2^31-1", f.width = 0x7fffffff)
    VARIANT(4, "height of another camera", f.height = FRAME_H * 2)
    VARIANT(5, "stride shorter than a row", f.stride = FRAME_W)
    VARIANT(6, "stride 2^31-1", f.stride = 0x7fffffff)
    VARIANT(7, "pixel format 99", f.pixel_format = 99)
    VARIANT(8, "fewer bytes than rows", f.size = FRAME_W * 3 * (FRAME_H / 2))
    VARIANT(9, "JPEG of noise", f.pixel_format = XB_FRAME_T_PIXEL_JPEG)
    VARIANT(10, "YUYV with the RGB size", (f.pixel_format = XB_FRAME_T_PIXEL_YUYV, f.stride = FRAME_W, f.size = 100))
    default: return 0;
    }
    return ENCODE(frame_t, &f, buf, cap);
}

/* ---- tracker: DETECTIONS, COMMANDS_*; answers DETECTIONS with OBJECTS of that frame ---- */

static int64_t follow_frame_utime[1 << 16];

static int tracker_base(int k, int64_t now, uint8_t *buf, int cap)
{
    return k == 0 ? detections(now - 10000, now, 0, buf, cap) : probe_commands(now, 0, buf, cap);
}

static int tracker_follow(int64_t i, int64_t now, uint8_t *buf, int cap, const char **ch)
{
    *ch = "DETECTIONS";
    follow_frame_utime[i % (1 << 16)] = now - 10000;
    return detections(now - 10000, now, i, buf, cap);
}

static int tracker_value(int k, int v, int64_t now, uint8_t *buf, int cap, const char **what)
{
    return k == 0 ? probe_detections_v(v, what, now - 10000, now, 0, buf, cap) : commands_v(v, what, now, 0, buf, cap);
}

static bool tracker_answers(const void *m, int64_t i)
{
    return ((const xb_objects_t *)m)->frame_utime == follow_frame_utime[i % (1 << 16)];
}

/* ---- radio --sim: COMMANDS_*, PACKETS_REPLY; answers a status reply with STATUS ---- */

static int radio_base(int k, int64_t now, uint8_t *buf, int cap)
{
    if (k == 0)
        return probe_commands(now, 0, buf, cap);
    xb_msg_t m = status_reply(0);
    return packets(now, 0, &m, buf, cap);
}

static int radio_follow(int64_t i, int64_t now, uint8_t *buf, int cap, const char **ch)
{
    *ch = "PACKETS_REPLY";
    xb_msg_t m = status_reply(i);
    return packets(now, i, &m, buf, cap);
}

static int radio_value(int k, int v, int64_t now, uint8_t *buf, int cap, const char **what)
{
    xb_msg_t m = status_reply(0);
    if (k == 1)
        return packets_cut_v(v, what, now, &m, buf, cap);
    int n = commands_v(v, what, now, 0, buf, cap);
    return n ? n : radio_commands_v(v - 5, what, now, buf, cap);
}

static bool radio_answers(const void *m, int64_t i)
{
    const xb_robot_status_t *s = m;
    return s->team == 0 && s->id == i % 16 && fabs(s->battery - battery_of(i)) < 0.05;
}

/* ---- sim: PACKETS; answers a status request with PACKETS_REPLY ---- */

static int sim_base(int k, int64_t now, uint8_t *buf, int cap)
{
    (void)k;
    xb_msg_t m = status_request();
    return packets(now, 0, &m, buf, cap);
}

static int sim_follow(int64_t i, int64_t now, uint8_t *buf, int cap, const char **ch)
{
    *ch = "PACKETS";
    xb_msg_t m = status_request();
    return packets(now, i, &m, buf, cap);
}

static int sim_value(int k, int v, int64_t now, uint8_t *buf, int cap, const char **what)
{
    (void)k;
    xb_msg_t m = status_request();
    return packets_cut_v(v, what, now, &m, buf, cap);
}

static bool sim_answers(const void *m, int64_t i)
{
    (void)i; /* one request in flight: the next reply is its answer */
    return ((const xb_radio_packet_t *)m)->num_bytes >= XB_FRAME_LEN;
}

/* ---- vision: FRAME; answers with DETECTIONS of that frame ---- */

static int64_t follow_frame_time[1 << 16];

static int vision_base(int k, int64_t now, uint8_t *buf, int cap)
{
    (void)k;
    return frame(now, 0, buf, cap);
}

static int vision_follow(int64_t i, int64_t now, uint8_t *buf, int cap, const char **ch)
{
    *ch = "FRAME";
    follow_frame_time[i % (1 << 16)] = now;
    return frame(now, i, buf, cap);
}

static int vision_value(int k, int v, int64_t now, uint8_t *buf, int cap, const char **what)
{
    (void)k;
    return frame_v(v, what, now, 0, buf, cap);
}

static bool vision_answers(const void *m, int64_t i)
{
    return ((const xb_detections_t *)m)->frame_utime == follow_frame_time[i % (1 << 16)];
}

/* ---- control (poses 0,0,0 for YELLOW 0): OBJECTS; answers with the velocity towards the target ---- */

static int control_base(int k, int64_t now, uint8_t *buf, int cap)
{
    (void)k;
    return objects(now, 0, -0.5, buf, cap);
}

static int control_follow(int64_t i, int64_t now, uint8_t *buf, int cap, const char **ch)
{
    *ch = "OBJECTS";
    return objects(now, i, side_of(i), buf, cap);
}

static int control_value(int k, int v, int64_t now, uint8_t *buf, int cap, const char **what)
{
    (void)k;
    return probe_objects_v(v, what, now, 0, -0.5, buf, cap);
}

static bool control_answers(const void *m, int64_t i)
{
    const xb_robot_cmd_t *c = m;
    return c->num_commands == 1 && c->commands[0].level == XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY &&
           c->commands[0].vx * -side_of(i) > 0.1;
}

/* ---- xb-monitor: PROC_STATUS, OBJECTS; prints lines, publishes nothing that answers ---- */

static int monitor_base(int k, int64_t now, uint8_t *buf, int cap)
{
    if (k == 1)
        return objects(now, 0, 0.0, buf, cap);
    return probe_proc_status(now, buf, cap);
}

int probe_proc_status(int64_t now, uint8_t *buf, int cap)
{
    xb_proc_status_t st = {.utime = now, .seq = 0, .name = "probe-peer", .pid = 1, .loop_time = 1e-4,
                           .loop_time_max = 2e-4, .rate = 50, .messages_in = 10, .messages_out = 10,
                           .last_error = "none"};
    return ENCODE(proc_status_t, &st, buf, cap);
}

static const probe_target_t targets[] = {
    {"tracker", 2, {{"DETECTIONS", XB_MSG(detections_t)}, {"COMMANDS_YELLOW", XB_MSG(robot_cmd_t)}}, tracker_base,
     tracker_follow, "OBJECTS", XB_MSG(objects_t), tracker_answers, tracker_value, 6000, 0},
    {"radio", 2, {{"COMMANDS_YELLOW", XB_MSG(robot_cmd_t)}, {"PACKETS_REPLY", XB_MSG(radio_packet_t)}}, radio_base,
     radio_follow, "STATUS", XB_MSG(robot_status_t), radio_answers, radio_value, 0, 0},
    {"sim", 1, {{"PACKETS", XB_MSG(radio_packet_t)}}, sim_base, sim_follow, "PACKETS_REPLY", XB_MSG(radio_packet_t),
     sim_answers, sim_value, 0, 0},
    {"vision", 1, {{"FRAME", XB_MSG(frame_t)}}, vision_base, vision_follow, "DETECTIONS", XB_MSG(detections_t),
     vision_answers, vision_value, 0, 0},
    {"control-yellow-0", 1, {{"OBJECTS", XB_MSG(objects_t)}}, control_base, control_follow, "COMMANDS_YELLOW",
     XB_MSG(robot_cmd_t), control_answers, control_value, 0, 0},
    {"xb-monitor", 2, {{"PROC_STATUS", XB_MSG(proc_status_t)}, {"OBJECTS", XB_MSG(objects_t)}}, monitor_base, NULL,
     NULL, NULL, NULL, NULL, 0, 0},
};

const probe_target_t *probe_target(const char *name)
{
    for (size_t i = 0; i < sizeof targets / sizeof targets[0]; i++)
        if (!strcmp(targets[i].name, name))
            return &targets[i];
    for (int i = 0; i < probe_num_match_targets; i++)
        if (!strcmp(probe_match_targets[i].name, name))
            return &probe_match_targets[i];
    if (!strcmp(probe_viewer_target.name, name))
        return &probe_viewer_target;
    return NULL;
}

const char *probe_target_names(void)
{
    return "tracker radio sim vision control-yellow-0 xb-monitor referee regie-YELLOW actions-YELLOW match-monitor \
ssl-bridge viewer";
}
