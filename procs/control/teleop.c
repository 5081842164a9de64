#include "teleop.h"

#include <math.h>
#include <string.h>

void teleop_init(teleop_t *t)
{
    memset(t, 0, sizeof *t);
    t->v_step = 0.25;
    t->w_step = 1.0;
    t->v_max = 2.0;
    t->w_max = 6.0;
}

static double bump(double v, double step, double max) { return fmax(-max, fmin(max, v + step)); }

bool teleop_key(teleop_t *t, int key)
{
    switch (key) {
    case 'w': t->vx = bump(t->vx, t->v_step, t->v_max); return true;
    case 's': t->vx = bump(t->vx, -t->v_step, t->v_max); return true;
    case 'a': t->vy = bump(t->vy, t->v_step, t->v_max); return true;
    case 'd': t->vy = bump(t->vy, -t->v_step, t->v_max); return true;
    case 'q': t->omega = bump(t->omega, t->w_step, t->w_max); return true;
    case 'e': t->omega = bump(t->omega, -t->w_step, t->w_max); return true;
    case ' ': t->vx = t->vy = t->omega = 0; return true;
    case 'k': t->kick = true; return true;
    case 'f': t->dribbler = !t->dribbler; return true;
    case 'x': t->quit = true; return true;
    default: return false;
    }
}

void teleop_command(teleop_t *t, xb_robot_command_t *out)
{
    memset(out, 0, sizeof *out);
    bool moving = t->vx != 0 || t->vy != 0 || t->omega != 0;
    out->level = moving ? XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY : XB_ROBOT_COMMAND_T_LEVEL_STOP;
    out->vx = t->vx;
    out->vy = t->vy;
    out->omega = t->omega;
    out->dribbler = t->dribbler ? XB_ROBOT_COMMAND_T_DRIBBLER_ON : XB_ROBOT_COMMAND_T_DRIBBLER_OFF;
    if (t->kick) {
        out->kick_mode = XB_ROBOT_COMMAND_T_KICK_NOW;
        out->kick_speed = 1.8;
        t->kick = false;
    }
}
