/* Value sanity of consumed messages (xb_sane.h). */
#include "xb_sane.h"

#include <math.h>
#include <stdio.h>

bool xb_sane_team_id(int team, int id) { return (team == 0 || team == 1) && id >= 0 && id <= 15; }

static bool coord_ok(double v) { return isfinite(v) && fabs(v) <= XB_SANE_MAX_COORD; }

bool xb_sane_position(double x, double y) { return coord_ok(x) && coord_ok(y); }

static const char *team_name(int team) { return team == 0 ? "YELLOW" : team == 1 ? "BLUE" : "?"; }

static bool pose_ok(const char *what, int team, int id, double x, double y, double phi, double vx, double vy,
                    double omega, char *why, size_t n)
{
    const char *bad = !coord_ok(x) ? "x" : !coord_ok(y) ? "y" : !isfinite(phi) || fabs(phi) > 100 ? "phi"
                      : !(hypot(vx, vy) <= XB_SANE_MAX_SPEED)                                      ? "speed"
                      : !(fabs(omega) <= XB_SANE_MAX_OMEGA)                                        ? "omega"
                                                                                                   : NULL;
    if (!bad)
        return true;
    snprintf(why, n, "%s %s %d: %s out of range (x %g, y %g, phi %g, v %g, omega %g)", what, team_name(team), id,
             bad, x, y, phi, hypot(vx, vy), omega);
    return false;
}

bool xb_sane_robot_state(const xb_robot_state_t *r, char *why, size_t n)
{
    if (!xb_sane_team_id(r->team, r->id)) {
        snprintf(why, n, "robot: team %d id %d out of range", r->team, r->id);
        return false;
    }
    if (!(fabs(r->ax) <= XB_SANE_MAX_ACCEL && fabs(r->ay) <= XB_SANE_MAX_ACCEL &&
          fabs(r->alpha) <= XB_SANE_MAX_ACCEL && r->pos_sigma >= 0 && r->phi_sigma >= 0)) {
        snprintf(why, n, "robot %s %d: acceleration or sigma out of range", team_name(r->team), r->id);
        return false;
    }
    return pose_ok("robot", r->team, r->id, r->x, r->y, r->phi, r->vx, r->vy, r->omega, why, n);
}

bool xb_sane_ball_state(const xb_ball_state_t *b, char *why, size_t n)
{
    if (!b->valid)
        return true;
    if (coord_ok(b->x) && coord_ok(b->y) && fabs(b->z) <= XB_SANE_MAX_COORD && hypot(b->vx, b->vy) <= XB_SANE_MAX_SPEED)
        return true;
    snprintf(why, n, "ball: out of range (x %g, y %g, z %g, v %g)", b->x, b->y, b->z, hypot(b->vx, b->vy));
    return false;
}

bool xb_sane_sim_robot(const xb_sim_robot_t *r, char *why, size_t n)
{
    if (!xb_sane_team_id(r->team, r->id)) {
        snprintf(why, n, "robot: team %d id %d out of range", r->team, r->id);
        return false;
    }
    return pose_ok("robot", r->team, r->id, r->x, r->y, r->phi, r->vx, r->vy, r->omega, why, n);
}
