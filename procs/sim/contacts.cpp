/* Contacts of World: robots are discs of the body radius with a flat front
 * (the kicker plate); the walls are those of walls.h (boundary and goals).
 * Penetration is removed along the contact normal and the approaching
 * normal velocity reflected with a restitution coefficient (impulses
 * between the two bodies' masses); tangential friction at contacts is not
 * modelled.
 * Broad phase (WorldParams::broad_phase): before the narrow phase a pair is
 * skipped when the bodies' bounding discs about the robots' centres of gravity
 * (no trigonometry: radius + |cog offset|) cannot touch, or a robot's
 * bounding box misses a wall's.  The test is conservative and runs in the
 * same pair order on the current positions, so the trajectory is the same
 * bit for bit as with every pair through the narrow phase. */
#include <algorithm>
#include <cmath>

#include "world.h"

namespace sim {

namespace {

struct Contact {
    double depth;  // > 0 when overlapping
    Vec2 normal;   // field frame, from the robot towards the other body
    Vec2 point;    // contact point on the robot, field frame
};

// Closest point of the robot hull (disc cut by the front plate) to q.
Contact hull_contact(const SimRobot &r, double front, const Vec2 &q, double other_radius)
{
    const Vec3 o = robot_pose(r.model, r.state);
    const Eigen::Matrix2d &R = robot_rotation(r.state);
    const Vec2 p = R.transpose() * (q - o.head<2>());
    const double rad = r.model.p.radius, half = std::sqrt(std::max(rad * rad - front * front, 0.0));
    Vec2 c, n;
    const double len = std::max(p.norm(), 1e-12);
    if (p.x() >= front && std::fabs(p.y()) <= half) {
        c = Vec2(front, p.y());
        n = Vec2(1, 0);
    } else if (p.x() < front && rad * p.x() / len <= front) {
        c = rad * p / len;
        n = p / len;
    } else {
        c = Vec2(front, std::copysign(half, p.y()));
        n = (p - c).normalized();
    }
    const double dist = (p - c).dot(n);
    return {other_radius - dist, R * n, o.head<2>() + R * c};
}

Vec2 point_velocity(const SimRobot &r, const Vec2 &pt)
{
    const Vec3 o = robot_pose(r.model, r.state), v = robot_velocity(r.model, r.state);
    const Vec2 arm = pt - o.head<2>();
    return v.head<2>() + v(2) * Vec2(-arm.y(), arm.x());
}

// Impulse along n between a robot (at its centre of gravity) and a body of
// mass m_other moving with v_other; returns the other body's velocity change.
Vec2 bounce(SimRobot &r, const Vec2 &n, const Vec2 &v_rel, double m_other, double e)
{
    const double vn = v_rel.dot(n);
    if (vn >= 0)
        return Vec2::Zero();
    const double inv = 1 / r.model.p.mass + (m_other > 0 ? 1 / m_other : 0);
    const double j = -(1 + e) * vn / inv;
    r.state.cog_vel -= j / r.model.p.mass * n;
    return m_other > 0 ? Vec2(j / m_other * n) : Vec2::Zero();
}

// Radius about the centre of gravity that holds the whole robot.
double bound_radius(const SimRobot &r) { return r.model.p.radius + r.model.cog.norm(); }

bool far_from_wall(const Vec2 &c, double bound, const Wall &w)
{
    return std::max(w.a.x(), w.b.x()) < c.x() - bound || std::min(w.a.x(), w.b.x()) > c.x() + bound ||
           std::max(w.a.y(), w.b.y()) < c.y() - bound || std::min(w.a.y(), w.b.y()) > c.y() + bound;
}

bool far_apart(const Vec2 &a, const Vec2 &b, double reach) { return (a - b).squaredNorm() >= reach * reach; }

}  // namespace

void World::collide()
{
    const double e = wp_.restitution_robot;
    double depth;
    Vec2 n;
    const bool broad = wp_.broad_phase;
    bounds_.resize(robots_.size());
    for (size_t i = 0; i < robots_.size(); i++)
        bounds_[i] = bound_radius(*robots_[i]);
    // robots against the walls (discs)
    for (size_t i = 0; i < robots_.size(); i++) {
        SimRobot &r = *robots_[i];
        const double bound = bounds_[i];
        for (const Wall &w : walls_) {
            if (broad && far_from_wall(r.state.cog_pos, bound, w))
                continue;
            const Vec3 o = robot_pose(r.model, r.state);
            if (!disc_wall_contact(o.head<2>(), r.model.p.radius, w, &depth, &n))
                continue;
            r.state.cog_pos += depth * n;
            // the wall is the "other body", at rest with infinite mass
            bounce(r, -n, -robot_velocity(r.model, r.state).head<2>(), 0, e);
        }
    }
    // robot against robot (discs)
    for (size_t i = 0; i < robots_.size(); i++)
        for (size_t k = i + 1; k < robots_.size(); k++) {
            SimRobot &a = *robots_[i], &b = *robots_[k];
            if (broad && far_apart(a.state.cog_pos, b.state.cog_pos, bounds_[i] + bounds_[k]))
                continue;
            const Vec3 pa = robot_pose(a.model, a.state), pb = robot_pose(b.model, b.state);
            const Vec2 d = pb.head<2>() - pa.head<2>();
            const double dist = d.norm();
            depth = a.model.p.radius + b.model.p.radius - dist;
            if (depth <= 0 || dist < 1e-9)
                continue;
            n = d / dist;
            const double ma = a.model.p.mass, mb = b.model.p.mass;
            a.state.cog_pos -= depth * mb / (ma + mb) * n;
            b.state.cog_pos += depth * ma / (ma + mb) * n;
            const Vec2 v_rel = robot_velocity(b.model, b.state).head<2>() - robot_velocity(a.model, a.state).head<2>();
            b.state.cog_vel += bounce(a, n, v_rel, mb, e);
        }
    if (ball_.held)
        return;
    // ball against robots
    for (size_t i = 0; i < robots_.size(); i++) {
        SimRobot &r = *robots_[i];
        if (broad && far_apart(r.state.cog_pos, ball_.pos, bounds_[i] + wp_.ball.radius))
            continue;
        const Contact c = hull_contact(r, wp_.front, ball_.pos, wp_.ball.radius);
        if (c.depth <= 0)
            continue;
        ball_.pos += c.depth * c.normal;
        const Vec2 v_rel = ball_.vel - point_velocity(r, c.point);
        ball_.vel += bounce(r, c.normal, v_rel, wp_.ball.mass, wp_.ball.restitution_robot);
    }
    // ball against the walls and into the goals; the spin is kept (it slides after a bounce)
    for (const Wall &w : walls_) {
        if (!disc_wall_contact(ball_.pos, wp_.ball.radius, w, &depth, &n))
            continue;
        ball_.pos += depth * n;
        const double vn = ball_.vel.dot(n);
        const double e_wall = w.goal ? wp_.ball.restitution_goal : wp_.ball.restitution_wall;
        if (vn < 0)
            ball_.vel -= (1 + e_wall) * vn * n;
    }
}

}  // namespace sim
