#include "rc_track.h"

#include <math.h>

#include "xb_geom.h"

#define RC_PI 3.14159265f

static float arc_point(float L, float h, float u, float *y)
{
    /* Circle through (0,0), (L/2,h), (L,0); computed for |h| and mirrored. */
    float ah = fabsf(h), R = (L * L / 4.0f + ah * ah) / (2.0f * ah), yc = ah - R;
    float beta = atan2f(L / 2.0f, -yc); /* half the swept angle */
    float th = RC_PI / 2.0f + beta - 2.0f * beta * u;
    *y = copysignf(yc + R * sinf(th), h);
    return L / 2.0f + R * cosf(th);
}

static float long_point(float L, float w, float u, float *y)
{
    float d = hypotf(L / 4.0f, w), total = 2.0f * d + L / 2.0f, s = u * total;
    if (s < d) {
        *y = w * s / d;
        return L / 4.0f * s / d;
    }
    if (s < d + L / 2.0f) {
        *y = w;
        return L / 4.0f + (s - d);
    }
    float r = (s - d - L / 2.0f) / d;
    *y = w * (1.0f - r);
    return 3.0f * L / 4.0f + L / 4.0f * r;
}

rc_pose_t rc_track_point(const xb_track_params_t *e, float u)
{
    float L = e->length, w = e->width, x = u * L, y = 0.0f;
    switch (e->kind) {
    case XB_TRACK_ARC: {
        float h = w != 0.0f ? w : L / 2.0f * tanf(e->start_phi / 2.0f);
        if (fabsf(h) > 1e-4f)
            x = arc_point(L, h, u, &y);
        break;
    }
    case XB_TRACK_ELLIPSE:
        x = L / 2.0f * (1.0f - cosf(RC_PI * u));
        y = w * sinf(RC_PI * u);
        break;
    case XB_TRACK_AVOID_EARLY:
        x = L * (1.0f - cosf(RC_PI / 2.0f * u));
        y = w * sinf(RC_PI * u);
        break;
    case XB_TRACK_AVOID_LATE:
        x = L * sinf(RC_PI / 2.0f * u);
        y = w * sinf(RC_PI * u);
        break;
    case XB_TRACK_AVOID_LONG:
        x = long_point(L, w, u, &y);
        break;
    default: /* straight, dribble, shot */
        break;
    }
    if (u >= 1.0f) { /* the end point exactly, whatever rounding did above */
        x = L;
        y = 0.0f;
    }
    xb_vec2_t p = xb_rotate((xb_vec2_t){x, y}, e->direction);
    return (rc_pose_t){p.x, p.y, e->end_phi * fminf(u, 1.0f)};
}

/* Arc-length table, cruise speed, acceleration and duration of the profile. */
static void plan(rc_track_t *t, float max_speed, float max_accel)
{
    rc_pose_t prev = rc_track_point(&t->cur, 0.0f);
    t->s_table[0] = 0.0f;
    for (int i = 1; i <= RC_TRACK_TABLE; i++) {
        rc_pose_t p = rc_track_point(&t->cur, (float)i / RC_TRACK_TABLE);
        t->s_table[i] = t->s_table[i - 1] + hypotf(p.x - prev.x, p.y - prev.y);
        prev = p;
    }
    float S = t->s_table[RC_TRACK_TABLE];
    t->v = t->cur.speed > 0.0f ? fminf(t->cur.speed, max_speed) : max_speed;
    /* Half the controller's limit: leaves it the margin to catch up with
     * the set-point it lags, instead of overshooting the end. */
    t->a = 0.5f * max_accel;
    if (S < t->v * t->v / t->a) /* triangle: never reaches cruise speed */
        t->v = sqrtf(S * t->a);
    t->t_end = t->v > 0.0f ? S / t->v + t->v / t->a : 0.0f;
    t->t = 0.0f;
}

/* Distance along the path at time t of the trapezoid. */
static float profile(const rc_track_t *t, float time)
{
    float S = t->s_table[RC_TRACK_TABLE], ta = t->v / t->a;
    if (time <= 0.0f)
        return 0.0f;
    if (time >= t->t_end)
        return S;
    if (time < ta)
        return 0.5f * t->a * time * time;
    if (time > t->t_end - ta) {
        float r = t->t_end - time;
        return S - 0.5f * t->a * r * r;
    }
    return 0.5f * t->a * ta * ta + t->v * (time - ta);
}

static float u_of_s(const rc_track_t *t, float s)
{
    for (int i = 1; i <= RC_TRACK_TABLE; i++) {
        if (s <= t->s_table[i]) {
            float seg = t->s_table[i] - t->s_table[i - 1];
            float f = seg > 0.0f ? (s - t->s_table[i - 1]) / seg : 1.0f;
            return ((float)(i - 1) + f) / RC_TRACK_TABLE;
        }
    }
    return 1.0f;
}

static rc_pose_t to_odom(rc_pose_t origin, rc_pose_t rel)
{
    xb_vec2_t p = xb_rotate((xb_vec2_t){rel.x, rel.y}, origin.phi);
    return (rc_pose_t){origin.x + p.x, origin.y + p.y, origin.phi + rel.phi};
}

static void begin(rc_track_t *t, const xb_track_params_t *e, rc_pose_t from, float max_speed, float max_accel)
{
    t->cur = *e;
    t->origin = t->sp = from;
    t->running = true;
    t->started++;
    plan(t, max_speed, max_accel);
}

void rc_track_reset(rc_track_t *t, rc_pose_t at)
{
    t->head = t->len = 0;
    t->running = false;
    t->sp = t->origin = at;
    t->done = t->started = 0;
}

bool rc_track_add(rc_track_t *t, const xb_track_params_t *e, rc_pose_t from, float max_speed, float max_accel)
{
    if (e->kind >= XB_TRACK_KINDS || !(e->length >= 0.0f))
        return false;
    if (e->chain && t->running) {
        if (t->len >= RC_TRACK_QUEUE)
            return false;
        t->q[(t->head + t->len) % RC_TRACK_QUEUE] = *e;
        t->len++;
        return true;
    }
    t->head = t->len = 0;
    /* A chained element with nothing running continues from the last set-point. */
    begin(t, e, e->chain ? t->sp : from, max_speed, max_accel);
    return true;
}

static void next_element(rc_track_t *t, float max_speed, float max_accel)
{
    t->done++;
    t->running = false;
    if (t->len == 0)
        return;
    xb_track_params_t e = t->q[t->head];
    t->head = (uint8_t)((t->head + 1) % RC_TRACK_QUEUE);
    t->len--;
    begin(t, &e, t->sp, max_speed, max_accel);
}

bool rc_track_tick(rc_track_t *t, float dt, float max_speed, float max_accel)
{
    if (!t->running)
        return false;
    t->t += dt;
    float u = t->t >= t->t_end ? 1.0f : u_of_s(t, profile(t, t->t));
    t->sp = to_odom(t->origin, rc_track_point(&t->cur, u));
    if (t->t >= t->t_end)
        next_element(t, max_speed, max_accel);
    return true;
}

void rc_track_finish_here(rc_track_t *t, float max_speed, float max_accel)
{
    if (t->running)
        next_element(t, max_speed, max_accel);
}
