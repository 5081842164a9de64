#include "xb_protocol.h"

#include <math.h>
#include <string.h>

/* ---- scaled little-endian fields ---- */

static int put_i16(uint8_t *d, float v, float scale)
{
    float s = roundf(v * scale);
    if (!(s >= -32768.0f && s <= 32767.0f))
        return XB_ERR_RANGE;
    int16_t i = (int16_t)s;
    d[0] = (uint8_t)((uint16_t)i & 0xFF);
    d[1] = (uint8_t)((uint16_t)i >> 8);
    return XB_OK;
}

static int put_u16(uint8_t *d, float v, float scale)
{
    float s = roundf(v * scale);
    if (!(s >= 0.0f && s <= 65535.0f))
        return XB_ERR_RANGE;
    uint16_t u = (uint16_t)s;
    d[0] = (uint8_t)(u & 0xFF);
    d[1] = (uint8_t)(u >> 8);
    return XB_OK;
}

static int put_u8(uint8_t *d, float v, float scale)
{
    float s = roundf(v * scale);
    if (!(s >= 0.0f && s <= 255.0f))
        return XB_ERR_RANGE;
    *d = (uint8_t)s;
    return XB_OK;
}

static void put_raw16(uint8_t *d, uint16_t u)
{
    d[0] = (uint8_t)(u & 0xFF);
    d[1] = (uint8_t)(u >> 8);
}

static uint16_t get_raw16(const uint8_t *d) { return (uint16_t)(d[0] | (d[1] << 8)); }
static float get_i16(const uint8_t *d, float scale) { return (float)(int16_t)get_raw16(d) / scale; }
static float get_u16(const uint8_t *d, float scale) { return (float)get_raw16(d) / scale; }

/* Wire scales (units per LSB are their inverses). */
#define S_VOLT 1000.0f     /* mV */
#define S_WSPEED 100.0f    /* 0.01 rad/s */
#define S_WPOS 1000.0f     /* mrad */
#define S_MM 1000.0f       /* mm, mm/s */
#define S_ANGLE 10000.0f   /* 0.1 mrad, 0.1 mrad/s */
#define S_OMEGA 1000.0f    /* mrad/s */
#define S_TRACK_SPEED 50.0f /* 20 mm/s */
#define S_BATTERY 10.0f    /* 0.1 V */

static int put3_i16(uint8_t *d, const float v[3], float s0, float s1, float s2)
{
    int rc = put_i16(d, v[0], s0);
    if (rc == XB_OK) rc = put_i16(d + 2, v[1], s1);
    if (rc == XB_OK) rc = put_i16(d + 4, v[2], s2);
    return rc;
}

static void get3_i16(const uint8_t *d, float v[3], float s0, float s1, float s2)
{
    v[0] = get_i16(d, s0);
    v[1] = get_i16(d + 2, s1);
    v[2] = get_i16(d + 4, s2);
}

/* ---- encode ---- */

static int encode_lissajous(const xb_lissajous_params_t *l, uint8_t d[][XB_DATA_LEN])
{
    float amp[3] = {l->amp_x, l->amp_y, l->phase};
    int rc = put3_i16(d[0], amp, S_MM, S_MM, S_ANGLE);
    if (rc != XB_OK || l->dur_x == 0 || l->dur_y == 0)
        return rc != XB_OK ? rc : XB_ERR_RANGE;
    put_raw16(d[1], l->dur_x);
    put_raw16(d[1] + 2, l->dur_y);
    put_raw16(d[1] + 4, l->periods);
    put_raw16(d[2], l->x_min);
    put_raw16(d[2] + 2, l->x_max);
    put_raw16(d[2] + 4, l->y_min);
    put_raw16(d[3], l->y_max);
    rc = put_i16(d[3] + 2, l->rotation, S_OMEGA);
    d[3][4] = d[3][5] = 0;
    return rc;
}

static int encode_track(const xb_track_params_t *t, uint8_t d[][XB_DATA_LEN])
{
    if (t->kind >= XB_TRACK_KINDS)
        return XB_ERR_PARAM;
    int rc = put_u16(d[0], t->length, S_MM);
    if (rc == XB_OK) rc = put_i16(d[0] + 2, t->direction, S_ANGLE);
    if (rc == XB_OK) rc = put_i16(d[0] + 4, t->end_phi, S_ANGLE);
    if (rc == XB_OK) rc = put_i16(d[1], t->width, S_MM);
    if (rc == XB_OK) rc = put_i16(d[1] + 2, t->start_phi, S_ANGLE);
    if (rc == XB_OK) rc = put_u8(d[1] + 4, t->speed, S_TRACK_SPEED);
    d[1][5] = t->chain ? 1u : 0u;
    return rc;
}

static int encode_aux(const xb_aux_params_t *a, uint8_t *d)
{
    if (a->kick_mode > XB_KICK_ON_BARRIER || a->dribbler > XB_DRIBBLER_AUTO)
        return XB_ERR_PARAM;
    d[0] = a->kick_mode;
    int rc = put_u16(d + 1, a->kick_speed, S_MM);
    d[3] = a->dribbler;
    d[4] = a->stop_on_ball ? 1u : 0u;
    d[5] = 0;
    return rc;
}

static int encode_status(const xb_msg_t *m, uint8_t *param, uint8_t *d)
{
    *param = m->u.status.page;
    if (m->u.status.page == XB_STATUS_PAGE_BASIC) {
        const xb_status_basic_t *b = &m->u.status.basic;
        d[0] = b->level;
        d[1] = b->flags;
        int rc = put_u8(d + 2, b->battery, S_BATTERY);
        if (rc == XB_OK) rc = put_u8(d + 3, b->kicker_voltage, 1.0f);
        d[4] = b->accepted;
        d[5] = b->rejected;
        return rc;
    }
    if (m->u.status.page == XB_STATUS_PAGE_WHEELS)
        return put3_i16(d, m->u.status.wheel_speed, S_WSPEED, S_WSPEED, S_WSPEED);
    return XB_ERR_PARAM;
}

/* Single-packet payloads; *param is preset to 0. */
static int encode_single(const xb_msg_t *m, uint8_t *param, uint8_t *d)
{
    switch (m->code) {
    case XB_CMD_STOP: return XB_OK;
    case XB_CMD_VOLTAGE: return put3_i16(d, m->u.wheels, S_VOLT, S_VOLT, S_VOLT);
    case XB_CMD_WHEEL_SPEED: return put3_i16(d, m->u.wheels, S_WSPEED, S_WSPEED, S_WSPEED);
    case XB_CMD_WHEEL_POSITION: return put3_i16(d, m->u.wheels, S_WPOS, S_WPOS, S_WPOS);
    case XB_CMD_BODY_VELOCITY: {
        float v[3] = {m->u.vel.vx, m->u.vel.vy, m->u.vel.omega};
        return put3_i16(d, v, S_MM, S_MM, S_OMEGA);
    }
    case XB_CMD_LOCAL_POSITION: {
        float v[3] = {m->u.pos.dx, m->u.pos.dy, m->u.pos.dphi};
        return put3_i16(d, v, S_MM, S_MM, S_ANGLE);
    }
    case XB_CMD_AUX: return encode_aux(&m->u.aux, d);
    case XB_CMD_POSE: {
        /* The heading goes out wrapped, so any unwrapped angle fits. */
        float phi = m->u.pose.phi;
        if (!isfinite(phi))
            return XB_ERR_RANGE;
        phi = remainderf(phi, 6.28318531f);
        float v[3] = {m->u.pose.x, m->u.pose.y, phi};
        *param = m->u.pose.age_ms;
        return put3_i16(d, v, S_MM, S_MM, S_ANGLE);
    }
    case XB_CMD_PARAM: {
        if (m->u.param.id >= XB_PARAM_COUNT)
            return XB_ERR_PARAM;
        *param = m->u.param.id;
        uint32_t bits;
        memcpy(&bits, &m->u.param.value, 4);
        for (int i = 0; i < 4; i++)
            d[i] = (uint8_t)(bits >> (8 * i));
        return isfinite(m->u.param.value) ? XB_OK : XB_ERR_RANGE;
    }
    case XB_CMD_STATUS_REQUEST:
        if (m->u.status_page >= XB_STATUS_PAGES)
            return XB_ERR_PARAM;
        *param = m->u.status_page;
        return XB_OK;
    case XB_CMD_STATUS: return encode_status(m, param, d);
    case XB_CMD_ACK:
        d[0] = m->u.ack.cmd;
        d[1] = m->u.ack.param;
        d[2] = m->u.ack.accepted;
        return XB_OK;
    default: return XB_ERR_CMD;
    }
}

int xb_encode(const xb_msg_t *m, uint8_t tag, xb_packet_t out[XB_MAX_PARTS])
{
    uint8_t data[XB_MAX_PARTS][XB_DATA_LEN];
    uint8_t param = 0, low = 0;
    int n = 1, rc;
    memset(data, 0, sizeof data);
    if (m->code == XB_CMD_LISSAJOUS) {
        n = XB_LISSAJOUS_PARTS;
        rc = encode_lissajous(&m->u.liss, data);
    } else if (m->code == XB_CMD_TRACK) {
        n = XB_TRACK_PARTS;
        low = m->u.track.kind;
        rc = encode_track(&m->u.track, data);
    } else {
        rc = encode_single(m, &param, data[0]);
    }
    if (rc != XB_OK)
        return rc;
    bool reply = m->code >= XB_CMD_STATUS;
    for (int i = 0; i < n; i++) {
        out[i].dst = m->dst;
        out[i].src = m->src;
        out[i].cmd = (uint8_t)(m->code | (m->want_ack && !reply ? XB_CMD_ACK_FLAG : 0u));
        out[i].param = n > 1 ? XB_MAKE_PARAM(tag, i, low) : param;
        memcpy(out[i].data, data[i], XB_DATA_LEN);
        rc = xb_packet_validate(&out[i]);
        if (rc != XB_OK)
            return rc;
    }
    return n;
}

/* ---- decode ---- */

void xb_assembler_init(xb_assembler_t *a)
{
    memset(a, 0, sizeof *a);
}

static void decode_lissajous(uint8_t d[][XB_DATA_LEN], xb_lissajous_params_t *l)
{
    l->amp_x = get_i16(d[0], S_MM);
    l->amp_y = get_i16(d[0] + 2, S_MM);
    l->phase = get_i16(d[0] + 4, S_ANGLE);
    l->dur_x = get_raw16(d[1]);
    l->dur_y = get_raw16(d[1] + 2);
    l->periods = get_raw16(d[1] + 4);
    l->x_min = get_raw16(d[2]);
    l->x_max = get_raw16(d[2] + 2);
    l->y_min = get_raw16(d[2] + 4);
    l->y_max = get_raw16(d[3]);
    l->rotation = get_i16(d[3] + 2, S_OMEGA);
}

static void decode_track(uint8_t kind, uint8_t d[][XB_DATA_LEN], xb_track_params_t *t)
{
    t->kind = kind;
    t->length = get_u16(d[0], S_MM);
    t->direction = get_i16(d[0] + 2, S_ANGLE);
    t->end_phi = get_i16(d[0] + 4, S_ANGLE);
    t->width = get_i16(d[1], S_MM);
    t->start_phi = get_i16(d[1] + 2, S_ANGLE);
    t->speed = (float)d[1][4] / S_TRACK_SPEED;
    t->chain = (d[1][5] & 1u) != 0;
}

/* Parts must arrive in order 0..n-1 with one tag; part 0 restarts. */
static int decode_multipart(xb_assembler_t *a, const xb_packet_t *p, xb_msg_t *out)
{
    uint8_t code = XB_CMD_CODE(p->cmd);
    int n = code == XB_CMD_LISSAJOUS ? XB_LISSAJOUS_PARTS : XB_TRACK_PARTS;
    uint8_t tag = XB_PARAM_TAG(p->param), part = XB_PARAM_PART(p->param), low = XB_PARAM_LOW(p->param);
    if (part >= n || (code == XB_CMD_LISSAJOUS && low != 0) || (code == XB_CMD_TRACK && low >= XB_TRACK_KINDS))
        return XB_ERR_PARAM;
    if (part == 0) {
        a->code = code;
        a->tag = tag;
        a->low = low;
        a->have = 0;
    } else if (a->code != code || a->tag != tag || a->low != low || a->have != part) {
        a->have = 0;
        return XB_ERR_PART;
    }
    memcpy(a->parts[part], p->data, XB_DATA_LEN);
    a->have = (uint8_t)(part + 1);
    if (a->have < n)
        return 0;
    a->have = 0;
    if (code == XB_CMD_LISSAJOUS) {
        decode_lissajous(a->parts, &out->u.liss);
        if (out->u.liss.dur_x == 0 || out->u.liss.dur_y == 0)
            return XB_ERR_RANGE;
    } else {
        decode_track(low, a->parts, &out->u.track);
    }
    return 1;
}

static int decode_single(const xb_packet_t *p, xb_msg_t *m)
{
    const uint8_t *d = p->data;
    switch (m->code) {
    case XB_CMD_STOP: return 1;
    case XB_CMD_VOLTAGE: get3_i16(d, m->u.wheels, S_VOLT, S_VOLT, S_VOLT); return 1;
    case XB_CMD_WHEEL_SPEED: get3_i16(d, m->u.wheels, S_WSPEED, S_WSPEED, S_WSPEED); return 1;
    case XB_CMD_WHEEL_POSITION: get3_i16(d, m->u.wheels, S_WPOS, S_WPOS, S_WPOS); return 1;
    case XB_CMD_BODY_VELOCITY:
        m->u.vel.vx = get_i16(d, S_MM);
        m->u.vel.vy = get_i16(d + 2, S_MM);
        m->u.vel.omega = get_i16(d + 4, S_OMEGA);
        return 1;
    case XB_CMD_LOCAL_POSITION:
        m->u.pos.dx = get_i16(d, S_MM);
        m->u.pos.dy = get_i16(d + 2, S_MM);
        m->u.pos.dphi = get_i16(d + 4, S_ANGLE);
        return 1;
    case XB_CMD_AUX:
        if (d[0] > XB_KICK_ON_BARRIER || d[3] > XB_DRIBBLER_AUTO || d[4] > 1)
            return XB_ERR_PARAM;
        m->u.aux.kick_mode = d[0];
        m->u.aux.kick_speed = get_u16(d + 1, S_MM);
        m->u.aux.dribbler = d[3];
        m->u.aux.stop_on_ball = d[4] != 0;
        return 1;
    case XB_CMD_POSE:
        m->u.pose.x = get_i16(d, S_MM);
        m->u.pose.y = get_i16(d + 2, S_MM);
        m->u.pose.phi = get_i16(d + 4, S_ANGLE);
        m->u.pose.age_ms = p->param;
        /* |phi| <= pi on the wire: 31416 of the int16 range. */
        return fabsf(m->u.pose.phi) <= 3.1416f ? 1 : XB_ERR_RANGE;
    case XB_CMD_PARAM: {
        if (p->param >= XB_PARAM_COUNT)
            return XB_ERR_PARAM;
        uint32_t bits = (uint32_t)d[0] | (uint32_t)d[1] << 8 | (uint32_t)d[2] << 16 | (uint32_t)d[3] << 24;
        m->u.param.id = p->param;
        memcpy(&m->u.param.value, &bits, 4);
        return isfinite(m->u.param.value) ? 1 : XB_ERR_RANGE;
    }
    case XB_CMD_STATUS_REQUEST:
        if (p->param >= XB_STATUS_PAGES)
            return XB_ERR_PARAM;
        m->u.status_page = p->param;
        return 1;
    case XB_CMD_STATUS:
        m->u.status.page = p->param;
        if (p->param == XB_STATUS_PAGE_BASIC) {
            xb_status_basic_t *b = &m->u.status.basic;
            b->level = d[0];
            b->flags = d[1];
            b->battery = (float)d[2] / S_BATTERY;
            b->kicker_voltage = (float)d[3];
            b->accepted = d[4];
            b->rejected = d[5];
            return 1;
        }
        if (p->param == XB_STATUS_PAGE_WHEELS) {
            get3_i16(d, m->u.status.wheel_speed, S_WSPEED, S_WSPEED, S_WSPEED);
            return 1;
        }
        return XB_ERR_PARAM;
    case XB_CMD_ACK:
        m->u.ack.cmd = d[0];
        m->u.ack.param = d[1];
        m->u.ack.accepted = d[2];
        return 1;
    default: return XB_ERR_CMD;
    }
}

int xb_decode(xb_assembler_t *a, const xb_packet_t *p, xb_msg_t *out)
{
    int rc = xb_packet_validate(p);
    if (rc != XB_OK)
        return rc;
    out->code = XB_CMD_CODE(p->cmd);
    out->dst = p->dst;
    out->src = p->src;
    out->want_ack = (p->cmd & XB_CMD_ACK_FLAG) != 0;
    if (out->code == XB_CMD_LISSAJOUS || out->code == XB_CMD_TRACK)
        return decode_multipart(a, p, out);
    /* Single-packet commands other than PARAM, POSE and STATUS* leave the parameter byte 0. */
    if (p->param != 0 && out->code != XB_CMD_PARAM && out->code != XB_CMD_STATUS_REQUEST &&
        out->code != XB_CMD_STATUS && out->code != XB_CMD_POSE)
        return XB_ERR_PARAM;
    return decode_single(p, out);
}
