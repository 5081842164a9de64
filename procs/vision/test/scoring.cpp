/* The robot matching of scoring.hpp. */
#include "scoring.hpp"

#include <algorithm>
#include <cmath>

namespace xbv_test {

double quantile(std::vector<double> v, double q)
{
    if (v.empty())
        return NAN;
    std::sort(v.begin(), v.end());
    return v[(size_t)std::min<double>(v.size() - 1, std::floor(q * (v.size() - 1) + 0.5))];
}

bool overlapping(const xb_render_scene_t &s, double d)
{
    for (int i = 0; i < s.num_robots; i++)
        for (int j = i + 1; j < s.num_robots; j++)
            if (std::hypot(s.robots[i].x - s.robots[j].x, s.robots[i].y - s.robots[j].y) < d)
                return true;
    return false;
}

static bool touches_another(const xb_render_scene_t &s, int k, double touching)
{
    for (int j = 0; j < s.num_robots; j++)
        if (j != k && std::hypot(s.robots[k].x - s.robots[j].x, s.robots[k].y - s.robots[j].y) < touching)
            return true;
    return false;
}

void score(const xb_render_scene_t &s, const std::vector<xbv_robot_t> &robots, Figures &f, double touching,
           double vmin, double vmax)
{
    std::vector<bool> used(robots.size(), false);
    bool all_speeds = vmin <= 0 && vmax >= 1e9;
    f.frames++;
    for (int k = 0; k < s.num_robots; k++) {
        const xb_render_robot_t &t = s.robots[k];
        if (touching > 0 && touches_another(s, k, touching)) {
            for (size_t i = 0; i < robots.size(); i++)
                if (std::hypot(robots[i].x - t.x, robots[i].y - t.y) < 0.1)
                    used[i] = true;
            continue;
        }
        double v = std::hypot(t.vx, t.vy);
        bool counted = v >= vmin && v < vmax;
        f.robot_frames += counted;
        for (size_t i = 0; i < robots.size(); i++) {
            const xbv_robot_t &d = robots[i];
            double e = std::hypot(d.x - t.x, d.y - t.y);
            if (used[i] || d.team != t.team || d.id != t.id || e > 0.05)
                continue;
            used[i] = true;
            if (!counted)
                break;
            f.found++;
            f.reconstructed += d.reconstructed;
            f.pos_err.push_back(e * 1000);
            f.ang_err.push_back(std::fabs(std::remainder(d.phi - t.phi, 2 * M_PI)) * 180 / M_PI);
            break;
        }
    }
    if (all_speeds)
        for (bool u : used)
            f.false_robots += !u;
}

} // namespace xbv_test
