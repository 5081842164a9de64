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

CameraProjector::CameraProjector(const xb_camera_model_t &cam, const ViewTransform &image_view)
    : cam_(cam), t_(image_view)
{
    /* Rodrigues: R = cos(a) I + (1 - cos(a)) k k^T + sin(a) [k]x, a = |rvec|, k = rvec / a */
    double a = std::sqrt(cam.rvec[0] * cam.rvec[0] + cam.rvec[1] * cam.rvec[1] + cam.rvec[2] * cam.rvec[2]);
    double k[3] = {0, 0, 0};
    if (a > 1e-15)
        for (int i = 0; i < 3; i++)
            k[i] = cam.rvec[i] / a;
    double c = std::cos(a), s = std::sin(a), C = 1 - c;
    double K[9] = {0, -k[2], k[1], k[2], 0, -k[0], -k[1], k[0], 0};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            R_[3 * i + j] = (i == j ? c : 0) + C * k[i] * k[j] + s * K[3 * i + j];
}

bool CameraProjector::project(double x, double y, double z, double *u, double *v) const
{
    double X = R_[0] * x + R_[1] * y + R_[2] * z + cam_.tvec[0];
    double Y = R_[3] * x + R_[4] * y + R_[5] * z + cam_.tvec[1];
    double Z = R_[6] * x + R_[7] * y + R_[8] * z + cam_.tvec[2];
    if (!(Z > 1e-9))
        return false;
    double a = X / Z, b = Y / Z, r2 = a * a + b * b;
    const double *d = cam_.dist; /* k1 k2 p1 p2 k3 */
    double radial = 1 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
    double xd = a * radial + 2 * d[2] * a * b + d[3] * (r2 + 2 * a * a);
    double yd = b * radial + d[2] * (r2 + 2 * b * b) + 2 * d[3] * a * b;
    *u = cam_.fx * xd + cam_.cx;
    *v = cam_.fy * yd + cam_.cy;
    return std::isfinite(*u) && std::isfinite(*v);
}

bool CameraProjector::map(double x, double y, double z, Vec2 *s) const
{
    double u, v;
    if (!project(x, y, z, &u, &v))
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
