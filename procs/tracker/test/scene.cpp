/* Ground truth and noisy detections for tracker tests (see scene.h). */
#include "scene.h"

#include <cmath>

namespace scene {

static const double kFrontOffset = 0.09 + 0.0215; // robot radius + ball radius

Scene crowd(int n)
{
    Scene s;
    for (int i = 0; i < n - 1; i++) {
        int team = i % 2, id = i / 2;
        double x = -2.5 + 0.7 * (i % 8), y = -1.5 + 1.0 * (i / 8);
        switch (i % 3) {
        case 0: s.robots.push_back({team, id, LINE, x, y, 0.4 * i, 0.3 + 0.05 * i, 0.5 * (i % 4), 0.2 * i}); break;
        case 1: s.robots.push_back({team, id, CIRCLE, x, y, 0.3 * i, 0.8, 0.35, 0.0}); break;
        default: s.robots.push_back({team, id, ACCEL, x, y, -0.2 * i, 1.5, 2.0, 0.0}); break;
        }
    }
    s.robots.push_back({1, 15, LINE, 0.0, 1.8, -M_PI / 2, 0.0, 0.0, -M_PI / 2});
    s.ball = true;
    s.kicker_team = 1;
    s.kicker_id = 15;
    s.kick_t = 1.0;
    return s;
}

int64_t frame_utime(const Scene &s, int frame) { return s.t0 + (int64_t)std::llround(frame * 1e6 / s.fps); }

double time_of(const Scene &s, int64_t utime) { return (double)(utime - s.epoch) * 1e-6; }

double frame_time(const Scene &s, int frame) { return time_of(s, frame_utime(s, frame)); }

static double wrap(double a) { return std::remainder(a, 2 * M_PI); }

static void set_body(Truth *tr)
{
    double c = std::cos(tr->phi), sn = std::sin(tr->phi);
    tr->bvx = c * tr->vx + sn * tr->vy;
    tr->bvy = -sn * tr->vx + c * tr->vy;
}

Truth robot_truth(const Plan &p, double t)
{
    Truth tr{};
    double ch = std::cos(p.heading), sh = std::sin(p.heading);
    switch (p.motion) {
    case LINE:
        tr.x = p.x0 + ch * p.speed * t;
        tr.y = p.y0 + sh * p.speed * t;
        tr.vx = ch * p.speed;
        tr.vy = sh * p.speed;
        tr.phi = wrap(p.phi0 + p.param * t);
        tr.omega = p.param;
        break;
    case CIRCLE: {
        double w = p.speed / p.param, a = p.heading + w * t;
        tr.x = p.x0 + p.param * std::cos(a);
        tr.y = p.y0 + p.param * std::sin(a);
        tr.vx = -p.speed * std::sin(a);
        tr.vy = p.speed * std::cos(a);
        tr.phi = wrap(a + M_PI / 2); // facing along the circle
        tr.omega = w;
        break;
    }
    case ACCEL: {
        double t1 = p.speed / p.param; // end of the acceleration
        double s = t < t1 ? 0.5 * p.param * t * t : 0.5 * p.param * t1 * t1 + p.speed * (t - t1);
        double v = t < t1 ? p.param * t : p.speed;
        tr.x = p.x0 + ch * s;
        tr.y = p.y0 + sh * s;
        tr.vx = ch * v;
        tr.vy = sh * v;
        tr.phi = wrap(p.heading);
        break;
    }
    }
    set_body(&tr);
    return tr;
}

const Plan *find_plan(const Scene &s, int team, int id)
{
    for (const Plan &p : s.robots)
        if (p.team == team && p.id == id)
            return &p;
    return nullptr;
}

void ball_truth(const Scene &s, double t, double out[4])
{
    const Plan *k = find_plan(s, s.kicker_team, s.kicker_id);
    Truth r = k ? robot_truth(*k, std::min(t, s.kick_t)) : Truth{};
    double c = std::cos(r.phi), sn = std::sin(r.phi);
    double x0 = r.x + c * kFrontOffset, y0 = r.y + sn * kFrontOffset;
    double dt = t - s.kick_t;
    if (dt <= 0) {
        out[0] = x0;
        out[1] = y0;
        out[2] = out[3] = 0;
        return;
    }
    /* Sliding down to the rolling speed, then rolling to a stop. */
    double v_roll = s.kick_speed * 5.0 / 7.0, t_slide = (s.kick_speed - v_roll) / s.slide_decel;
    double dist, v;
    if (dt < t_slide) {
        v = s.kick_speed - s.slide_decel * dt;
        dist = 0.5 * (s.kick_speed + v) * dt;
    } else {
        double tr = std::min(dt - t_slide, v_roll / s.roll_decel);
        v = v_roll - s.roll_decel * tr;
        dist = 0.5 * (s.kick_speed + v_roll) * t_slide + 0.5 * (v_roll + v) * tr;
    }
    out[0] = x0 + c * dist;
    out[1] = y0 + sn * dist;
    out[2] = c * v;
    out[3] = sn * v;
}

static bool in_window(const std::vector<Window> &w, int team, int id, int frame)
{
    for (const Window &x : w)
        if (x.team == team && x.id == id && frame >= x.from && frame < x.to)
            return true;
    return false;
}

xb::detections_t detections(const Scene &s, int frame, std::mt19937_64 &rng)
{
    std::normal_distribution<double> n01(0.0, 1.0);
    xb::detections_t d;
    d.frame_utime = frame_utime(s, frame);
    d.utime = d.frame_utime + (int64_t)std::llround(s.vision_latency * 1e6);
    d.seq = frame;
    d.camera_id = (int16_t)s.camera_id;
    double t = frame_time(s, frame);
    for (const Plan &p : s.robots) {
        if (in_window(s.hidden, p.team, p.id, frame))
            continue;
        if (p.team == s.removed_team && p.id == s.removed_id && frame >= s.removed_from)
            continue;
        Truth tr = robot_truth(p, t);
        xb::robot_detection_t r{};
        r.team = (int8_t)p.team;
        r.id = (int8_t)p.id;
        r.x = tr.x + s.pos_sigma * n01(rng);
        r.y = tr.y + s.pos_sigma * n01(rng);
        r.phi = wrap(tr.phi + s.phi_sigma * n01(rng));
        r.confidence = 1.0;
        r.markers_seen = 0x1F;
        if (in_window(s.incomplete, p.team, p.id, frame)) {
            /* Two ID markers lost: the id reads wrong, the angle is garbage. */
            r.markers_seen = 0x13;
            r.id = (int8_t)(p.id & 0x3);
            r.phi = wrap(tr.phi + 2.0);
            r.confidence = 0.5;
        }
        d.robots.push_back(r);
    }
    d.num_robots = (int32_t)d.robots.size();
    if (s.ball && !(frame >= s.ball_hidden_from && frame < s.ball_hidden_to)) {
        double b[4];
        ball_truth(s, t, b);
        xb::ball_detection_t bd{};
        bd.x = b[0] + s.ball_sigma * n01(rng);
        bd.y = b[1] + s.ball_sigma * n01(rng);
        bd.z = 0.0215;
        bd.confidence = 1.0;
        bd.area = 40;
        d.balls.push_back(bd);
    }
    d.num_balls = (int32_t)d.balls.size();
    return d;
}

xb::robot_cmd_t commands(const Scene &s, int team, int frame)
{
    xb::robot_cmd_t c{};
    c.utime = frame_utime(s, frame);
    c.seq = frame;
    c.team = (int8_t)team;
    c.source = "scene";
    double t = frame_time(s, frame);
    for (const Plan &p : s.robots) {
        if (p.team != team)
            continue;
        const double h = 1e-3;
        Truth tr = robot_truth(p, t), a = robot_truth(p, t + h), b = robot_truth(p, std::max(0.0, t - h));
        double span = t + h - std::max(0.0, t - h);
        xb::robot_command_t rc{};
        rc.id = (int8_t)p.id;
        rc.level = xb::robot_command_t::LEVEL_BODY_VELOCITY;
        rc.vx = tr.bvx + s.cmd_tau * (a.bvx - b.bvx) / span;
        rc.vy = tr.bvy + s.cmd_tau * (a.bvy - b.bvy) / span;
        rc.omega = tr.omega + s.cmd_tau * (a.omega - b.omega) / span;
        c.commands.push_back(rc);
    }
    c.num_commands = (int32_t)c.commands.size();
    return c;
}

} // namespace scene
