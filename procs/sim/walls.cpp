#include "walls.h"

#include <algorithm>

namespace sim {

std::vector<Wall> field_walls(const xb_field_params_t &f)
{
    using V = Eigen::Vector2d;
    const double X = f.length / 2 + f.boundary, Y = f.width / 2 + f.boundary;
    std::vector<Wall> w = {
        {V(-X, -Y), V(X, -Y), false}, {V(X, -Y), V(X, Y), false}, {V(X, Y), V(-X, Y), false}, {V(-X, Y), V(-X, -Y), false}};
    const double gx = f.length / 2, gy = f.goal_width / 2, back = gx + f.goal_depth;
    for (double s : {-1.0, 1.0}) {
        w.push_back({V(s * gx, gy), V(s * back, gy), true});
        w.push_back({V(s * back, gy), V(s * back, -gy), true});
        w.push_back({V(s * back, -gy), V(s * gx, -gy), true});
    }
    return w;
}

bool disc_wall_contact(const Eigen::Vector2d &c, double r, const Wall &w, double *depth, Eigen::Vector2d *normal)
{
    const Eigen::Vector2d ab = w.b - w.a;
    const double t = std::clamp((c - w.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector2d d = c - (w.a + t * ab);
    const double dist = d.norm();
    if (dist >= r || dist < 1e-12)
        return false;
    *depth = r - dist;
    *normal = d / dist;
    return true;
}

}  // namespace sim
