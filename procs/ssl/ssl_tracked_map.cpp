/* OBJECTS <-> TrackerWrapperPacket: see ssl_tracked_map.h. */
#include "ssl_tracked_map.h"

#include <cstdio>
#include <random>

namespace sslb {

namespace {

float visibility(int8_t track_state)
{
    switch (track_state) {
    case xb::robot_state_t::TRACK_NEW:
    case xb::robot_state_t::TRACK_CONFIRMED: return 1.0f;
    case xb::robot_state_t::TRACK_COASTING: return 0.5f;
    default: return 0.0f;
    }
}

int8_t track_state(float vis)
{
    if (vis >= 0.75f)
        return xb::robot_state_t::TRACK_CONFIRMED;
    if (vis > 0.25f)
        return xb::robot_state_t::TRACK_COASTING;
    return xb::robot_state_t::TRACK_INVISIBLE;
}

/* Finite and in range: position on a field, an angle (radians, a few turns), speeds a robot
 * reaches (xb_sane.h). */
bool robot_finite(const xb::robot_state_t &r)
{
    return finite_coord(r.x) && finite_coord(r.y) && std::fabs(r.phi) <= 100 && std::isfinite(r.omega) &&
           std::fabs(r.omega) <= XB_SANE_MAX_OMEGA && std::hypot(r.vx, r.vy) <= XB_SANE_MAX_SPEED;
}

bool v2_ok(const ssl::Vector2 &v) { return finite_coord(v.x()) && finite_coord(v.y()); }
bool v3_ok(const ssl::Vector3 &v) { return finite_coord(v.x()) && finite_coord(v.y()) && finite_coord(v.z()); }

} // namespace

void objects_to_ssl(const xb::objects_t &o, const TrackedParams &p, ssl::TrackerWrapperPacket *w, Problems *pr)
{
    w->Clear();
    w->set_uuid(p.uuid);
    w->set_source_name(p.source_name);
    ssl::TrackedFrame *f = w->mutable_tracked_frame();
    f->set_frame_number((uint32_t)o.seq);
    f->set_timestamp(utime_to_s(o.predict_utime ? o.predict_utime : o.frame_utime));
    const xb::ball_state_t &b = o.ball;
    if (b.valid) {
        if (finite_coord(b.x) && finite_coord(b.y) && finite_coord(b.z) && std::hypot(b.vx, b.vy) <= XB_SANE_MAX_SPEED) {
            ssl::TrackedBall *tb = f->add_balls();
            tb->mutable_pos()->set_x((float)b.x);
            tb->mutable_pos()->set_y((float)b.y);
            tb->mutable_pos()->set_z((float)b.z);
            tb->mutable_vel()->set_x((float)b.vx);
            tb->mutable_vel()->set_y((float)b.vy);
            tb->mutable_vel()->set_z(0.0f);
            tb->set_visibility(b.visible ? 1.0f : 0.0f);
        } else {
            pr->add("OBJECTS ball with non-finite state left out");
        }
    }
    for (const xb::robot_state_t &r : o.robots) {
        if (!valid_team(r.team) || !valid_id(r.id) || !robot_finite(r)) {
            pr->add("OBJECTS robot with a bad team, id or non-finite state left out");
            continue;
        }
        ssl::TrackedRobot *tr = f->add_robots();
        tr->mutable_robot_id()->set_id((uint32_t)r.id);
        tr->mutable_robot_id()->set_team(team_to_ssl(r.team));
        tr->mutable_pos()->set_x((float)r.x);
        tr->mutable_pos()->set_y((float)r.y);
        tr->set_orientation((float)r.phi);
        tr->mutable_vel()->set_x((float)r.vx);
        tr->mutable_vel()->set_y((float)r.vy);
        tr->set_vel_angular((float)r.omega);
        tr->set_visibility(visibility(r.track_state));
    }
}

bool ssl_to_objects(const ssl::TrackerWrapperPacket &w, const TrackedParams &p, int64_t recv_utime, int64_t seq,
                    xb::objects_t *o, Problems *pr)
{
    if (!w.has_tracked_frame()) {
        pr->add("SSL tracker packet without a tracked frame");
        return false;
    }
    const ssl::TrackedFrame &f = w.tracked_frame();
    int64_t t = 0;
    if (!s_to_utime(f.timestamp(), &t)) {
        pr->add("SSL tracked frame timestamp " + std::to_string(f.timestamp()) + " is not a time");
        return false;
    }
    *o = xb::objects_t{};
    o->utime = recv_utime;
    o->seq = seq;
    o->frame_utime = t;
    o->predict_utime = t;
    o->latency = 0;
    o->ball.last_touch_team = -1;
    o->ball.last_touch_id = -1;
    for (const ssl::TrackedBall &b : f.balls()) {
        if (!v3_ok(b.pos()) || (b.has_vel() && !v3_ok(b.vel())) || !std::isfinite(b.visibility())) {
            pr->add("SSL tracked ball with non-finite numbers dropped");
            continue;
        }
        xb::ball_state_t &ob = o->ball;
        ob.valid = 1;
        ob.visible = !b.has_visibility() || b.visibility() >= 0.5f;
        ob.x = b.pos().x();
        ob.y = b.pos().y();
        ob.z = b.pos().z();
        ob.vx = b.has_vel() ? b.vel().x() : 0.0;
        ob.vy = b.has_vel() ? b.vel().y() : 0.0;
        ob.moving = std::hypot(ob.vx, ob.vy) > 0.05;
        ob.last_seen_utime = ob.visible ? t : 0;
        break; /* the first ball is the primary one */
    }
    for (const ssl::TrackedRobot &r : f.robots()) {
        int team = team_from_ssl(r.robot_id().team());
        if (team < 0 || !r.robot_id().has_id() || !valid_id(r.robot_id().id())) {
            pr->add("SSL tracked robot without a team or with an id outside 0..15 dropped");
            continue;
        }
        if (!v2_ok(r.pos()) || !std::isfinite(r.orientation()) || (r.has_vel() && !v2_ok(r.vel())) ||
            !std::isfinite(r.vel_angular()) || !std::isfinite(r.visibility())) {
            pr->add("SSL tracked robot with non-finite numbers dropped");
            continue;
        }
        if ((int)o->robots.size() >= p.max_robots) {
            pr->add("SSL tracked frame with more than " + std::to_string(p.max_robots) + " robots");
            break;
        }
        xb::robot_state_t s{};
        s.team = (int8_t)team;
        s.id = (int8_t)r.robot_id().id();
        s.track_state = track_state(r.has_visibility() ? r.visibility() : 1.0f);
        s.x = r.pos().x();
        s.y = r.pos().y();
        s.phi = std::remainder((double)r.orientation(), 2 * M_PI);
        s.vx = r.has_vel() ? r.vel().x() : 0.0;
        s.vy = r.has_vel() ? r.vel().y() : 0.0;
        s.omega = r.vel_angular();
        s.last_seen_utime = s.track_state == xb::robot_state_t::TRACK_INVISIBLE ? 0 : t;
        o->robots.push_back(s);
    }
    o->num_robots = (int32_t)o->robots.size();
    return true;
}

std::string random_uuid()
{
    std::random_device rd;
    unsigned char b[16];
    for (int i = 0; i < 16; i += 4) {
        uint32_t r = rd();
        for (int k = 0; k < 4; k++)
            b[i + k] = (unsigned char)(r >> (8 * k));
    }
    b[6] = (unsigned char)((b[6] & 0x0F) | 0x40);
    b[8] = (unsigned char)((b[8] & 0x3F) | 0x80);
    char s[37];
    snprintf(s, sizeof s, "%02x%02x%02x%02x-%02x%02x-%02x%02x-%02x%02x-%02x%02x%02x%02x%02x%02x", b[0], b[1], b[2],
             b[3], b[4], b[5], b[6], b[7], b[8], b[9], b[10], b[11], b[12], b[13], b[14], b[15]);
    return s;
}

} // namespace sslb
