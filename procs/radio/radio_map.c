#include "radio_map.h"

#include <math.h>
#include <string.h>

bool radio_level_is_path(int level)
{
    return level == XB_ROBOT_COMMAND_T_LEVEL_LISSAJOUS || level == XB_ROBOT_COMMAND_T_LEVEL_TRACK;
}

bool radio_level_is_motion(int level) { return level >= XB_ROBOT_COMMAND_T_LEVEL_STOP && level <= XB_ROBOT_COMMAND_T_LEVEL_LOCAL_POSITION; }

static int ticks(double seconds, uint16_t *out)
{
    double t = round(seconds / XB_GENERATOR_TICK_S);
    if (!(t >= 1.0 && t <= 65535.0))
        return XB_ERR_RANGE;
    *out = (uint16_t)t;
    return XB_OK;
}

/* A window [start, end] as fractions of a period of dur ticks. */
static int window(double start, double end, uint16_t dur, uint16_t *lo, uint16_t *hi)
{
    if (!(start >= 0.0 && start <= end && end <= 1.0))
        return XB_ERR_RANGE;
    *lo = (uint16_t)lround(start * dur);
    *hi = (uint16_t)lround(end * dur);
    return XB_OK;
}

int radio_map_lissajous(const xb_lissajous_t *l, xb_lissajous_params_t *o)
{
    memset(o, 0, sizeof *o);
    if (ticks(l->period_x, &o->dur_x) || ticks(l->period_y, &o->dur_y) || l->periods < 0 ||
        window(l->start_x, l->end_x, o->dur_x, &o->x_min, &o->x_max) ||
        window(l->start_y, l->end_y, o->dur_y, &o->y_min, &o->y_max))
        return XB_ERR_RANGE;
    o->amp_x = (float)l->amp_x;
    o->amp_y = (float)l->amp_y;
    o->phase = (float)l->phase;
    o->periods = (uint16_t)l->periods;
    o->rotation = (float)l->rotation;
    return XB_OK;
}

int radio_map_track(const xb_track_element_t *t, xb_track_params_t *o)
{
    memset(o, 0, sizeof *o);
    if (t->kind < 0 || t->kind >= XB_TRACK_KINDS)
        return XB_ERR_PARAM;
    o->kind = (uint8_t)t->kind;
    o->chain = t->chain != 0;
    o->length = (float)t->length;
    o->direction = (float)t->direction;
    o->end_phi = (float)t->end_phi;
    o->start_phi = (float)t->start_phi;
    o->width = (float)t->width;
    o->speed = (float)t->speed;
    return XB_OK;
}

static void set3(float out[3], const double in[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = (float)in[i];
}

/* Velocity-type level -> motion message; RoboCon code = LEVEL_* number. */
static void map_motion(const xb_robot_command_t *c, xb_msg_t *m)
{
    m->code = (uint8_t)c->level;
    switch (c->level) {
    case XB_ROBOT_COMMAND_T_LEVEL_VOLTAGE:
    case XB_ROBOT_COMMAND_T_LEVEL_WHEEL_SPEED:
    case XB_ROBOT_COMMAND_T_LEVEL_WHEEL_POSITION: set3(m->u.wheels, c->wheel); break;
    case XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY:
        m->u.vel.vx = (float)c->vx;
        m->u.vel.vy = (float)c->vy;
        m->u.vel.omega = (float)c->omega;
        break;
    case XB_ROBOT_COMMAND_T_LEVEL_LOCAL_POSITION:
        m->u.pos.dx = (float)c->dx;
        m->u.pos.dy = (float)c->dy;
        m->u.pos.dphi = (float)c->dphi;
        break;
    default: break;
    }
}

static int map_path(const xb_robot_command_t *c, radio_want_t *w, const char **why)
{
    if (c->level == XB_ROBOT_COMMAND_T_LEVEL_LISSAJOUS) {
        w->num_path = 1;
        w->path[0].code = XB_CMD_LISSAJOUS;
        *why = "lissajous (periods 0.02..1310 s, 0 <= start <= end <= 1, periods >= 0)";
        return radio_map_lissajous(&c->lissajous, &w->path[0].u.liss);
    }
    if (c->num_track < 1 || c->num_track > RADIO_MAX_TRACK) {
        *why = "num_track (1..4 elements)";
        return XB_ERR_RANGE;
    }
    w->num_path = c->num_track;
    for (int i = 0; i < c->num_track; i++) {
        w->path[i].code = XB_CMD_TRACK;
        *why = "track element kind";
        int rc = radio_map_track(&c->track[i], &w->path[i].u.track);
        if (rc != XB_OK)
            return rc;
    }
    return XB_OK;
}

static int map_aux(const xb_robot_command_t *c, xb_msg_t *m, const char **why)
{
    m->code = XB_CMD_AUX;
    *why = "kick_mode / dribbler / kick_speed";
    if (c->kick_mode < XB_KICK_OFF || c->kick_mode > XB_KICK_ON_BARRIER || c->dribbler < XB_DRIBBLER_OFF ||
        c->dribbler > XB_DRIBBLER_AUTO || !(c->kick_speed >= 0.0 && c->kick_speed <= 6.5))
        return XB_ERR_RANGE;
    m->u.aux.kick_mode = (uint8_t)c->kick_mode;
    m->u.aux.kick_speed = (float)c->kick_speed;
    m->u.aux.dribbler = (uint8_t)c->dribbler;
    m->u.aux.stop_on_ball = c->stop_on_ball != 0;
    return XB_OK;
}

static int map_pose(const xb_robot_command_t *c, radio_want_t *w, const char **why)
{
    w->have_pose = c->pose_valid != 0;
    if (!w->have_pose)
        return XB_OK;
    *why = "pose (x, y within 32.7 m, finite phi, pose_utime > 0)";
    if (!(fabs(c->pose_x) <= 32.7 && fabs(c->pose_y) <= 32.7 && isfinite(c->pose_phi) && c->pose_utime > 0))
        return XB_ERR_RANGE;
    w->pose.code = XB_CMD_POSE;
    w->pose.u.pose.x = (float)c->pose_x;
    w->pose.u.pose.y = (float)c->pose_y;
    w->pose.u.pose.phi = (float)remainder(c->pose_phi, 2.0 * M_PI);
    w->pose_utime = c->pose_utime;
    return XB_OK;
}

int radio_map_pose_age(xb_msg_t *pose, int64_t pose_utime, int64_t now)
{
    int64_t ms = (now - pose_utime + 500) / 1000;
    if (now < pose_utime || ms > 255)
        return XB_ERR_RANGE;
    pose->u.pose.age_ms = (uint8_t)ms;
    return XB_OK;
}

/* Encoding is the range check: the codec refuses what its fields cannot hold. */
static int check_encodes(const xb_msg_t *m, const char **why, const char *field)
{
    xb_packet_t p[XB_MAX_PARTS];
    int n = xb_encode(m, 0, p);
    if (n < 0)
        *why = field;
    return n < 0 ? n : XB_OK;
}

int radio_map_command(const xb_robot_command_t *c, uint8_t dst, radio_want_t *w, const char **why)
{
    memset(w, 0, sizeof *w);
    w->level = c->level;
    if (c->level < XB_ROBOT_COMMAND_T_LEVEL_STOP || c->level > XB_ROBOT_COMMAND_T_LEVEL_NONE) {
        *why = "level";
        return XB_ERR_CMD;
    }
    int rc = map_aux(c, &w->aux, why);
    if (rc == XB_OK)
        rc = map_pose(c, w, why);
    if (rc == XB_OK && radio_level_is_path(c->level))
        rc = map_path(c, w, why);
    else if (rc == XB_OK && radio_level_is_motion(c->level))
        map_motion(c, &w->motion);
    xb_msg_t *all[3 + RADIO_MAX_TRACK] = {&w->aux, &w->motion, &w->pose};
    for (int i = 0; i < w->num_path; i++)
        all[3 + i] = &w->path[i];
    for (int i = 0; i < 3 + w->num_path; i++) {
        all[i]->dst = dst;
        all[i]->src = XB_ADDR_MASTER;
    }
    if (rc == XB_OK)
        rc = check_encodes(&w->aux, why, "kick_speed");
    if (rc == XB_OK && radio_level_is_motion(c->level))
        rc = check_encodes(&w->motion, why, "motion values (outside the wire range of the level)");
    for (int i = 0; rc == XB_OK && i < w->num_path; i++)
        rc = check_encodes(&w->path[i], why, "path values (outside the wire range)");
    return rc;
}
