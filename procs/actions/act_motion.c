#include "act_motion.h"

#include <math.h>

#include "act_minmax.h"

void act_motion_direct(act_motion_t *m, act_xy_t p0, act_xy_t v0, act_xy_t goal, double vmax, double amax)
{
    m->via = false;
    m->t_switch = 0;
    m->sub = goal;
    act_bb2_plan(&m->to_goal, p0, v0, goal, vmax, amax);
    m->T = m->to_goal.T;
}

void act_motion_via(act_motion_t *m, act_xy_t p0, act_xy_t v0, act_xy_t sub, double t_switch, act_xy_t goal,
                    double vmax, double amax)
{
    act_bb2_t to_sub;
    act_bb2_plan(&to_sub, p0, v0, sub, vmax, amax);
    act_motion_via_from(m, &to_sub, sub, t_switch, goal, vmax, amax);
}

void act_motion_via_from(act_motion_t *m, const act_bb2_t *to_sub, act_xy_t sub, double t_switch, act_xy_t goal,
                         double vmax, double amax)
{
    m->via = true;
    m->sub = sub;
    m->to_sub = *to_sub;
    m->t_switch = act_fmin(act_fmax(t_switch, 0), m->to_sub.T);
    act_xy_t p, v;
    act_bb2_state(&m->to_sub, m->t_switch, &p, &v);
    act_bb2_plan(&m->to_goal, p, v, goal, vmax, amax);
    m->T = m->t_switch + m->to_goal.T;
}

void act_motion_state(const act_motion_t *m, double t, act_xy_t *p, act_xy_t *v)
{
    if (m->via && t < m->t_switch)
        act_bb2_state(&m->to_sub, t, p, v);
    else
        act_bb2_state(&m->to_goal, t - (m->via ? m->t_switch : 0), p, v);
}
