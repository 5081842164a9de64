#include "act_catalogue.h"

#include <math.h>

#include "rc_track.h"

#define PI 3.14159265358979323846
#define SAMPLES 24

static xb_track_params_t to_params(const xb_track_element_t *el)
{
    xb_track_params_t t = {0};
    t.kind = (uint8_t)el->kind;
    t.length = (float)el->length;
    t.direction = (float)el->direction;
    t.end_phi = (float)el->end_phi;
    t.start_phi = (float)el->start_phi;
    t.width = (float)el->width;
    t.speed = (float)el->speed;
    return t;
}

act_xy_t act_catalogue_point(const xb_track_element_t *el, double x, double y, double phi, double u)
{
    const xb_track_params_t t = to_params(el);
    const rc_pose_t q = rc_track_point(&t, (float)u);
    return (act_xy_t){x + cos(phi) * q.x - sin(phi) * q.y, y + sin(phi) * q.x + cos(phi) * q.y};
}

/* Path length and the firmware's trapezoid duration (rc_track.c: cruise
 * min(speed, max), acceleration accel / 2). */
static double duration(const xb_track_element_t *el, double accel)
{
    double S = 0;
    act_xy_t prev = act_catalogue_point(el, 0, 0, 0, 0);
    for (int i = 1; i <= 32; i++) {
        const act_xy_t p = act_catalogue_point(el, 0, 0, 0, i / 32.0);
        S += hypot(p.x - prev.x, p.y - prev.y);
        prev = p;
    }
    const double a = 0.5 * accel;
    double v = el->speed;
    if (S < v * v / a)
        v = sqrt(S * a);
    return v > 0 ? S / v + v / a : 0;
}

/* Lateral offset, per unit width, of a shape at the chord fraction f. */
static double bulge_at(int kind, double f)
{
    xb_track_element_t el = {.kind = (int8_t)kind, .length = 1, .width = 1};
    double best = 0, best_d = 1e9;
    for (int i = 0; i <= 64; i++) {
        const act_xy_t p = act_catalogue_point(&el, 0, 0, 0, i / 64.0);
        if (fabs(p.x - f) < best_d) {
            best_d = fabs(p.x - f);
            best = p.y;
        }
    }
    return best;
}

static double clearance_of(const act_obstacle_t *o, double robot_radius, double margin)
{
    return robot_radius + o->radius + o->margin + margin;
}

/* Every sample of the element clears every obstacle (now and at the time the
 * robot passes) and stays in the allowed zone. */
static bool element_free(const act_catalogue_params_t *cp, const act_obstacle_t *obs, int n, const act_zones_t *z,
                         double rr, double x, double y, double phi, const xb_track_element_t *el, double T)
{
    const double zone0 = act_zone_clearance(z, (act_xy_t){x, y});
    for (int i = 1; i <= SAMPLES; i++) {
        const double u = (double)i / SAMPLES;
        const act_xy_t p = act_catalogue_point(el, x, y, phi, u);
        const double zc = act_zone_clearance(z, p);
        if (zc < 0 && zc < zone0 - 0.005)
            return false;
        for (int j = 0; j < n; j++) {
            act_xy_t later;
            act_obstacle_at(&obs[j], u * T, &later);
            const double r = clearance_of(&obs[j], rr, cp->margin * 0.5);
            const double d = fmin(hypot(p.x - obs[j].p.x, p.y - obs[j].p.y), hypot(p.x - later.x, p.y - later.y));
            /* an obstacle the robot is already close to may be left, not approached */
            const double d0 = hypot(x - obs[j].p.x, y - obs[j].p.y);
            if (d < r && !(d0 < r && d >= d0 - 0.005))
                return false;
        }
    }
    return true;
}

static xb_track_element_t element_to(double x, double y, double phi, act_xy_t t, double end_phi, double speed)
{
    xb_track_element_t el = {0};
    el.kind = XB_TRACK_ELEMENT_T_KIND_STRAIGHT;
    el.length = hypot(t.x - x, t.y - y);
    el.direction = remainder(atan2(t.y - y, t.x - x) - phi, 2 * PI);
    el.end_phi = end_phi;
    el.speed = speed;
    el.chain = 0;
    return el;
}

/* The obstacle nearest the start that is closer to the chord than its clearance; -1 if none. */
static int blocker(const act_catalogue_params_t *cp, const act_obstacle_t *obs, int n, double rr, act_xy_t a,
                   act_xy_t b, double *frac, double *lateral)
{
    const double dx = b.x - a.x, dy = b.y - a.y, L = hypot(dx, dy);
    int best = -1;
    double best_f = 2;
    for (int j = 0; j < n; j++) {
        const double ox = obs[j].p.x - a.x, oy = obs[j].p.y - a.y;
        const double f = (ox * dx + oy * dy) / (L * L), e = (dx * oy - dy * ox) / L;
        const double r = clearance_of(&obs[j], rr, cp->margin);
        if (f <= -r / L || f >= 1 + r / L || fabs(e) >= r)
            continue;
        if (hypot(ox, oy) < rr + obs[j].radius) /* touching at the start: moving away is the job */
            continue;
        if (f < best_f) {
            best_f = f;
            best = j;
            *frac = f;
            *lateral = e;
        }
    }
    return best;
}

static void accept(act_cat_plan_t *out, int result, const xb_track_element_t *el, double T, act_xy_t t,
                   bool intermediate)
{
    out->result = result;
    out->el = *el;
    out->T = T;
    out->target = out->end = t;
    out->intermediate = intermediate;
}

void act_catalogue_plan(const act_catalogue_params_t *cp, double accel, const act_obstacle_t *obs, int n,
                        const act_zones_t *z, double rr, double x, double y, double phi, double gx, double gy,
                        double gphi, act_cat_plan_t *out)
{
    const act_xy_t p = {x, y};
    const double d = hypot(gx - x, gy - y), dphi = remainder(gphi - phi, 2 * PI);
    out->result = ACT_CAT_ARRIVED;
    out->target = out->end = (act_xy_t){gx, gy};
    out->intermediate = false;
    out->T = 0;
    if (d < 0.01 && fabs(dphi) < 0.02)
        return;
    const double dir = atan2(gy - y, gx - x);
    static const double turn[] = {0, 0.52, -0.52, 1.05, -1.05, 0.26, -0.26, 1.57, -1.57, 2.1, -2.1};
    static const double shorten[] = {1.0, 0.7, 0.7, 0.5, 0.5, 0.4, 0.4, 0.4, 0.4, 0.3, 0.3};
    for (int k = 0; k < (int)(sizeof turn / sizeof *turn); k++) {
        const double reach = fmin(d, cp->reach) * shorten[k];
        if (k > 0 && reach < 0.1)
            break;
        act_xy_t t = {x + reach * cos(dir + turn[k]), y + reach * sin(dir + turn[k])};
        if (k == 0 && d <= cp->reach)
            t = (act_xy_t){gx, gy};
        t = act_zone_project(z, t, 0.005);
        const double chord = hypot(t.x - x, t.y - y);
        const double end_phi = dphi * fmin(1, chord / fmax(d, 1e-9));
        xb_track_element_t el = element_to(x, y, phi, t, end_phi, cp->speed);
        double frac = 0, lateral = 0;
        const int j = blocker(cp, obs, n, rr, p, t, &frac, &lateral);
        if (j < 0) {
            const double T = duration(&el, accel);
            if (element_free(cp, obs, n, z, rr, x, y, phi, &el, T)) {
                accept(out, ACT_CAT_STRAIGHT, &el, T, t, k > 0 || d > cp->reach);
                return;
            }
            continue;
        }
        /* Abb. 4.9: replace the straight element by an avoidance arc. */
        const int kind = frac < 0.4 ? XB_TRACK_ELEMENT_T_KIND_AVOID_EARLY
                         : frac > 0.6 ? XB_TRACK_ELEMENT_T_KIND_AVOID_LATE
                                      : XB_TRACK_ELEMENT_T_KIND_AVOID_LONG;
        const double f = fmax(bulge_at(kind, fmin(fmax(frac, 0.05), 0.95)), 0.2);
        const double r = clearance_of(&obs[j], rr, cp->margin);
        const double side_first = lateral > 0 ? -1 : 1;
        for (int s = 0; s < 2; s++) {
            const double side = s ? -side_first : side_first;
            const double width = (lateral + side * r) / f;
            if (fabs(width) > 1.0)
                continue;
            xb_track_element_t arc = el;
            arc.kind = (int8_t)kind;
            arc.width = width;
            const double T = duration(&arc, accel);
            if (element_free(cp, obs, n, z, rr, x, y, phi, &arc, T)) {
                accept(out, ACT_CAT_AVOID, &arc, T, t, k > 0 || d > cp->reach);
                out->obstacle = obs[j].p;
                return;
            }
        }
        /* the arc is blocked too: the target is dropped, try another */
    }
    out->result = ACT_CAT_BLOCKED;
}
