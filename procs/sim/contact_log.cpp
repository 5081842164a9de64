#include "contact_log.h"

#include <algorithm>
#include <cmath>

#include "walls.h"
#include "world.h"

namespace sim {

namespace {

using V2 = Eigen::Vector2d;

// Gap between a robot's hull (disc cut by the kicker plate at `front`) and a
// disc of radius r at q, field frame; *n is the unit normal from the hull
// towards q.
double hull_gap(const Vec3 &o, double rad, double front, const V2 &q, double r, V2 *n)
{
    const Eigen::Rotation2Dd R(o(2));
    const V2 p = R.inverse() * (q - o.head<2>());
    const double half = std::sqrt(std::max(rad * rad - front * front, 0.0)), len = std::max(p.norm(), 1e-12);
    V2 c, nl;
    if (p.x() >= front && std::fabs(p.y()) <= half) {
        c = V2(front, p.y());
        nl = V2(1, 0);
    } else if (p.x() < front && rad * p.x() / len <= front) {
        c = rad * p / len;
        nl = p / len;
    } else {
        c = V2(front, std::copysign(half, p.y()));
        nl = (p - c).normalized();
    }
    *n = R * nl;
    return (p - c).dot(nl) - r;
}

// Distance from c to segment ab and the closest point.
double segment_distance(const V2 &c, const Wall &w, V2 *closest)
{
    const V2 ab = w.b - w.a;
    const double t = std::clamp((c - w.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    *closest = w.a + t * ab;
    return (c - *closest).norm();
}

// Whether the gap between a disc of radius r at c and wall w is surely beyond
// kRelease (their boxes apart by more): then the pair needs no distance.
bool wall_far(const V2 &c, double r, const Wall &w)
{
    const double reach = r + ContactLog::kRelease;
    return std::max(w.a.x(), w.b.x()) < c.x() - reach || std::min(w.a.x(), w.b.x()) > c.x() + reach ||
           std::max(w.a.y(), w.b.y()) < c.y() - reach || std::min(w.a.y(), w.b.y()) > c.y() + reach;
}

// Hysteresis: touching below kTouch, released beyond kRelease.  Returns true
// when a touch begins.
bool update(uint8_t *state, double gap)
{
    if (*state) {
        if (gap > ContactLog::kRelease)
            *state = 0;
        return false;
    }
    if (gap < ContactLog::kTouch) {
        *state = 1;
        return true;
    }
    return false;
}

}  // namespace

void ContactLog::begin(const World &w, int kind, int a, int b, const V2 &pt, double speed)
{
    ContactEvent e;
    e.t_us = w.time_us();
    e.kind = kind;
    e.team_a = w.robot(a).team;
    e.id_a = w.robot(a).id;
    if (b >= 0) {
        e.team_b = w.robot(b).team;
        e.id_b = w.robot(b).id;
    }
    e.point = pt;
    e.rel_speed = std::max(speed, 0.0);
    pending_.push_back(e);
    by_kind_[kind]++;
    if (kind == xb::sim_contact_t::KIND_ROBOT_ROBOT)
        robot_contacts_++;
}

void ContactLog::observe(const World &w)
{
    const int n = w.num_robots();
    if (walls_.empty())
        walls_ = field_walls(w.field());
    const std::vector<Wall> &walls = walls_;
    const size_t pairs = (size_t)n * (n > 0 ? n - 1 : 0) / 2;
    if (!primed_ || prev_.size() != (size_t)n || rw_.size() != (size_t)n * walls.size()) {
        // Contacts that exist when counting starts (or after a teleport) are not new.
        rr_.assign(pairs, 0);
        rw_.assign((size_t)n * walls.size(), 0);
        rb_.assign(n, 0);
        prev_.resize(n);
    }
    std::vector<Eigen::Vector3d> &pose = pose_, &vel = vel_;
    pose.resize(n);
    vel.resize(n);
    for (int i = 0; i < n; i++) {
        pose[i] = robot_pose(w.robot(i).model, w.robot(i).state);
        vel[i] = robot_velocity(w.robot(i).model, w.robot(i).state);
    }
    const bool count = primed_;
    size_t k = 0;
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++, k++) {
            const V2 d = pose[j].head<2>() - pose[i].head<2>();
            const double ri = w.robot(i).model.p.radius, rj = w.robot(j).model.p.radius;
            const double reach = ri + rj + kRelease;
            if (d.squaredNorm() > reach * reach) {  // gap > kRelease: released, no touch begins
                rr_[k] = 0;
                continue;
            }
            const double gap = d.norm() - ri - rj;
            if (update(&rr_[k], gap) && count) {
                const V2 nn = d.normalized();
                const double vn = (prev_[j].vel - prev_[i].vel).dot(nn);
                begin(w, xb::sim_contact_t::KIND_ROBOT_ROBOT, i, j, pose[i].head<2>() + ri * nn, -vn);
            }
        }
    for (int i = 0; i < n; i++) {
        const double r = w.robot(i).model.p.radius;
        for (size_t m = 0; m < walls.size(); m++) {
            if (wall_far(pose[i].head<2>(), r, walls[m])) {
                rw_[i * walls.size() + m] = 0;
                continue;
            }
            V2 c;
            const double dist = segment_distance(pose[i].head<2>(), walls[m], &c);
            if (update(&rw_[i * walls.size() + m], dist - r) && count) {
                const V2 nn = (pose[i].head<2>() - c).normalized();
                begin(w, xb::sim_contact_t::KIND_ROBOT_WALL, i, -1, c, -prev_[i].vel.dot(nn));
            }
        }
        V2 nn;
        const double br = w.params().ball.radius;
        // the hull lies within the disc: beyond it plus kRelease the gap is too
        if ((w.ball().pos - pose[i].head<2>()).norm() > r + br + kRelease) {
            rb_[i] = 0;
            continue;
        }
        const double gap = hull_gap(pose[i], r, w.params().front, w.ball().pos, br, &nn);
        if (update(&rb_[i], gap) && count) {
            const V2 arm = w.ball().pos - br * nn - prev_[i].pos;
            const V2 v_pt = prev_[i].vel + prev_[i].omega * V2(-arm.y(), arm.x());
            begin(w, xb::sim_contact_t::KIND_ROBOT_BALL, i, -1, w.ball().pos - br * nn,
                  -(prev_ball_vel_ - v_pt).dot(nn));
        }
    }
    for (int i = 0; i < n; i++)
        prev_[i] = {pose[i].head<2>(), vel[i].head<2>(), vel[i](2), pose[i](2)};
    prev_ball_vel_ = w.ball().vel;
    primed_ = true;
}

std::vector<ContactEvent> ContactLog::take()
{
    std::vector<ContactEvent> out;
    out.swap(pending_);
    return out;
}

void contacts_to_truth(ContactLog &log, int64_t epoch_us, xb::sim_truth_t *t)
{
    t->robot_contacts = (int32_t)std::min<int64_t>(log.robot_contacts(), INT32_MAX);
    t->contacts.clear();
    for (const ContactEvent &e : log.take()) {
        xb::sim_contact_t c;
        c.utime = epoch_us + e.t_us;
        c.kind = (int8_t)e.kind;
        c.team_a = (int8_t)e.team_a;
        c.id_a = (int8_t)e.id_a;
        c.team_b = (int8_t)e.team_b;
        c.id_b = (int8_t)e.id_b;
        c.x = e.point.x();
        c.y = e.point.y();
        c.rel_speed = e.rel_speed;
        t->contacts.push_back(c);
    }
    t->num_contacts = (int32_t)t->contacts.size();
}

}  // namespace sim
