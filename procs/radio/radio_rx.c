/* Reply side of radio_core: the robots' bytes, deframed and decoded exactly
 * as they come off the serial line (or PACKETS_REPLY from the simulator). */
#include <stdio.h>
#include <string.h>

#include "radio_core.h"

void radio_core_link_reset(radio_core_t *c)
{
    uint32_t rejected = c->rx.rejected;
    xb_deframer_init(&c->rx);
    c->rx.rejected = rejected;
    xb_assembler_init(&c->rx_asm);
}

static void fill_status(const radio_robot_t *r, const xb_status_basic_t *b, xb_robot_status_t *s)
{
    memset(s, 0, sizeof *s);
    s->team = (int8_t)xb_addr_team(r->addr);
    s->id = (int8_t)xb_addr_id(r->addr);
    s->level = (int8_t)b->level;
    s->watchdog = (b->flags & XB_STATUS_WATCHDOG) != 0;
    s->ball = (b->flags & XB_STATUS_BALL) != 0;
    s->kicker_ready = (b->flags & XB_STATUS_KICKER_READY) != 0;
    s->dribbler = (b->flags & XB_STATUS_DRIBBLER) != 0;
    s->busy = (b->flags & XB_STATUS_BUSY) != 0;
    s->battery = b->battery;
    s->kicker_voltage = b->kicker_voltage;
    s->accepted = b->accepted;
    s->rejected = b->rejected;
    for (int i = 0; i < 3; i++)
        s->wheel_speed[i] = r->wheel_speed[i];
}

static void on_ack(radio_core_t *c, radio_robot_t *r, const xb_msg_t *m)
{
    uint8_t code = XB_CMD_CODE(m->u.ack.cmd);
    if (code >= RADIO_CODES) {
        c->st.unexpected++;
        return;
    }
    c->st.acked[code]++;
    if (!m->u.ack.accepted)
        c->st.nacked++;
    radio_robot_ack(r, code, m->u.ack.param);
}

/* Returns 1 when a STATUS page 0 filled *out. */
static int on_packet(radio_core_t *c, const xb_packet_t *p, int64_t now, xb_robot_status_t *out)
{
    xb_msg_t m;
    int rc = xb_decode(&c->rx_asm, p, &m);
    if (rc < 0) {
        c->st.replies_bad++;
        radio_core_report(c, 1, "reply from 0x%02x rejected: %s", p->src, xb_strerror(rc));
        return 0;
    }
    if (m.code != XB_CMD_STATUS && m.code != XB_CMD_ACK) {
        c->st.unexpected++; /* a master packet: an echoing line or a second master */
        return 0;
    }
    c->st.replies++;
    radio_robot_t *r = &c->robot[m.src & 0x1F];
    r->known = true;
    if (m.code == XB_CMD_ACK) {
        on_ack(c, r, &m);
        return 0;
    }
    if (m.u.status.page == XB_STATUS_PAGE_WHEELS) {
        memcpy(r->wheel_speed, m.u.status.wheel_speed, sizeof r->wheel_speed);
        return 0;
    }
    /* The firmware watchdog stopped a path the radio still wants (the line
     * was down longer than watchdog_ms): run it again.  A path that simply
     * ended leaves the flag clear, so finished figures are not restarted. */
    if ((m.u.status.basic.flags & XB_STATUS_WATCHDOG) && r->active && radio_level_is_path(r->level) &&
        r->path.state == RADIO_SLOT_IDLE && r->path.n > 0) {
        r->path.state = RADIO_SLOT_DUE;
        r->path.tries = 0;
        c->st.path_restarts++;
    }
    fill_status(r, &m.u.status.basic, out);
    out->utime = now;
    out->seq = c->status_seq++;
    c->st.status_out++;
    return 1;
}

int radio_core_rx(radio_core_t *c, const uint8_t *bytes, size_t n, int64_t now, xb_robot_status_t *out, int max)
{
    int k = 0;
    for (size_t i = 0; i < n; i++) {
        xb_packet_t p;
        xb_robot_status_t spare; /* acks still count when out is full */
        if (xb_deframer_push(&c->rx, bytes[i], &p))
            k += on_packet(c, &p, now, k < max ? &out[k] : &spare) && k < max;
    }
    uint32_t rejected = c->rx.rejected - c->rx_rejected_seen;
    if (rejected) {
        c->rx_rejected_seen = c->rx.rejected;
        c->st.replies_bad += rejected;
        radio_core_report(c, (int)rejected, "%u corrupt reply frame(s) on the line (last: %s)", rejected,
                          xb_strerror(c->rx.last_error));
    }
    return k;
}

double radio_airtime(size_t bytes, int baud) { return baud > 0 ? (double)bytes * 10.0 / baud : 0.0; }

static const char *const code_names[RADIO_CODES] = {
    "stop", "voltage", "wheel_speed", "wheel_position", "body_velocity", "local_position",
    "lissajous", "track", "aux", "param", "status_request", "pose",
};

static size_t put(char *buf, size_t len, size_t at, const char *key, int64_t v)
{
    if (at < len)
        at += (size_t)snprintf(buf + at, len - at, "%s%s=%lld", at ? " " : "", key, (long long)v);
    return at;
}

void radio_stats_format(const radio_stats_t *s, char *buf, size_t len)
{
    size_t at = 0;
    buf[0] = 0;
    at = put(buf, len, at, "cycles", s->cycles);
    at = put(buf, len, at, "pushes", s->pushes);
    at = put(buf, len, at, "bytes", s->bytes_out);
    at = put(buf, len, at, "packets", s->packets_out);
    at = put(buf, len, at, "max_cycle_bytes", s->max_cycle_bytes);
    for (int i = 0; i < RADIO_CODES; i++) {
        char key[40];
        snprintf(key, sizeof key, "sent_%s", code_names[i]);
        at = put(buf, len, at, key, s->sent[i]);
        snprintf(key, sizeof key, "acked_%s", code_names[i]);
        at = put(buf, len, at, key, s->acked[i]);
    }
    at = put(buf, len, at, "nacked", s->nacked);
    at = put(buf, len, at, "poses_stale", s->poses_stale);
    at = put(buf, len, at, "ack_lost", s->ack_lost);
    at = put(buf, len, at, "resent", s->resent);
    at = put(buf, len, at, "refused", s->refused);
    at = put(buf, len, at, "invalid", s->invalid);
    at = put(buf, len, at, "clamped", s->clamped);
    at = put(buf, len, at, "timeouts", s->timeouts);
    at = put(buf, len, at, "polls", s->polls);
    at = put(buf, len, at, "status", s->status_out);
    at = put(buf, len, at, "replies", s->replies);
    at = put(buf, len, at, "replies_bad", s->replies_bad);
    at = put(buf, len, at, "unexpected", s->unexpected);
    at = put(buf, len, at, "path_restarts", s->path_restarts);
    put(buf, len, at, "deferred", s->deferred);
}
