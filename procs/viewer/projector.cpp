/* Field -> screen for the field and the pixel view (projector.hpp). */
#include "projector.hpp"

#include <cmath>

namespace viewer {

Vec2 Projector::map(double x, double y, double z) const
{
    Vec2 s{NAN, NAN};
    map(x, y, z, &s);
    return s;
}

double Projector::px_per_m(double x, double y, double z) const
{
    const double d = 0.05;
    Vec2 a = map(x, y, z), b = map(x + d, y, z), c = map(x, y + d, z);
    double k = 0.5 * (std::hypot(b.x - a.x, b.y - a.y) + std::hypot(c.x - a.x, c.y - a.y)) / d;
    return std::isfinite(k) ? k : 0;
}

double Projector::screen_angle(double x, double y, double z, double phi) const
{
    const double d = 0.05;
    Vec2 a = map(x, y, z), b = map(x + d * std::cos(phi), y + d * std::sin(phi), z);
    return std::atan2(-(b.y - a.y), b.x - a.x);
}

bool FieldProjector::map(double x, double y, double, Vec2 *s) const
{
    *s = t_.to_screen(Vec2{x, y});
    return true;
}

bool FieldProjector::unmap(Vec2 s, double, double *x, double *y) const
{
    Vec2 f = t_.to_field(s);
    *x = f.x;
    *y = f.y;
    return true;
}

bool CameraProjector::map(double x, double y, double z, Vec2 *s) const
{
    double u, v;
    xb_camera_project(&cam_, x, y, z, &u, &v);
    if (!std::isfinite(u) || !std::isfinite(v))
        return false;
    *s = pixel(u, v);
    return true;
}

bool CameraProjector::unmap(Vec2 s, double z, double *x, double *y) const
{
    Vec2 p = t_.to_field(s);
    return xb_camera_backproject(&cam_, p.x, -p.y, z, x, y) == 0;
}

} // namespace viewer
