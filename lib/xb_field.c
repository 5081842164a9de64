#include "xb_field.h"

#include <math.h>

bool xb_field_inside(const xb_field_params_t *f, double x, double y, double margin)
{
    return fabs(x) <= f->length / 2 - margin && fabs(y) <= f->width / 2 - margin;
}

/* Signed distance to an axis-aligned box [x0, x1] x [y0, y1]. */
static double box_distance(double x, double y, double x0, double x1, double y0, double y1)
{
    double dx = fmax(x0 - x, x - x1), dy = fmax(y0 - y, y - y1);
    if (dx <= 0 && dy <= 0)
        return fmax(dx, dy);
    return hypot(fmax(dx, 0), fmax(dy, 0));
}

double xb_field_defense_distance(const xb_field_params_t *f, int side, double x, double y)
{
    double gx = side * f->length / 2;
    /* depth measured from the goal line into the field; behind the line counts as inside
     * the area's extension so a ball on the line stays "in the area" */
    double depth = (gx - x) * side;
    if (f->defense_rect)
        return box_distance(depth, y, -INFINITY, f->defense_radius, -f->defense_stretch / 2,
                            f->defense_stretch / 2);
    double s = f->defense_stretch / 2;
    double dy = fabs(y) > s ? fabs(y) - s : 0;
    double d = depth > 0 ? hypot(depth, dy) : dy;
    return d - f->defense_radius;
}

bool xb_field_in_goal(const xb_field_params_t *f, int side, double x, double y)
{
    double beyond = side * x - f->length / 2;
    return beyond > 0 && beyond <= f->goal_depth + 0.05 && fabs(y) < f->goal_width / 2;
}

void xb_field_restart_spot(const xb_field_params_t *f, double margin, double area_margin, double *x, double *y)
{
    double hx = f->length / 2 - margin, hy = f->width / 2 - margin;
    *x = fmax(-hx, fmin(hx, *x));
    *y = fmax(-hy, fmin(hy, *y));
    for (int side = -1; side <= 1; side += 2) {
        double d = xb_field_defense_distance(f, side, *x, *y);
        if (d >= area_margin)
            continue;
        /* push outward along the numerical gradient of the distance */
        for (int it = 0; it < 40 && d < area_margin; it++) {
            const double h = 1e-4;
            double gx = (xb_field_defense_distance(f, side, *x + h, *y) - xb_field_defense_distance(f, side, *x - h, *y)) / (2 * h);
            double gy = (xb_field_defense_distance(f, side, *x, *y + h) - xb_field_defense_distance(f, side, *x, *y - h)) / (2 * h);
            double n = hypot(gx, gy);
            if (n < 1e-9) {
                gx = -side, gy = 0, n = 1;
            }
            double step = area_margin - d + 1e-3;
            *x += gx / n * step;
            *y += gy / n * step;
            d = xb_field_defense_distance(f, side, *x, *y);
        }
    }
    *x = fmax(-hx, fmin(hx, *x));
    *y = fmax(-hy, fmin(hy, *y));
}
