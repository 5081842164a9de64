#include "radio_core.h"

#define XB_ROBOT_CMD_MAX_TRACK 16 /* num_track [max 16] of robot_command_t */

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void radio_core_init(radio_core_t *c, const radio_config_t *cfg, radio_report_fn report, void *ctx)
{
    memset(c, 0, sizeof *c);
    c->cfg = cfg;
    c->report = report;
    c->report_ctx = ctx;
    for (int i = 0; i < RADIO_ROBOTS; i++)
        radio_robot_init(&c->robot[i], xb_robot_addr(i / 16, i % 16));
    xb_deframer_init(&c->rx);
    xb_assembler_init(&c->rx_asm);
}

void radio_core_report(radio_core_t *c, int count, const char *fmt, ...)
{
    char msg[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (c->report)
        c->report(c->report_ctx, count, msg);
}

static int refuse_all(radio_core_t *c, const char *channel, const xb_robot_cmd_t *m, const char *why)
{
    c->st.refused += m->num_commands;
    radio_core_report(c, m->num_commands, "%s (agent '%s'): %s: %d commands refused", channel, m->source, why,
                      m->num_commands);
    return m->num_commands;
}

/* The command with its values clamped to the robot's limits (the message
 * itself stays as received); true if anything changed. */
static bool clamp_copy(const radio_core_t *c, const xb_robot_command_t *cmd, xb_robot_command_t *out,
                       xb_track_element_t track[XB_ROBOT_CMD_MAX_TRACK])
{
    *out = *cmd;
    int n = cmd->num_track < XB_ROBOT_CMD_MAX_TRACK ? cmd->num_track : XB_ROBOT_CMD_MAX_TRACK;
    if (n > 0)
        memcpy(track, cmd->track, sizeof *track * (size_t)n);
    out->track = track;
    out->num_track = n;
    return radio_limits_clamp(&c->cfg->limits, out) > 0;
}

int radio_core_commands(radio_core_t *c, const char *channel, const xb_robot_cmd_t *m, int64_t now)
{
    const radio_owner_t *o = radio_owner_find(c->cfg, channel);
    if (!o)
        return refuse_all(c, channel, m, "channel not in the ownership table");
    if (m->team != o->team)
        return refuse_all(c, channel, m, m->team == 1 - o->team ? "message names the other team" : "bad team");
    int refused = 0;
    for (int k = 0; k < m->num_commands; k++) {
        const xb_robot_command_t *cmd = &m->commands[k];
        if (cmd->id < 0 || cmd->id > XB_MAX_ROBOT_ID || !(o->ids & (1u << cmd->id))) {
            c->st.refused++;
            refused++;
            radio_core_report(c, 1, "%s (agent '%s') may not command %s robot %d: refused", channel, m->source,
                              radio_team_name(o->team), cmd->id);
            continue;
        }
        const char *absurd = radio_limits_absurd(cmd);
        if (absurd) {
            c->st.invalid++;
            refused++;
            radio_core_report(c, 1, "%s (agent '%s'): %s robot %d: %s out of any robot's range: refused", channel,
                              m->source, radio_team_name(o->team), cmd->id, absurd);
            continue;
        }
        xb_robot_command_t lim;
        xb_track_element_t track[XB_ROBOT_CMD_MAX_TRACK];
        if (clamp_copy(c, cmd, &lim, track)) {
            c->st.clamped++;
            radio_core_report(c, 0, "%s (agent '%s'): %s robot %d: values beyond the robot's limits, clamped", channel,
                              m->source, radio_team_name(o->team), cmd->id);
        }
        cmd = &lim;
        radio_want_t w;
        const char *why = "";
        int rc = radio_map_command(cmd, xb_robot_addr(o->team, cmd->id), &w, &why);
        if (rc != XB_OK) {
            c->st.invalid++;
            refused++;
            radio_core_report(c, 1, "%s (agent '%s'): %s robot %d: %s (%s): refused", channel, m->source,
                              radio_team_name(o->team), cmd->id, why, xb_strerror(rc));
            continue;
        }
        radio_robot_apply(&c->robot[o->team * 16 + cmd->id], &w, now);
    }
    return refused;
}

/* ---- the cycle ---- */

typedef struct {
    xb_packet_t p[RADIO_CYCLE_MAX_PACKETS];
    int n;
} cycle_buf_t;

static bool put_msg(cycle_buf_t *b, const xb_msg_t *m)
{
    if (b->n + XB_MAX_PARTS > RADIO_CYCLE_MAX_PACKETS)
        return false;
    int k = xb_encode(m, 0, b->p + b->n);
    if (k > 0)
        b->n += k;
    return k > 0;
}

/* A velocity-type command is repeated by the radio: never one older than
 * max_age (the agent died or stalled), STOP instead.  A path runs on the
 * robot by itself: command_timeout. */
static void housekeeping(radio_core_t *c, radio_robot_t *r, int64_t now)
{
    const radio_config_t *cfg = c->cfg;
    double limit = r->have_motion ? cfg->max_age : cfg->command_timeout;
    if (r->active && (double)(now - r->last_cmd_utime) > limit * 1e6) {
        radio_robot_timeout(r);
        c->st.timeouts++;
        radio_core_report(c, 0, "%s robot %d: no command for %.0f ms: sending STOP",
                          radio_team_name(xb_addr_team(r->addr)), xb_addr_id(r->addr), limit * 1e3);
    }
    int lost = radio_robot_expire(r, now, cfg->ack_timeout, cfg->ack_retries);
    if (lost) {
        c->st.ack_lost += lost;
        radio_core_report(c, 0, "%s robot %d: %d command(s) not acknowledged after %d tries",
                          radio_team_name(xb_addr_team(r->addr)), xb_addr_id(r->addr), lost, cfg->ack_retries + 1);
    }
    if (r->active && r->have_aux && r->aux.state == RADIO_SLOT_IDLE &&
        (double)(now - r->aux_sent_utime) >= cfg->aux_refresh * 1e6)
        radio_robot_refresh_aux(r);
}

static void emit_slot(radio_core_t *c, cycle_buf_t *b, radio_robot_t *r, radio_slot_t *s, int64_t now)
{
    if (s->state != RADIO_SLOT_DUE)
        return;
    int k = radio_slot_emit(s, r, now, b->p + b->n, RADIO_CYCLE_MAX_PACKETS - b->n);
    if (k <= 0) {
        c->st.deferred++;
        return;
    }
    b->n += k;
    c->st.resent += s->tries > 1;
    r->last_tx_utime = now;
    if (s == &r->aux)
        r->aux_sent_utime = now;
}

static void status_request(cycle_buf_t *b, radio_robot_t *r, int page, int64_t now)
{
    xb_msg_t m;
    memset(&m, 0, sizeof m);
    m.code = XB_CMD_STATUS_REQUEST;
    m.dst = r->addr;
    m.src = XB_ADDR_MASTER;
    m.u.status_page = (uint8_t)page;
    if (put_msg(b, &m))
        r->last_tx_utime = now;
}

/* Page 1 first: the page 0 reply, which publishes STATUS, then carries fresh wheel speeds. */
static void polls(radio_core_t *c, cycle_buf_t *b, int64_t now)
{
    for (int done = 0, tried = 0; done < c->cfg->polls_per_cycle && tried < RADIO_ROBOTS; tried++) {
        radio_robot_t *r = &c->robot[c->poll_next];
        c->poll_next = (c->poll_next + 1) % RADIO_ROBOTS;
        if (!r->known)
            continue;
        status_request(b, r, XB_STATUS_PAGE_WHEELS, now);
        status_request(b, r, XB_STATUS_PAGE_BASIC, now);
        c->st.polls++;
        done++;
    }
}

static void put_motion(radio_core_t *c, cycle_buf_t *b, radio_robot_t *r, int64_t now)
{
    xb_msg_t m = r->motion;
    m.want_ack = c->cfg->ack_all;
    if (!put_msg(b, &m))
        return;
    r->last_tx_utime = r->motion_tx_utime = now;
    r->sent_motion = r->motion;
    r->have_sent_motion = true;
    r->fresh = false;
}

static bool motion_changed(const radio_robot_t *r)
{
    return !r->have_sent_motion || !radio_same_wire(&r->motion, &r->sent_motion);
}

/* Bytes the line can still take before the next cycle: what it carries in
 * one cycle minus what is still on it.  Unlimited without a line rate. */
static int64_t line_room(const radio_core_t *c, int64_t now)
{
    if (c->line_bps <= 0)
        return INT64_MAX;
    int64_t backlog = c->line_free_utime > now ? (c->line_free_utime - now) * c->line_bps / 1000000 : 0;
    return (int64_t)(c->line_bps * c->cfg->cycle) - backlog;
}

/* One push.  Order (the line may not carry everything, so what changed goes
 * first): motion packets whose wire bytes changed, due one-shots (STOP, path,
 * AUX), then — as the line allows — pose corrections, unchanged motion of robots commanded
 * since their last packet or silent for a cycle, keep-alives of robots on a
 * path, status polls.  A frame push polls if the last poll is half a cycle
 * old, the keep-alive cycle if one and a half. */
static size_t build(radio_core_t *c, int64_t now, uint8_t *buf, bool frame)
{
    cycle_buf_t b;
    b.n = 0;
    /* The keep-alive cycle repeats what no push carried for 1.5 cycles: with
     * frame pushes every cycle it stays silent, and never doubles a push. */
    const int64_t cycle_us = (int64_t)(c->cfg->cycle * 1e6), gap_us = frame ? cycle_us : cycle_us * 3 / 2;
    for (int i = 0; i < RADIO_ROBOTS; i++)
        housekeeping(c, &c->robot[i], now);
    for (int i = 0; i < RADIO_ROBOTS; i++) {
        radio_robot_t *r = &c->robot[i];
        if (r->active && r->have_motion && r->fresh && motion_changed(r))
            put_motion(c, &b, r, now);
    }
    for (int i = 0; i < RADIO_ROBOTS; i++) {
        radio_robot_t *r = &c->robot[i];
        emit_slot(c, &b, r, &r->stop, now);
        emit_slot(c, &b, r, &r->path, now);
        emit_slot(c, &b, r, &r->aux, now);
    }
    int64_t room = line_room(c, now);
    /* Pose corrections, as the line allows (the next command brings a newer
     * one); their age is stamped now. */
    for (int i = 0; i < RADIO_ROBOTS; i++) {
        radio_robot_t *r = &c->robot[i];
        if (!r->active || !r->pose_due)
            continue;
        r->pose_due = false;
        xb_msg_t m = r->pose;
        if (radio_map_pose_age(&m, r->pose_utime, now) != XB_OK)
            c->st.poses_stale++;
        else if ((int64_t)(b.n + 1) * XB_FRAME_LEN > room)
            c->st.deferred++;
        else if (put_msg(&b, &m))
            r->last_tx_utime = now;
    }
    for (int i = 0; i < RADIO_ROBOTS; i++) {
        radio_robot_t *r = &c->robot[i];
        if (!r->active || !r->have_motion || !(r->fresh || now - r->motion_tx_utime >= gap_us))
            continue;
        if ((int64_t)(b.n + 1) * XB_FRAME_LEN > room) {
            c->st.deferred++;
            continue;
        }
        put_motion(c, &b, r, now);
    }
    for (int i = 0; i < RADIO_ROBOTS; i++) {
        radio_robot_t *r = &c->robot[i];
        /* A robot running a path hears nothing else: keep its radio watchdog fed. */
        if (r->active && !r->have_motion && (double)(now - r->last_tx_utime) >= c->cfg->keepalive * 1e6 &&
            (int64_t)(b.n + 1) * XB_FRAME_LEN <= room)
            status_request(&b, r, XB_STATUS_PAGE_BASIC, now);
    }
    if (now - c->last_poll_utime >= (frame ? cycle_us / 2 : gap_us) &&
        (int64_t)(b.n + 2 * c->cfg->polls_per_cycle) * XB_FRAME_LEN <= room) {
        polls(c, &b, now);
        c->last_poll_utime = now;
    }
    for (int i = 0; i < b.n; i++) {
        xb_frame_packet(&b.p[i], buf + (size_t)i * XB_FRAME_LEN);
        c->st.sent[XB_CMD_CODE(b.p[i].cmd)]++;
    }
    size_t bytes = (size_t)b.n * XB_FRAME_LEN;
    if (c->line_bps > 0 && bytes)
        c->line_free_utime = (c->line_free_utime > now ? c->line_free_utime : now) +
                             (int64_t)bytes * 1000000 / c->line_bps;
    c->st.cycles += !frame;
    c->st.pushes += frame;
    c->st.packets_out += b.n;
    c->st.bytes_out += (int64_t)bytes;
    if ((int64_t)bytes > c->st.max_cycle_bytes)
        c->st.max_cycle_bytes = (int64_t)bytes;
    return bytes;
}

size_t radio_core_cycle(radio_core_t *c, int64_t now, uint8_t *buf) { return build(c, now, buf, false); }

size_t radio_core_push(radio_core_t *c, int64_t now, uint8_t *buf) { return build(c, now, buf, true); }

void radio_core_set_line(radio_core_t *c, int baud) { c->line_bps = baud > 0 ? baud / 10 : 0; }

