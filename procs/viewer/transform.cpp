/* Field <-> screen transform (transform.hpp). */
#include "transform.hpp"

#include <algorithm>
#include <cmath>

namespace viewer {

void ViewTransform::set_viewport(double width, double height)
{
    w_ = std::max(1.0, width);
    h_ = std::max(1.0, height);
}

void ViewTransform::fit_rect(Vec2 lo, Vec2 hi)
{
    double field_w = std::fabs(hi.x - lo.x), field_h = std::fabs(hi.y - lo.y);
    double c = std::fabs(std::cos(rotation_)), s = std::fabs(std::sin(rotation_));
    double ex = c * field_w + s * field_h, ey = s * field_w + c * field_h;
    centre_ = Vec2{(lo.x + hi.x) / 2, (lo.y + hi.y) / 2};
    scale_ = std::min(w_ / std::max(ex, 1e-6), h_ / std::max(ey, 1e-6));
}

Vec2 ViewTransform::to_screen(Vec2 f) const
{
    double dx = f.x - centre_.x, dy = f.y - centre_.y;
    double c = std::cos(rotation_), s = std::sin(rotation_);
    double rx = c * dx - s * dy, ry = s * dx + c * dy;
    return Vec2{w_ / 2 + scale_ * rx, h_ / 2 - scale_ * ry};
}

Vec2 ViewTransform::to_field(Vec2 p) const
{
    double rx = (p.x - w_ / 2) / scale_, ry = (h_ / 2 - p.y) / scale_;
    double c = std::cos(rotation_), s = std::sin(rotation_);
    return Vec2{centre_.x + c * rx + s * ry, centre_.y - s * rx + c * ry};
}

void ViewTransform::zoom_at(Vec2 screen, double factor)
{
    if (!(factor > 0) || !std::isfinite(factor))
        return;
    Vec2 f = to_field(screen);
    scale_ = std::clamp(scale_ * factor, 1e-3, 1e6);
    /* Put f back under the cursor: the new centre is f minus the cursor's offset. */
    Vec2 now = to_field(screen);
    centre_.x += f.x - now.x;
    centre_.y += f.y - now.y;
}

void ViewTransform::pan(double du, double dv)
{
    Vec2 a = to_field(Vec2{w_ / 2, h_ / 2}), b = to_field(Vec2{w_ / 2 + du, h_ / 2 + dv});
    centre_.x -= b.x - a.x;
    centre_.y -= b.y - a.y;
}

void ViewTransform::rotate(double dtheta)
{
    if (std::isfinite(dtheta))
        rotation_ = std::remainder(rotation_ + dtheta, 2 * M_PI);
}

} // namespace viewer
