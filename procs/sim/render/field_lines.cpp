/* SSL 2008 markings: boundary, halfway line, centre circle, and per goal the
 * defense area (two quarter circles joined by a straight stretch). */
#include "field_lines.hpp"

#include <algorithm>
#include <cmath>

xb_field_lines::xb_field_lines(const xb_field_params_t &f)
{
    double L = f.length / 2, W = f.width / 2, s = f.defense_stretch / 2, rd = f.defense_radius;
    segs_ = {{-L, -W, L, -W}, {L, -W, L, W}, {L, W, -L, W}, {-L, W, -L, -W}, {0, -W, 0, W}};
    arcs_.push_back({0, 0, f.center_circle_radius, 0, 2 * M_PI});
    for (int side = -1; side <= 1; side += 2) {
        double gx = side * L, front = gx - side * rd;
        segs_.push_back({front, -s, front, s});
        if (side > 0) {
            arcs_.push_back({gx, s, rd, M_PI / 2, M_PI});
            arcs_.push_back({gx, -s, rd, M_PI, 3 * M_PI / 2});
        } else {
            arcs_.push_back({gx, s, rd, 0, M_PI / 2});
            arcs_.push_back({gx, -s, rd, 3 * M_PI / 2, 2 * M_PI});
        }
    }
}

double xb_field_lines::distance(double x, double y) const
{
    double best = 1e9;
    for (const Seg &g : segs_) {
        double dx = g.x1 - g.x0, dy = g.y1 - g.y0;
        double t = std::clamp(((x - g.x0) * dx + (y - g.y0) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
        best = std::min(best, std::hypot(x - g.x0 - t * dx, y - g.y0 - t * dy));
    }
    for (const Arc &a : arcs_) {
        double ang = std::atan2(y - a.cy, x - a.cx);
        if (ang < a.a0)
            ang += 2 * M_PI;
        if (ang >= a.a0 && ang <= a.a1) {
            best = std::min(best, std::fabs(std::hypot(x - a.cx, y - a.cy) - a.r));
        } else {
            for (double e : {a.a0, a.a1})
                best = std::min(best, std::hypot(x - a.cx - a.r * std::cos(e), y - a.cy - a.r * std::sin(e)));
        }
    }
    return best;
}
