/* Jersey recognition (§4.6.4-4.6.5) and ball choice on the regions of
 * xbv_segment.h.  Each team-marker region is a robot centre; white/green
 * regions around it are its bit markers.  The best assignment of the found
 * markers to the four places of the jersey (the near/front pair at 56 mm,
 * the far/back pair at 68 mm, DESIGN.md §3) is the one that fits the jersey
 * best after a rotation; the ID is eq. 4.2 (green = 1), the orientation the
 * sum of the two diagonals back-left->front-right + back-right->front-left.
 * With a marker missing, the missing bit, or with two or more missing the ID
 * and angle, come from the previous frame's robot of that team nearest to
 * the centre (reconstruction), for at most max_reconstructed frames in a
 * row; otherwise the robot is dropped, never guessed.  Pixel -> field goes through a callback (ray meets the plane at
 * height z).  Plain C11. */
#ifndef XBV_JERSEY_H
#define XBV_JERSEY_H
#include <stddef.h>

#include "xbv_segment.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Pixel (u, v) -> field (x, y) on the plane at height z; 0, or -1 if none. */
typedef int (*xbv_to_field_fn)(void *ctx, double u, double v, double z, double *x, double *y);

typedef struct {
    double team_area_min, team_area_max; /* pixels */
    double bit_area_min, bit_area_max;   /* pixels */
    double ball_area_min, ball_area_max; /* pixels */
    double ball_area_nominal;            /* pixels, for the confidence */
    double marker_dist_min, marker_dist_max; /* m, bit marker centre from the team marker */
    double search_radius_px;             /* pixels: bit regions farther from every team marker are not looked at */
    double max_rms_residual;             /* m, jersey fit */
    double reconstruct_dist;             /* m, previous-frame robot to take ID/angle from */
    int max_reconstructed;               /* frames in a row a robot may live on reconstruction alone */
    double ball_robot_exclusion;         /* pixels: no ball this close to a team marker (jersey colours) */
    double team_merge, bit_merge;        /* m: regions of one class this close are pieces of one marker */
} xbv_jersey_params_t;

#define XBV_MAX_ROBOTS 64

typedef struct {
    int team, id;
    double x, y, phi;     /* field frame, m, rad */
    double confidence;
    int markers_seen;     /* bit i = bit marker i, bit 4 = team marker */
    int reconstructed;
    double px, py;        /* image position of the team marker */
    double rms;           /* jersey fit residual, m */
    int streak;           /* frames in a row reconstructed (0 = this frame's jersey was complete) */
} xbv_robot_t;

typedef struct {
    double x, y, z, confidence;
    int area;
    double px, py;
} xbv_ball_t;

typedef struct {
    xbv_robot_t prev[XBV_MAX_ROBOTS];
    int num_prev;
} xbv_jersey_state_t;

/* Defaults for a camera that sees the robot top at px_per_m pixels per metre. */
void xbv_jersey_params_default(xbv_jersey_params_t *p, double px_per_m_top, double px_per_m_ball);

/* Robots of this frame into out (at most max_out); updates state for the next frame. */
int xbv_find_robots(const xbv_jersey_params_t *p, xbv_jersey_state_t *state, const xbv_region_t *regions, size_t n,
                    xbv_to_field_fn to_field, void *ctx, xbv_robot_t *out, int max_out);

/* The best ball: the largest orange region within the area limits whose
 * centroid is inside the polygon (pixels, num_boundary corners; 0 = whole
 * image) and not on a robot top (within ball_robot_exclusion of a team
 * marker, where reddish jersey patches of other teams sit).  1 if found. */
int xbv_find_ball(const xbv_jersey_params_t *p, const xbv_region_t *regions, size_t n, const double (*boundary)[2],
                  int num_boundary, xbv_to_field_fn to_field, void *ctx, xbv_ball_t *out);

#ifdef __cplusplus
}
#endif
#endif
