/* Jersey fit, ID, orientation and reconstruction of xbv_jersey.h. */
#include "xbv_jersey.h"

#include <math.h>
#include <string.h>

#include "../sim/render/jersey_layout.h"

#define MAX_CAND 6

typedef struct {
    double x, y;  /* field, relative to the robot centre */
    int green;
} cand_t;

void xbv_jersey_params_default(xbv_jersey_params_t *p, double s_top, double s_ball)
{
    double team = M_PI * pow(XB_TEAM_MARKER_RADIUS * s_top, 2), bit = M_PI * pow(XB_BIT_MARKER_RADIUS * s_top, 2);
    double ball = M_PI * pow(XB_BALL_RADIUS * s_ball, 2);
    p->team_area_min = 0.15 * team;
    p->team_area_max = 2.5 * team;
    p->bit_area_min = 0.1 * bit;
    p->bit_area_max = 2.5 * bit;
    p->ball_area_min = 0.25 * ball;
    p->ball_area_max = 3.0 * ball;
    p->ball_area_nominal = ball;
    p->marker_dist_min = 0.035;
    p->marker_dist_max = 0.090;
    p->search_radius_px = 1.6 * p->marker_dist_max * s_top; /* generous: perspective and distortion */
    p->max_rms_residual = 0.012;
    p->reconstruct_dist = 0.15;
    p->max_reconstructed = 10; /* 0.2 s at 50 Hz: then the tracker predicts, the vision does not invent */
    /* A ball touching a robot has its centre 0.11 m from the robot's; bit markers are within 0.09 m. */
    p->ball_robot_exclusion = 0.08 * s_top;
    /* Pieces of one marker: its diameter (team 50 mm) or a little more than its radius (bits 40 mm,
     * same-colour bits of one robot are >= 80 mm apart, team markers of two robots >= 180 mm). */
    p->team_merge = 0.045;
    p->bit_merge = 0.03;
}

static int in_range(double a, double lo, double hi) { return a >= lo && a <= hi; }

/* Squared distance: the hot loops compare against squared limits (libm's hypot is slow). */
static double dist2(double dx, double dy) { return dx * dx + dy * dy; }

/* Residual of the best rotation of the model markers roles[] onto cands[]
 * (2-D Procrustes): with S = sum of dot and C = sum of cross products the
 * best angle is atan2(C, S) and the squared residual sum |p|^2 + |m|^2 - 2|(S, C)|,
 * so no trigonometry is needed to compare assignments. */
static double fit(const cand_t *c, const int *roles, int n, double *sd_out, double *sc_out)
{
    double sc = 0, sd = 0, norms = 0;
    for (int i = 0; i < n; i++) {
        const double *m = XB_BIT_MARKER_POS[roles[i]];
        sd += m[0] * c[i].x + m[1] * c[i].y;
        sc += m[0] * c[i].y - m[1] * c[i].x;
        norms += m[0] * m[0] + m[1] * m[1] + c[i].x * c[i].x + c[i].y * c[i].y;
    }
    *sd_out = sd;
    *sc_out = sc;
    double e = norms - 2 * sqrt(sd * sd + sc * sc);
    return sqrt((e > 0 ? e : 0) / n);
}

typedef struct {
    double rms;
    double sd, sc; /* sums of the best rotation: angle atan2(sc, sd) */
    int n;
    int idx[4];   /* candidate of each chosen marker */
    int roles[4]; /* its place on the jersey */
} match_t;

/* Tries every injective assignment of k of the candidates to k places. */
static void search(const cand_t *c, int nc, int k, match_t *best)
{
    int idx[4], roles[4];
    cand_t sel[4];
    /* candidate subsets of size k (nc <= MAX_CAND) */
    for (unsigned set = 0; set < (1u << nc); set++) {
        if (__builtin_popcount(set) != k)
            continue;
        int m = 0;
        for (int i = 0; i < nc; i++)
            if (set & (1u << i))
                idx[m++] = i;
        for (int i = 0; i < k; i++)
            sel[i] = c[idx[i]];
        /* role tuples: all k-permutations of {0..3} */
        for (int code = 0; code < 256; code++) {
            unsigned used = 0;
            int ok = 1;
            for (int i = 0; i < k && ok; i++) {
                roles[i] = (code >> (2 * i)) & 3;
                ok = !(used & (1u << roles[i]));
                used |= 1u << roles[i];
            }
            if (!ok || (k < 4 && (code >> (2 * k)) != 0))
                continue;
            double sd, sc, rms = fit(sel, roles, k, &sd, &sc);
            if (rms < best->rms) {
                best->rms = rms;
                best->sd = sd;
                best->sc = sc;
                best->n = k;
                memcpy(best->idx, idx, sizeof idx);
                memcpy(best->roles, roles, sizeof roles);
            }
        }
    }
}

static const xbv_robot_t *previous(const xbv_jersey_state_t *st, int team, double x, double y, double maxd)
{
    const xbv_robot_t *best = NULL;
    double bd = maxd;
    for (int i = 0; i < st->num_prev; i++) {
        const xbv_robot_t *r = &st->prev[i];
        double d = sqrt(dist2(r->x - x, r->y - y));
        if (r->team == team && d <= bd) {
            bd = d;
            best = r;
        }
    }
    return best;
}

/* Orientation from the sum of the diagonals (§4.6.5); needs all four markers. */
static double diagonal_angle(const cand_t *c, const match_t *m)
{
    const cand_t *at[4];
    for (int i = 0; i < 4; i++)
        at[m->roles[i]] = &c[m->idx[i]];
    double vx = (at[0]->x - at[2]->x) + (at[1]->x - at[3]->x);
    double vy = (at[0]->y - at[2]->y) + (at[1]->y - at[3]->y);
    return atan2(vy, vx);
}

/* Fills r from the markers around it; 0 if the robot is known, -1 if dropped. */
static int resolve(const xbv_jersey_params_t *p, const xbv_jersey_state_t *st, const cand_t *c, int nc, xbv_robot_t *r)
{
    match_t best = {.rms = 1e9};
    if (nc >= 4)
        search(c, nc, 4, &best);
    if (best.rms > p->max_rms_residual && nc >= 3) {
        best.rms = 1e9;
        search(c, nc, 3, &best);
    }
    const xbv_robot_t *prev = previous(st, r->team, r->x, r->y, p->reconstruct_dist);
    if (prev && prev->streak >= p->max_reconstructed)
        prev = NULL;
    if (best.rms <= p->max_rms_residual) {
        int id = 0, seen = 0;
        for (int i = 0; i < best.n; i++) {
            seen |= 1 << best.roles[i];
            id |= c[best.idx[i]].green << best.roles[i];
        }
        r->markers_seen |= seen;
        r->rms = best.rms;
        if (best.n == 4) {
            r->id = id;
            r->phi = diagonal_angle(c, &best);
            r->confidence = 1.0;
            return 0;
        }
        if (!prev)
            return -1;
        int missing = 0xf & ~seen;
        r->id = id | (prev->id & missing);
        r->phi = atan2(best.sc, best.sd);
        r->reconstructed = 1;
        r->streak = prev->streak + 1;
        r->confidence = 0.7;
        return 0;
    }
    if (!prev)
        return -1;
    r->id = prev->id;
    r->phi = prev->phi;
    r->reconstructed = 1;
    r->streak = prev->streak + 1;
    r->confidence = 0.4;
    return 0;
}

typedef struct {
    double x, y;   /* field, robot-top plane */
    double px, py; /* image, area-weighted */
    double area;
    int cls;
} marker_t;

/* Adds region g (field point x, y) to the markers: into one of its class
 * closer than merge, else as a new one while there is room. */
static int add_piece(marker_t *m, int nm, int max, const xbv_region_t *g, double x, double y, double merge)
{
    int k = 0;
    while (k < nm && !(m[k].cls == g->cls && dist2(m[k].x - x, m[k].y - y) < merge * merge))
        k++;
    if (k == nm) {
        if (nm < max)
            m[nm++] = (marker_t){x, y, g->cx, g->cy, g->area, g->cls};
        return nm;
    }
    double a = m[k].area + g->area, wa = m[k].area / a, wg = g->area / a;
    m[k] = (marker_t){wa * m[k].x + wg * x, wa * m[k].y + wg * y, wa * m[k].px + wg * g->cx, wa * m[k].py + wg * g->cy,
                      a, g->cls};
    return nm;
}

typedef struct {
    unsigned mask;                /* classes */
    double seed_area, area_max;   /* pixels */
    double merge;                 /* m */
    const marker_t *near;         /* if not NULL: only regions within near_px of one of these n_near */
    int n_near;
    double near_px;
} gather_t;

static int near_any(const gather_t *q, const xbv_region_t *g)
{
    if (!q->near)
        return 1;
    for (int k = 0; k < q->n_near; k++)
        if (dist2(g->cx - q->near[k].px, g->cy - q->near[k].py) <= q->near_px * q->near_px)
            return 1;
    return 0;
}

/* The regions of the classes in q->mask, at most area_max pixels each, as
 * markers on the robot-top plane; pieces of one class closer than merge
 * (m) are one marker (a marker that the light broke apart), their centroid
 * area-weighted.  Regions of at least seed_area come first, so small noise
 * specks never crowd a marker out of the max places.  Returns the count. */
static int gather_markers(const xbv_region_t *reg, size_t n, const gather_t *q, xbv_to_field_fn to_field, void *ctx,
                          marker_t *m, int max)
{
    int nm = 0;
    for (int pass = 0; pass < 2; pass++)
        for (size_t i = 0; i < n; i++) {
            const xbv_region_t *g = &reg[i];
            double x, y;
            if (!((q->mask >> g->cls) & 1) || g->area > q->area_max || (g->area >= q->seed_area) != (pass == 0) ||
                !near_any(q, g) || to_field(ctx, g->cx, g->cy, XB_ROBOT_TOP, &x, &y))
                continue;
            nm = add_piece(m, nm, max, g, x, y, q->merge);
        }
    return nm;
}

int xbv_find_robots(const xbv_jersey_params_t *p, xbv_jersey_state_t *st, const xbv_region_t *reg, size_t n,
                    xbv_to_field_fn to_field, void *ctx, xbv_robot_t *out, int max_out)
{
    /* Team markers first; then only bit-marker regions near one of them are
     * kept, so line fragments elsewhere in the image cost one distance test. */
    enum { MAX_TEAM = XBV_MAX_ROBOTS, MAX_PIECES = 4 * XBV_MAX_ROBOTS, MAX_BITS = 8 * XBV_MAX_ROBOTS };
    marker_t pieces[MAX_PIECES], team[MAX_TEAM];
    gather_t tq = {1u << XB_CLASS_YELLOW | 1u << XB_CLASS_BLUE, p->team_area_min, p->team_area_max, p->team_merge,
                   NULL, 0, 0};
    int np = gather_markers(reg, n, &tq, to_field, ctx, pieces, MAX_PIECES);
    int nt = 0;
    for (int i = 0; i < np && nt < MAX_TEAM; i++)
        if (in_range(pieces[i].area, p->team_area_min, p->team_area_max))
            team[nt++] = pieces[i];
    marker_t bits[MAX_BITS]; /* 24 KiB of stack */
    int nb = 0;
    if (nt > 0) {
        gather_t bq = {1u << XB_CLASS_WHITE | 1u << XB_CLASS_GREEN, p->bit_area_min, p->bit_area_max, p->bit_merge,
                       team, nt, p->search_radius_px};
        int ng = gather_markers(reg, n, &bq, to_field, ctx, bits, MAX_BITS);
        for (int i = 0; i < ng; i++)
            if (in_range(bits[i].area, p->bit_area_min, p->bit_area_max))
                bits[nb++] = bits[i];
    }
    int nout = 0;
    for (int t = 0; t < nt && nout < max_out; t++) {
        const marker_t *g = &team[t];
        xbv_robot_t r = {.team = g->cls == XB_CLASS_BLUE, .markers_seen = 1 << 4, .px = g->px, .py = g->py,
                         .x = g->x, .y = g->y};
        cand_t c[MAX_CAND];
        int nc = 0;
        for (int k = 0; k < nb && nc < MAX_CAND; k++) {
            double dx = bits[k].x - r.x, dy = bits[k].y - r.y, d2 = dist2(dx, dy);
            if (in_range(d2, p->marker_dist_min * p->marker_dist_min, p->marker_dist_max * p->marker_dist_max))
                c[nc++] = (cand_t){dx, dy, bits[k].cls == XB_CLASS_GREEN};
        }
        if (resolve(p, st, c, nc, &r) == 0)
            out[nout++] = r;
    }
    st->num_prev = nout < XBV_MAX_ROBOTS ? nout : XBV_MAX_ROBOTS;
    memcpy(st->prev, out, (size_t)st->num_prev * sizeof *out);
    return nout;
}

static int inside(const double (*poly)[2], int n, double x, double y)
{
    int in = 0;
    for (int i = 0, j = n - 1; i < n; j = i++)
        if ((poly[i][1] > y) != (poly[j][1] > y) &&
            x < poly[j][0] + (poly[i][0] - poly[j][0]) * (y - poly[j][1]) / (poly[i][1] - poly[j][1]))
            in = !in;
    return in;
}

static int on_robot(const xbv_jersey_params_t *p, const xbv_region_t *reg, size_t n, const xbv_region_t *ball)
{
    for (size_t i = 0; i < n; i++) {
        const xbv_region_t *g = &reg[i];
        if ((g->cls == XB_CLASS_YELLOW || g->cls == XB_CLASS_BLUE) &&
            in_range(g->area, p->team_area_min, p->team_area_max) &&
            dist2(g->cx - ball->cx, g->cy - ball->cy) < p->ball_robot_exclusion * p->ball_robot_exclusion)
            return 1;
    }
    return 0;
}

int xbv_find_ball(const xbv_jersey_params_t *p, const xbv_region_t *reg, size_t n, const double (*boundary)[2],
                  int nbound, xbv_to_field_fn to_field, void *ctx, xbv_ball_t *out)
{
    const xbv_region_t *best = NULL;
    for (size_t i = 0; i < n; i++) {
        const xbv_region_t *g = &reg[i];
        if (g->cls != XB_CLASS_ORANGE || !in_range(g->area, p->ball_area_min, p->ball_area_max))
            continue;
        if ((nbound >= 3 && !inside(boundary, nbound, g->cx, g->cy)) || on_robot(p, reg, n, g))
            continue;
        if (!best || g->area > best->area)
            best = g;
    }
    if (!best)
        return 0;
    memset(out, 0, sizeof *out);
    out->z = XB_BALL_RADIUS;
    out->area = best->area;
    out->px = best->cx;
    out->py = best->cy;
    double a = best->area / p->ball_area_nominal;
    out->confidence = a > 1 ? 1 / a : a;
    if (to_field && to_field(ctx, best->cx, best->cy, XB_BALL_RADIUS, &out->x, &out->y))
        return 0;
    return 1;
}
