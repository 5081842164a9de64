/* Clamping commands to the robot's limits (radio_limits.h). */
#include "radio_limits.h"

#include <math.h>
#include <string.h>

#include "xb_sane.h"

/* A local position target further than a Division B field's diagonal is no target. */
#define RADIO_MAX_DISTANCE 11.0

/* Volts, rad/s or radians at a wheel: far beyond the drive battery and the motors. */
#define RADIO_ABSURD_WHEEL 1000.0

static bool within(double v, double lim) { return fabs(v) <= lim; }

const char *radio_limits_absurd(const xb_robot_command_t *c)
{
    for (int i = 0; i < 3; i++)
        if (!within(c->wheel[i], RADIO_ABSURD_WHEEL))
            return "wheel";
    if (!within(c->vx, XB_SANE_MAX_SPEED) || !within(c->vy, XB_SANE_MAX_SPEED))
        return "vx / vy";
    if (!within(c->omega, XB_SANE_MAX_OMEGA))
        return "omega";
    if (!within(c->dx, 2 * XB_SANE_MAX_COORD) || !within(c->dy, 2 * XB_SANE_MAX_COORD) || !within(c->dphi, 100))
        return "dx / dy / dphi";
    if (!within(c->kick_speed, XB_SANE_MAX_SPEED))
        return "kick_speed";
    const xb_lissajous_t *l = &c->lissajous;
    if (!within(l->amp_x, XB_SANE_MAX_COORD) || !within(l->amp_y, XB_SANE_MAX_COORD) ||
        !within(l->rotation, XB_SANE_MAX_OMEGA))
        return "lissajous";
    for (int i = 0; i < c->num_track; i++)
        if (!within(c->track[i].length, 2 * XB_SANE_MAX_COORD) || !within(c->track[i].speed, XB_SANE_MAX_SPEED) ||
            !within(c->track[i].width, XB_SANE_MAX_COORD))
            return "track element";
    return NULL;
}

void radio_limits_none(radio_limits_t *l) { memset(l, 0, sizeof *l); }

void radio_limits_from_robot(const xb_robot_params_t *p, radio_limits_t *l)
{
    l->voltage = p->battery_voltage;
    l->wheel_speed = p->battery_voltage / (p->motor.torque_constant * p->motor.gear_ratio);
    l->speed = p->control.max_speed;
    l->omega = p->control.max_speed / fmax(p->wheel_a, p->wheel_b);
    l->distance = RADIO_MAX_DISTANCE;
    l->kick_speed = p->kicker.ball_speed_max;
}

static int clamp1(double *v, double lim)
{
    if (lim <= 0 || fabs(*v) <= lim)
        return 0;
    *v = copysign(lim, *v);
    return 1;
}

/* Scales (x, y) down to length lim, keeping the direction. */
static int clamp2(double *x, double *y, double lim)
{
    double n = hypot(*x, *y);
    if (lim <= 0 || n <= lim)
        return 0;
    *x *= lim / n;
    *y *= lim / n;
    return 1;
}

int radio_limits_clamp(const radio_limits_t *l, xb_robot_command_t *c)
{
    int n = 0;
    switch (c->level) {
    case XB_ROBOT_COMMAND_T_LEVEL_VOLTAGE:
        for (int i = 0; i < 3; i++)
            n += clamp1(&c->wheel[i], l->voltage);
        break;
    case XB_ROBOT_COMMAND_T_LEVEL_WHEEL_SPEED:
        for (int i = 0; i < 3; i++)
            n += clamp1(&c->wheel[i], l->wheel_speed);
        break;
    case XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY:
        n += clamp2(&c->vx, &c->vy, l->speed);
        n += clamp1(&c->omega, l->omega);
        break;
    case XB_ROBOT_COMMAND_T_LEVEL_LOCAL_POSITION:
        n += clamp2(&c->dx, &c->dy, l->distance);
        break;
    case XB_ROBOT_COMMAND_T_LEVEL_TRACK:
        for (int i = 0; i < c->num_track; i++)
            n += clamp1(&c->track[i].speed, l->speed);
        break;
    default: break;
    }
    if (c->kick_speed > 0)
        n += clamp1(&c->kick_speed, l->kick_speed);
    return n;
}
