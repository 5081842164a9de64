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

static uint32_t window_len(uint16_t lo, uint16_t hi) { return (uint32_t)(hi - lo) + 1u; }

/* XTakt / YTakt at clock whole + frac: the window start plus the clock
 * modulo the window (in integers, so a figure running for hours keeps its
 * phase exactly). */
static float takt(uint32_t whole, float frac, uint16_t lo, uint16_t hi)
{
    return (float)lo + (float)(whole % window_len(lo, hi)) + frac;
}

/* One oscillation: A cos(w t + ph) with t in ticks; derivatives per tick. */
static void osc(float A, uint16_t dur, float ph, float t, bool sine, float out[3])
{
    float w = RC_TWO_PI / (float)dur, arg = w * t + (sine ? -RC_HALF_PI : 0.0f) + ph;
    float c = cosf(arg), s = sinf(arg);
    out[0] = A * c;
    out[1] = -A * w * s;
    out[2] = -A * w * w * c;
}

static void eval_at(const rc_liss_t *g, uint32_t whole, float frac, float pos[2], float vel[2], float acc[2])
{
    const float T = XB_GENERATOR_TICK_S;
    float ox[3], oy[3];
    osc(g->p.amp_x, g->p.dur_x, g->phase_tab, takt(whole, frac, g->p.x_min, g->p.x_max), false, ox);
    osc(g->p.amp_y, g->p.dur_y, 0.0f, takt(whole, frac, g->p.y_min, g->p.y_max), true, oy);
    pos[0] = ox[0] - g->x_start;
    pos[1] = oy[0] - g->y_start;
    vel[0] = ox[1] / T;
    vel[1] = oy[1] / T;
    acc[0] = ox[2] / (T * T);
    acc[1] = oy[2] / (T * T);
}

void rc_liss_eval(const rc_liss_t *g, float c, float pos[2], float vel[2], float acc[2])
{
    float whole = floorf(fmaxf(c, 0.0f));
    eval_at(g, (uint32_t)whole, c - whole, pos, vel, acc);
}

float rc_liss_period_ticks(const rc_liss_t *g)
{
    return (float)(g->p.dur_y <= g->p.dur_x ? window_len(g->p.x_min, g->p.x_max) : window_len(g->p.y_min, g->p.y_max));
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
    g->forever = p->periods == 0;
    g->phase_tab = p->phase - RC_HALF_PI;
    g->x_start = g->y_start = 0.0f;
    float pos[2], vel[2], acc[2];
    eval_at(g, 0u, 0.0f, pos, vel, acc);
    g->x_start = pos[0];
    g->y_start = pos[1];
    g->clock = 0u;
    g->clock_frac = 0.0f;
    uint32_t len = g->p.dur_y <= g->p.dur_x ? window_len(g->p.x_min, g->p.x_max) : window_len(g->p.y_min, g->p.y_max);
    g->total = g->forever ? 0u : (uint32_t)p->periods * len;
    g->sigma = g->sigma_max = 1.0f;
    g->ramp = 0.0f;
    g->x = g->y = g->phi = 0.0f;
    g->ticks = 0;
    g->running = true;
    return true;
}

void rc_liss_profile(rc_liss_t *g, float sigma_max, float ramp)
{
    g->sigma_max = fminf(fmaxf(sigma_max, 1e-3f), 1.0f);
    g->ramp = fmaxf(ramp, 0.0f);
    g->sigma = g->ramp > 0.0f ? 0.0f : g->sigma_max;
}

/* Next clock advance: up the ramp to sigma_max, and never faster than
 * lets the ramp bring it down to the end: steps s, s - r, s - 2r, ... sum
 * to s (s / r + 1) / 2, which must fit in what is left. */
static float next_sigma(const rc_liss_t *g)
{
    if (g->ramp <= 0.0f)
        return g->sigma_max;
    float s = fminf(g->sigma + g->ramp, g->sigma_max);
    if (!g->forever) {
        float left = (float)(g->total - g->clock) - g->clock_frac;
        float r = g->ramp;
        s = fminf(s, 0.5f * (sqrtf(r * r + 8.0f * r * fmaxf(left, 0.0f)) - r));
    }
    return fmaxf(s, g->ramp); /* the last steps are not infinitely small */
}

bool rc_liss_tick(rc_liss_t *g)
{
    if (!g->running)
        return false;
    g->sigma = next_sigma(g);
    g->clock_frac += g->sigma;
    if (g->clock_frac >= 1.0f) {
        g->clock++;
        g->clock_frac -= 1.0f;
    }
    /* The end: within a hundredth of a tick (float rounding of the sum). */
    bool done = !g->forever && (float)(g->total - g->clock) - g->clock_frac < 0.01f;
    if (done) {
        g->clock = g->total;
        g->clock_frac = 0.0f;
    }
    float pos[2], vel[2], acc[2];
    eval_at(g, g->clock, g->clock_frac, pos, vel, acc);
    g->x = pos[0];
    g->y = pos[1];
    g->ticks++;
    g->phi = g->p.rotation * ((float)g->clock + g->clock_frac) * XB_GENERATOR_TICK_S;
    g->running = !done;
    return true;
}
