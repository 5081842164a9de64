/* OBJECTS and PATHS from the tracks: each state predicted from its filter
 * time to the publication time plus the actuation latency. */
#include <algorithm>
#include <cmath>

#include "tracker_core.h"

namespace xbt {

static int8_t track_state(const RobotTrack &tr, int64_t frame_t, const Config &c)
{
    if ((double)(frame_t - tr.last_seen) * 1e-6 > c.robot.coast_limit)
        return xb::robot_state_t::TRACK_INVISIBLE;
    if ((double)(frame_t - tr.last_seen) * 1e-6 > c.robot.coast_after)
        return xb::robot_state_t::TRACK_COASTING;
    return tr.hits >= c.robot.confirm_frames ? xb::robot_state_t::TRACK_CONFIRMED : xb::robot_state_t::TRACK_NEW;
}

static void fill_ball(const BallTrack &b, int64_t frame_t, int64_t predict_t, const Config &c, xb::ball_state_t *o)
{
    *o = xb::ball_state_t();
    o->valid = b.valid;
    o->last_touch_team = (int8_t)b.touch_team;
    o->last_touch_id = (int8_t)b.touch_id;
    o->kick_utime = b.kick_utime;
    o->kick_speed = b.kick_speed;
    o->kicked = b.kicked;
    if (!b.valid)
        return;
    Vec4 s = ball_kf_state_at(b.kf, predict_t, c.ball);
    o->visible = frame_t - b.last_seen <= (int64_t)std::llround(c.frame_tolerance * 1e6);
    o->x = s(0);
    o->y = s(1);
    o->z = b.z;
    o->vx = s(2);
    o->vy = s(3);
    /* Moving: faster than rest_speed and than twice its own uncertainty, so
     * a fresh track's noisy first velocity is no motion. */
    double speed = std::hypot(s(2), s(3)), speed_sigma = std::sqrt(0.5 * (b.kf.P(2, 2) + b.kf.P(3, 3)));
    o->moving = speed > c.ball.rest_speed && speed > 2.0 * speed_sigma;
    o->held = b.held;
    o->last_seen_utime = b.last_seen;
}

void Tracker::objects(int64_t publish_utime, xb::objects_t *out)
{
    const int64_t predict_t = publish_utime + (int64_t)std::llround(cfg_.actuation_latency * 1e6);
    /* The tracks live on the capture clock. */
    const int64_t predict_cap = predict_t - clock_offset_us(clock_, cfg_.latency_bound);
    out->utime = publish_utime;
    out->seq = seq_objects_++;
    out->frame_utime = frame_t_;
    out->predict_utime = predict_t;
    /* A capture clock ahead of ours (a simulator after a stall) is no
     * negative latency: nothing is predicted backwards. */
    out->latency = std::max(0.0, (double)(publish_utime - frame_t_) * 1e-6);
    out->robots.clear();
    for (int team = 0; team < kTeams; team++)
        for (int id = 0; id < kIds; id++) {
            const RobotTrack &tr = robots_[team][id];
            if (!tr.active)
                continue;
            RobotKF kf = tr.kf;
            advance(&kf, tr, team, id, predict_cap);
            xb::robot_state_t r;
            r.team = (int8_t)team;
            r.id = (int8_t)id;
            r.track_state = track_state(tr, frame_t_, cfg_);
            r.x = kf.s(0);
            r.y = kf.s(1);
            r.phi = kf.s(2);
            r.vx = kf.s(3);
            r.vy = kf.s(4);
            r.omega = kf.s(5);
            r.ax = kf.s(6);
            r.ay = kf.s(7);
            r.alpha = tr.acc(2);
            r.pos_sigma = std::sqrt(0.5 * (kf.P(0, 0) + kf.P(1, 1)));
            /* Held, not extrapolated: the robot may have gone as far as its
             * top speed takes it since. */
            const double held_s = (double)(predict_cap - tr.last_seen) * 1e-6 - cfg_.robot.coast_limit;
            if (held_s > 0)
                r.pos_sigma = std::hypot(r.pos_sigma, cfg_.robot.max_speed * held_s);
            r.phi_sigma = std::sqrt(kf.P(2, 2));
            r.last_seen_utime = tr.last_seen;
            r.age = (double)(frame_t_ - tr.created) * 1e-6;
            out->robots.push_back(r);
        }
    out->num_robots = (int32_t)out->robots.size();
    fill_ball(ball_, frame_t_, predict_cap, cfg_, &out->ball);
    ball_track_published(&ball_);
    published_ = true;
    published_frames_++;
}

bool Tracker::paths_due() const { return published_frames_ > 0 && (published_frames_ - 1) % cfg_.paths_every == 0; }

static xb::path_t make_path(const PathBuffer &b, int8_t object, int team, int id)
{
    xb::path_t p;
    p.kind = xb::path_t::KIND_RECORDED;
    p.object = object;
    p.team = (int8_t)team;
    p.id = (int8_t)id;
    for (const PathPoint &pt : b.points) {
        p.x.push_back(pt.x);
        p.y.push_back(pt.y);
        p.t.push_back(pt.t);
    }
    p.num_points = (int32_t)b.points.size();
    return p;
}

void Tracker::paths(int64_t publish_utime, xb::paths_t *out) const
{
    out->utime = publish_utime;
    out->seq = seq_paths_++;
    out->paths.clear();
    for (int team = 0; team < kTeams; team++)
        for (int id = 0; id < kIds; id++)
            if (robots_[team][id].active)
                out->paths.push_back(make_path(robots_[team][id].path, xb::path_t::OBJECT_ROBOT, team, id));
    if (ball_.valid)
        out->paths.push_back(make_path(ball_.path, xb::path_t::OBJECT_BALL, -1, -1));
    out->num_paths = (int32_t)out->paths.size();
}

} // namespace xbt
