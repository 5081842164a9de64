#include "rc_lissajous.h"

#include <math.h>

#define RC_TWO_PI 6.28318531f
#define RC_HALF_PI 1.57079633f

static uint16_t window_end(uint16_t lo, uint16_t hi, uint16_t dur)
{
    if ((hi == 0 && lo == 0) || hi >= dur)
        return (uint16_t)(dur - 1u);
    return hi;
}

static float fx(const rc_liss_t *g, uint16_t t)
{
    return g->p.amp_x * cosf(RC_TWO_PI * (float)t / (float)g->p.dur_x + g->phase_tab);
}

static float fy(const rc_liss_t *g, uint16_t t)
{
    return g->p.amp_y * sinf(RC_TWO_PI * (float)t / (float)g->p.dur_y);
}

bool rc_liss_start(rc_liss_t *g, const xb_lissajous_params_t *p)
{
    g->running = false;
    if (p->dur_x == 0 || p->dur_y == 0)
        return false;
    g->p = *p;
    g->p.x_max = window_end(p->x_min, p->x_max, p->dur_x);
    g->p.y_max = window_end(p->y_min, p->y_max, p->dur_y);
    if (g->p.x_min > g->p.x_max || g->p.y_min > g->p.y_max)
        return false;
    g->xt = g->p.x_min;
    g->yt = g->p.y_min;
    g->periods_left = p->periods;
    g->forever = p->periods == 0;
    g->phase_tab = p->phase - RC_HALF_PI;
    g->x_start = fx(g, g->xt);
    g->y_start = fy(g, g->yt);
    g->x = g->y = g->phi = 0.0f;
    g->ticks = 0;
    g->running = true;
    return true;
}

static void count_period(rc_liss_t *g, bool *done)
{
    if (!g->forever && --g->periods_left == 0)
        *done = true;
}

bool rc_liss_tick(rc_liss_t *g)
{
    if (!g->running)
        return false;
    bool done = false;
    if (g->xt < g->p.x_max) {
        g->xt++;
    } else {
        g->xt = g->p.x_min;
        if (g->p.dur_y <= g->p.dur_x)
            count_period(g, &done);
    }
    if (g->yt < g->p.y_max) {
        g->yt++;
    } else {
        g->yt = g->p.y_min;
        if (g->p.dur_x < g->p.dur_y)
            count_period(g, &done);
    }
    g->x = fx(g, g->xt) - g->x_start;
    g->y = fy(g, g->yt) - g->y_start;
    g->ticks++;
    g->phi = g->p.rotation * (float)g->ticks * XB_GENERATOR_TICK_S;
    g->running = !done;
    return true;
}
