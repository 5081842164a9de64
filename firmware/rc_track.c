#include "rc_track.h"

#include <math.h>

#include "rc_pathspeed.h"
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

/* Largest speed at table point i that the curvature there allows. */
static float curve_speed(const rc_track_t *t, int i, const rc_pose_t *prev, const rc_pose_t *at, const rc_pose_t *next)
{
    float ax = at->x - prev->x, ay = at->y - prev->y, bx = next->x - at->x, by = next->y - at->y;
    float turn = atan2f(ax * by - ay * bx, ax * bx + ay * by);
    float ds = 0.5f * (t->s_table[i + 1] - t->s_table[i - 1]);
    float kappa = ds > 1e-6f ? fabsf(turn) / ds : 0.0f;
    if (kappa < 1e-3f)
        return INFINITY;
    /* Normal direction, into the robot frame as the robot is turned there. */
    float h = atan2f(ay + by, ax + bx) + copysignf(RC_PI / 2.0f, turn);
    xb_vec2_t n = xb_rotate((xb_vec2_t){cosf(h), sinf(h)}, -at->phi);
    return sqrtf(RC_PATH_SHARE * rc_accel_reach(t->limits, n.x, n.y) / kappa);
}

/* Arc-length table, cruise speed, acceleration and the speed profile: the
 * caps of the curvature, then a forward pass (speeding up) and a backward
 * pass (braking in time) at the profile's acceleration, at rest at both ends. */
static void plan(rc_track_t *t, float max_speed, float max_accel)
{
    rc_pose_t pt[RC_TRACK_TABLE + 1];
    t->s_table[0] = 0.0f;
    for (int i = 0; i <= RC_TRACK_TABLE; i++) {
        pt[i] = rc_track_point(&t->cur, (float)i / RC_TRACK_TABLE);
        if (i > 0)
            t->s_table[i] = t->s_table[i - 1] + hypotf(pt[i].x - pt[i - 1].x, pt[i].y - pt[i - 1].y);
    }
    t->v = t->cur.speed > 0.0f ? fminf(t->cur.speed, max_speed) : max_speed;
    /* Half the controller's limit: leaves it the margin to catch up with
     * the set-point it lags, instead of overshooting the end. */
    t->a = 0.5f * max_accel;
    float *v = t->v_table;
    for (int i = 0; i <= RC_TRACK_TABLE; i++)
        v[i] = (i == 0 || i == RC_TRACK_TABLE) ? 0.0f : t->v;
    if (t->limits)
        for (int i = 1; i < RC_TRACK_TABLE; i++)
            v[i] = fminf(v[i], curve_speed(t, i, &pt[i - 1], &pt[i], &pt[i + 1]));
    for (int i = 1; i <= RC_TRACK_TABLE; i++)
        v[i] = fminf(v[i], sqrtf(v[i - 1] * v[i - 1] + 2.0f * t->a * (t->s_table[i] - t->s_table[i - 1])));
    for (int i = RC_TRACK_TABLE - 1; i >= 0; i--)
        v[i] = fminf(v[i], sqrtf(v[i + 1] * v[i + 1] + 2.0f * t->a * (t->s_table[i + 1] - t->s_table[i])));
    t->s = t->speed = 0.0f;
}

/* Advances the generator by dt along the profile: within a table segment
 * the acceleration is constant (v^2 linear in s). */
static void advance(rc_track_t *t, float dt)
{
    const float S = t->s_table[RC_TRACK_TABLE];
    int i = 0;
    while (dt > 0.0f && t->s < S) {
        while (i < RC_TRACK_TABLE - 1 && t->s >= t->s_table[i + 1])
            i++;
        float ds = t->s_table[i + 1] - t->s_table[i], v1 = t->v_table[i + 1];
        float a = ds > 0.0f ? (v1 * v1 - t->v_table[i] * t->v_table[i]) / (2.0f * ds) : 0.0f;
        float left = t->s_table[i + 1] - t->s, v = t->speed;
        /* Time to the segment's end: left = v tau + a tau^2 / 2. */
        float tau = fabsf(a) > 1e-6f ? (sqrtf(fmaxf(v * v + 2.0f * a * left, 0.0f)) - v) / a
                                     : (v > 1e-6f ? left / v : INFINITY);
        if (!(tau >= 0.0f))
            tau = 0.0f; /* rounding at a segment's end */
        if (tau >= dt) {
            t->s += fmaxf(v * dt + 0.5f * a * dt * dt, 0.0f);
            t->speed = fmaxf(v + a * dt, 0.0f);
            return;
        }
        t->s = t->s_table[i + 1];
        t->speed = v1;
        dt -= tau;
        i++;
    }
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

void rc_track_limits(rc_track_t *t, const rc_params_t *p) { t->limits = p; }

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
    advance(t, dt);
    bool end = t->s >= t->s_table[RC_TRACK_TABLE] - 1e-5f;
    t->sp = to_odom(t->origin, rc_track_point(&t->cur, end ? 1.0f : u_of_s(t, t->s)));
    if (end)
        next_element(t, max_speed, max_accel);
    return true;
}

void rc_track_finish_here(rc_track_t *t, float max_speed, float max_accel)
{
    if (t->running)
        next_element(t, max_speed, max_accel);
}
