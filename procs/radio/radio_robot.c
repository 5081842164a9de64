#include "radio_robot.h"

#include <string.h>

void radio_robot_init(radio_robot_t *r, uint8_t addr)
{
    memset(r, 0, sizeof *r);
    r->addr = addr;
    r->level = -1;
}

/* Two messages are the same command when their wire bytes are. */
bool radio_same_wire(const xb_msg_t *a, const xb_msg_t *b)
{
    xb_packet_t pa[XB_MAX_PARTS], pb[XB_MAX_PARTS];
    int na = xb_encode(a, 0, pa), nb = xb_encode(b, 0, pb);
    return na > 0 && na == nb && !memcmp(pa, pb, sizeof pa[0] * (size_t)na);
}

static bool same_path(const radio_slot_t *s, const radio_want_t *w)
{
    if (s->n != w->num_path)
        return false;
    for (int i = 0; i < s->n; i++)
        if (!radio_same_wire(&s->msg[i], &w->path[i]))
            return false;
    return true;
}

static void slot_load(radio_slot_t *s, const xb_msg_t *msgs, int n)
{
    memset(s, 0, sizeof *s);
    memcpy(s->msg, msgs, sizeof msgs[0] * (size_t)n);
    s->n = n;
    s->state = RADIO_SLOT_DUE;
}

void radio_robot_apply(radio_robot_t *r, const radio_want_t *w, int64_t now)
{
    bool fresh_level = !r->active || w->level != r->level;
    r->known = r->active = true;
    r->last_cmd_utime = now;
    r->stop.state = RADIO_SLOT_IDLE;
    r->have_motion = radio_level_is_motion(w->level);
    if (r->have_motion) {
        r->motion = w->motion;
        r->fresh = true;
        r->path.state = RADIO_SLOT_IDLE;
    } else if (radio_level_is_path(w->level) && (fresh_level || !same_path(&r->path, w))) {
        /* The firmware runs a path by itself: send it once per change. */
        slot_load(&r->path, w->path, w->num_path);
    }
    r->level = w->level;
    if (w->have_pose) {
        r->pose = w->pose;
        r->pose_utime = w->pose_utime;
        r->pose_due = true;
    }
    if (!r->have_aux || !radio_same_wire(&r->want_aux, &w->aux)) {
        r->want_aux = w->aux;
        r->have_aux = true;
        slot_load(&r->aux, &w->aux, 1);
    }
}

void radio_robot_refresh_aux(radio_robot_t *r)
{
    xb_msg_t m = r->want_aux;
    if (m.u.aux.kick_mode == XB_KICK_NOW)
        m.u.aux.kick_mode = XB_KICK_OFF;
    slot_load(&r->aux, &m, 1);
}

void radio_robot_timeout(radio_robot_t *r)
{
    xb_msg_t stop;
    memset(&stop, 0, sizeof stop);
    stop.code = XB_CMD_STOP;
    stop.dst = r->addr;
    stop.src = XB_ADDR_MASTER;
    r->active = false;
    r->have_motion = false;
    r->fresh = false;
    r->have_sent_motion = false;
    r->path.state = RADIO_SLOT_IDLE;
    r->aux.state = RADIO_SLOT_IDLE;
    r->have_aux = false;
    r->pose_due = false;
    r->level = XB_LEVEL_STOP;
    slot_load(&r->stop, &stop, 1);
}

static int expire_slot(radio_slot_t *s, int64_t now, double ack_timeout, int retries)
{
    if (s->state != RADIO_SLOT_WAIT || (double)(now - s->sent_utime) < ack_timeout * 1e6)
        return 0;
    if (s->tries <= retries) {
        s->state = RADIO_SLOT_DUE;
        return 0;
    }
    s->state = RADIO_SLOT_IDLE;
    int lost = 0;
    for (int i = 0; i < s->n; i++)
        lost += !(s->acked & (1u << i));
    return lost;
}

int radio_robot_expire(radio_robot_t *r, int64_t now, double ack_timeout, int retries)
{
    return expire_slot(&r->stop, now, ack_timeout, retries) + expire_slot(&r->path, now, ack_timeout, retries) +
           expire_slot(&r->aux, now, ack_timeout, retries);
}

static bool ack_slot(radio_slot_t *s, uint8_t code, uint8_t param)
{
    if (s->state != RADIO_SLOT_WAIT)
        return false;
    for (int i = 0; i < s->n; i++) {
        bool multipart = s->msg[i].code == XB_CMD_LISSAJOUS || s->msg[i].code == XB_CMD_TRACK;
        if ((s->acked & (1u << i)) || s->msg[i].code != code || (multipart && XB_PARAM_TAG(param) != s->tag[i]))
            continue;
        s->acked |= (uint8_t)(1u << i);
        if (s->acked == (1u << s->n) - 1u)
            s->state = RADIO_SLOT_IDLE;
        return true;
    }
    return false;
}

bool radio_robot_ack(radio_robot_t *r, uint8_t code, uint8_t param)
{
    return ack_slot(&r->stop, code, param) || ack_slot(&r->path, code, param) || ack_slot(&r->aux, code, param);
}

/* A first send takes fresh tags.  A retry keeps the tags and sends only the
 * unacknowledged messages: the firmware ignores a repeat with the same tag
 * and content, so an element whose ACK alone was lost never runs twice. */
int radio_slot_emit(radio_slot_t *s, radio_robot_t *r, int64_t now, xb_packet_t *out, int cap)
{
    xb_packet_t tmp[RADIO_MAX_TRACK][XB_MAX_PARTS];
    uint8_t tags[RADIO_MAX_TRACK];
    int count[RADIO_MAX_TRACK], total = 0;
    bool retry = s->tries > 0;
    uint8_t tag = r->next_tag;
    for (int i = 0; i < s->n; i++) {
        xb_msg_t m = s->msg[i];
        m.want_ack = true;
        tags[i] = retry ? s->tag[i] : tag;
        count[i] = retry && (s->acked & (1u << i)) ? 0 : xb_encode(&m, tags[i], tmp[i]);
        if (count[i] < 0)
            return count[i];
        if (!retry && count[i] > 1)
            tag = (uint8_t)((tag + 1) & 3u);
        total += count[i];
    }
    if (total > cap)
        return 0;
    for (int i = 0, k = 0; i < s->n; k += count[i], i++)
        memcpy(out + k, tmp[i], sizeof tmp[i][0] * (size_t)count[i]);
    if (!retry) {
        memcpy(s->tag, tags, sizeof tags[0] * (size_t)s->n);
        r->next_tag = tag;
        s->acked = 0;
    }
    s->tries++;
    s->sent_utime = now;
    s->state = RADIO_SLOT_WAIT;
    return total;
}
