#include "rc_recent.h"

static bool same_liss(const xb_lissajous_params_t *a, const xb_lissajous_params_t *b)
{
    return a->amp_x == b->amp_x && a->amp_y == b->amp_y && a->phase == b->phase && a->dur_x == b->dur_x &&
           a->dur_y == b->dur_y && a->periods == b->periods && a->x_min == b->x_min && a->x_max == b->x_max &&
           a->y_min == b->y_min && a->y_max == b->y_max && a->rotation == b->rotation;
}

static bool same_track(const xb_track_params_t *a, const xb_track_params_t *b)
{
    return a->kind == b->kind && a->chain == b->chain && a->length == b->length && a->direction == b->direction &&
           a->end_phi == b->end_phi && a->start_phi == b->start_phi && a->width == b->width && a->speed == b->speed;
}

static bool is_multipart(uint8_t code) { return code == XB_CMD_LISSAJOUS || code == XB_CMD_TRACK; }

bool rc_recent_seen(const rc_recent_t *r, const xb_msg_t *m, uint8_t tag, uint32_t now_ms)
{
    if (!is_multipart(m->code))
        return false;
    for (int i = 0; i < RC_RECENT_PATHS; i++) {
        const xb_msg_t *old = &r->e[i].msg;
        if (r->e[i].code != m->code || r->e[i].tag != tag || now_ms - r->e[i].ms > RC_RECENT_MS)
            continue;
        if (m->code == XB_CMD_LISSAJOUS ? same_liss(&old->u.liss, &m->u.liss) : same_track(&old->u.track, &m->u.track))
            return true;
    }
    return false;
}

void rc_recent_add(rc_recent_t *r, const xb_msg_t *m, uint8_t tag, uint32_t now_ms)
{
    if (!is_multipart(m->code))
        return;
    r->e[r->next].code = m->code;
    r->e[r->next].tag = tag;
    r->e[r->next].ms = now_ms;
    r->e[r->next].msg = *m;
    r->next = (uint8_t)((r->next + 1u) % RC_RECENT_PATHS);
}
