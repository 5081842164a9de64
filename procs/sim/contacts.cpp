/* Contacts of World: robots are discs of the body radius with a flat front
 * (the kicker plate); walls enclose the field plus its boundary strip.
 * Penetration is removed along the contact normal and the approaching
 * normal velocity reflected with a restitution coefficient (impulses
 * between the two bodies' masses); tangential friction at contacts is not
 * modelled. */
#include <algorithm>
#include <cmath>

#include "world.h"

namespace sim {

namespace {

Eigen::Matrix2d rot(double phi) { return Eigen::Rotation2Dd(phi).toRotationMatrix(); }

struct Contact {
    double depth;  // > 0 when overlapping
    Vec2 normal;   // field frame, from the robot towards the other body
    Vec2 point;    // contact point on the robot, field frame
};

// Closest point of the robot hull (disc cut by the front plate) to q.
Contact hull_contact(const SimRobot &r, double front, const Vec2 &q, double other_radius)
{
    const Vec3 o = robot_pose(r.model, r.state);
    const Eigen::Matrix2d R = rot(o(2));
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

}  // namespace

void World::collide()
{
    const double X = field_.length / 2 + field_.boundary, Y = field_.width / 2 + field_.boundary;
    const double e = wp_.restitution_robot;
    // robots against the walls
    for (auto &rp : robots_) {
        SimRobot &r = *rp;
        const double rad = r.model.p.radius;
        for (int axis = 0; axis < 2; axis++) {
            const double lim = axis == 0 ? X : Y;
            for (double side : {-1.0, 1.0}) {
                const Vec3 o = robot_pose(r.model, r.state);
                const double depth = side * o(axis) + rad - lim;
                if (depth <= 0)
                    continue;
                const Vec2 n = axis == 0 ? Vec2(side, 0) : Vec2(0, side);
                r.state.cog_pos -= depth * n;
                // the wall is the "other body", at rest with infinite mass
                bounce(r, -n, -robot_velocity(r.model, r.state).head<2>(), 0, e);
            }
        }
    }
    // robot against robot (discs)
    for (size_t i = 0; i < robots_.size(); i++)
        for (size_t k = i + 1; k < robots_.size(); k++) {
            SimRobot &a = *robots_[i], &b = *robots_[k];
            const Vec3 pa = robot_pose(a.model, a.state), pb = robot_pose(b.model, b.state);
            Vec2 d = pb.head<2>() - pa.head<2>();
            const double dist = d.norm(), depth = a.model.p.radius + b.model.p.radius - dist;
            if (depth <= 0 || dist < 1e-9)
                continue;
            const Vec2 n = d / dist;
            const double ma = a.model.p.mass, mb = b.model.p.mass;
            a.state.cog_pos -= depth * mb / (ma + mb) * n;
            b.state.cog_pos += depth * ma / (ma + mb) * n;
            const Vec2 v_rel = robot_velocity(b.model, b.state).head<2>() - robot_velocity(a.model, a.state).head<2>();
            b.state.cog_vel += bounce(a, n, v_rel, mb, e);
        }
    if (ball_.held)
        return;
    // ball against robots
    for (auto &rp : robots_) {
        SimRobot &r = *rp;
        const Contact c = hull_contact(r, wp_.front, ball_.pos, wp_.ball.radius);
        if (c.depth <= 0)
            continue;
        ball_.pos += c.depth * c.normal;
        ball_.vel += bounce(r, c.normal, ball_.vel - point_velocity(r, c.point), wp_.ball.mass, wp_.ball.restitution_robot);
    }
    // ball against the walls
    const double br = wp_.ball.radius, ew = wp_.ball.restitution_wall;
    for (int axis = 0; axis < 2; axis++) {
        const double lim = (axis == 0 ? X : Y) - br;
        if (std::fabs(ball_.pos(axis)) <= lim)
            continue;
        const double side = ball_.pos(axis) > 0 ? 1 : -1;
        ball_.pos(axis) = side * lim;
        if (side * ball_.vel(axis) > 0)
            ball_.vel(axis) *= -ew;
    }
}

}  // namespace sim
