/* Field geometry of the rules (referee, regie): playing area, goals and
 * defence areas in the field frame (origin at the centre spot, +x toward the
 * goal at +x).  A side is +1 (the goal at +x) or -1.  Host only, pure. */
#ifndef XB_FIELD_H
#define XB_FIELD_H
#include <stdbool.h>

#include "xb_params.h"

/* (x, y) inside the playing area shrunk by margin (negative margin: grown). */
bool xb_field_inside(const xb_field_params_t *f, double x, double y, double margin);
/* Signed distance from (x, y) to the defence area of the goal on `side`:
 * negative inside, positive outside (metres). */
double xb_field_defense_distance(const xb_field_params_t *f, int side, double x, double y);
/* (x, y) behind the goal line of `side` between the posts, within the goal's depth. */
bool xb_field_in_goal(const xb_field_params_t *f, int side, double x, double y);
/* Moves (x, y) to the nearest point at least `margin` inside the playing area
 * and at least `area_margin` outside both defence areas. */
void xb_field_restart_spot(const xb_field_params_t *f, double margin, double area_margin, double *x, double *y);
#endif
