/* Ball track and its events (see ball_track.h). */
#include "ball_track.h"

#include <cmath>

namespace xbt {

namespace {

/* Index of the candidate nearest the prediction within the gate, or of the
 * first candidate when there is no track yet; -1 if none. */
int choose_candidate(const BallTrack &b, const std::vector<BallCandidate> &cands, const BallConfig &c)
{
    if (cands.empty())
        return -1;
    if (!b.valid)
        return 0;
    int best = -1;
    double best_d = c.gate_dist;
    for (size_t i = 0; i < cands.size(); i++) {
        double d = std::hypot(cands[i].x - b.kf.s(0), cands[i].y - b.kf.s(1));
        if (d < best_d) {
            best_d = d;
            best = (int)i;
        }
    }
    return best;
}

/* Nearest robot centre to (x, y) closer than radius, or -1. */
int nearest_robot(const std::vector<RobotView> &robots, double x, double y, double radius)
{
    int best = -1;
    double best_d = radius;
    for (size_t i = 0; i < robots.size(); i++) {
        double d = std::hypot(robots[i].x - x, robots[i].y - y);
        if (d < best_d) {
            best_d = d;
            best = (int)i;
        }
    }
    return best;
}

void start_launch(BallTrack *b, const Vec4 &prev, const std::vector<RobotView> &robots, const BallConfig &c)
{
    if (b->launch_frames > 0 && !b->kick_reported)
        return; // a second step of the same launch: keep the state before it
    int r = nearest_robot(robots, prev(0), prev(1), c.kick_radius);
    b->launch_frames = c.kick_settle_frames;
    b->kick_reported = false;
    b->pre_speed = std::hypot(prev(2), prev(3));
    b->pre_x = prev(0);
    b->pre_y = prev(1);
    b->kick_team = r >= 0 ? robots[r].team : -1;
    b->kick_id = r >= 0 ? robots[r].id : -1;
}

/* Launch speed v0 and time since the launch from the distance travelled
 * and the speed now, decelerating by a all the way. */
void launch_back(double dist, double speed, double a, double *v0, double *since)
{
    *since = dist / speed;
    for (int i = 0; i < 3; i++) {
        *v0 = speed + a * *since;
        *since = dist / (0.5 * (*v0 + speed));
    }
    *v0 = speed + a * *since;
}

bool moves_away_from_kicker(const BallTrack *b, const std::vector<RobotView> &robots)
{
    for (const RobotView &r : robots)
        if (r.team == b->kick_team && r.id == b->kick_id)
            return b->kf.s(2) * (b->pre_x - r.x) + b->kf.s(3) * (b->pre_y - r.y) > 0;
    return false;
}

void watch_launch(BallTrack *b, int64_t t, const std::vector<RobotView> &robots, const BallConfig &c)
{
    if (b->launch_frames <= 0)
        return;
    b->launch_frames--;
    double speed = std::hypot(b->kf.s(2), b->kf.s(3));
    if (speed <= 0)
        return;
    double dist = std::hypot(b->kf.s(0) - b->pre_x, b->kf.s(1) - b->pre_y), v0, since;
    launch_back(dist, speed, c.slide_decel > 0 ? c.slide_decel : c.roll_decel, &v0, &since);
    b->kf.roll_speed = c.slide_decel > 0 && speed > v0 * 5.0 / 7.0 ? v0 * 5.0 / 7.0 : 0.0;
    if (!b->kick_reported && b->kick_team >= 0 && speed - b->pre_speed >= c.kick_dv &&
        moves_away_from_kicker(b, robots)) {
        b->kicked = b->kick_reported = true;
        b->touch_team = b->kick_team;
        b->touch_id = b->kick_id;
    }
    if (b->kick_reported) {
        b->kick_speed = v0;
        b->kick_utime = t - (int64_t)std::llround(since * 1e6);
    }
}

void watch_hold_and_touch(BallTrack *b, const std::vector<RobotView> &robots, const BallConfig &c)
{
    double bx = b->kf.s(0), by = b->kf.s(1);
    int holder = -1;
    double best = 1e9, lx_best = 0, ly_best = 0;
    for (size_t i = 0; i < robots.size(); i++) {
        const RobotView &r = robots[i];
        double cs = std::cos(r.phi), sn = std::sin(r.phi);
        double lx = cs * (bx - r.x) + sn * (by - r.y), ly = -sn * (bx - r.x) + cs * (by - r.y);
        double rel = std::hypot(b->kf.s(2) - r.vx, b->kf.s(3) - r.vy);
        if (lx < c.robot_radius || lx > c.robot_radius + c.hold_depth || std::fabs(ly) > c.hold_width ||
            rel > c.hold_speed || lx >= best)
            continue;
        holder = (int)i;
        best = lx;
        lx_best = lx;
        ly_best = ly;
    }
    if (holder < 0) {
        b->hold_count = 0;
        b->held = false;
    } else {
        const RobotView &r = robots[holder];
        bool same = r.team == b->hold_team && r.id == b->hold_id;
        b->hold_count = same ? b->hold_count + 1 : 1;
        b->hold_team = r.team;
        b->hold_id = r.id;
        b->hold_lx = lx_best;
        b->hold_ly = ly_best;
        b->held = b->hold_count >= c.hold_frames;
    }
    int toucher = b->held ? holder : nearest_robot(robots, bx, by, c.touch_radius);
    if (toucher >= 0) {
        b->touch_team = robots[toucher].team;
        b->touch_id = robots[toucher].id;
    }
}

/* Unseen while held: the ball goes where the dribbler goes. */
void carry_with_holder(BallTrack *b, int64_t t, const std::vector<RobotView> &robots)
{
    for (const RobotView &r : robots) {
        if (r.team != b->hold_team || r.id != b->hold_id)
            continue;
        double cs = std::cos(r.phi), sn = std::sin(r.phi);
        b->kf.s << r.x + cs * b->hold_lx - sn * b->hold_ly, r.y + sn * b->hold_lx + cs * b->hold_ly, r.vx, r.vy;
        b->kf.t = t;
        return;
    }
    b->held = false; // the holder's track is gone
}

/* A manoeuvre at this frame.  If the previous measurement was already off
 * (more than 2 sigma) in the same direction, the new motion began before it:
 * both lie on the new path and give the velocity; else only this one does. */
void restart(BallTrack *b, const Vec4 &prev, int64_t prev_t, int64_t t, const BallCandidate &z, double ix, double iy,
             const BallConfig &c)
{
    const double onset_chi2 = 4.0;
    double dt0 = (double)(t - b->last_zt) * 1e-6;
    bool onset_before = b->last_zt == prev_t && dt0 > 0 && b->last_chi2 > onset_chi2 &&
                        b->last_ix * ix + b->last_iy * iy > 0;
    if (onset_before)
        ball_kf_restart2(&b->kf, b->last_zx, b->last_zy, dt0, z.x, z.y, z.pos_var, c);
    else
        ball_kf_restart(&b->kf, prev, (double)(t - prev_t) * 1e-6, z.x, z.y, z.pos_var);
}

} // namespace

void ball_track_frame(BallTrack *b, int64_t t, const std::vector<BallCandidate> &in,
                      const std::vector<RobotView> &robots, const Config &c)
{
    const BallConfig &bc = c.ball;
    std::vector<BallCandidate> cands = in;
    if (b->valid && t < b->kf.t) {
        /* An older frame of another camera: carry its candidates forward. */
        double back = (double)(b->kf.t - t) * 1e-6;
        for (BallCandidate &k : cands) {
            k.x += b->kf.s(2) * back;
            k.y += b->kf.s(3) * back;
            k.pos_var += 0.5 * (b->kf.P(2, 2) + b->kf.P(3, 3)) * back * back;
        }
        t = b->kf.t;
    }
    Vec4 prev = b->kf.s;
    int64_t prev_t = b->kf.t;
    if (b->valid)
        ball_kf_predict(&b->kf, t, bc);
    int k = choose_candidate(*b, cands, bc);
    if (k < 0) {
        b->visible = false;
        if (!b->valid)
            return;
        /* Another camera may have seen it in this frame already. */
        if (b->held && t - b->last_seen > (int64_t)std::llround(c.frame_tolerance * 1e6))
            carry_with_holder(b, t, robots);
        if ((double)(t - b->last_seen) * 1e-6 > bc.lost_timeout)
            b->valid = false;
        return;
    }
    const BallCandidate &z = cands[k];
    if (!b->valid) {
        ball_kf_init(&b->kf, z.x, z.y, z.pos_var, t);
        b->valid = true;
    } else {
        double chi2 = ball_kf_chi2(b->kf, z.x, z.y, z.pos_var);
        double ix = z.x - b->kf.s(0), iy = z.y - b->kf.s(1);
        if (chi2 > bc.maneuver_chi2) {
            restart(b, prev, prev_t, t, z, ix, iy, bc);
            start_launch(b, prev, robots, bc);
        } else {
            ball_kf_update(&b->kf, z.x, z.y, z.pos_var);
        }
        b->last_chi2 = chi2;
        b->last_ix = ix;
        b->last_iy = iy;
    }
    b->last_zx = z.x;
    b->last_zy = z.y;
    b->last_zt = t;
    b->z = z.z;
    b->visible = true;
    b->last_seen = t;
    watch_launch(b, t, robots, bc);
    watch_hold_and_touch(b, robots, bc);
    path_add(&b->path, b->kf.s(0), b->kf.s(1), t, c.path_spacing, c.path_points);
}

void ball_track_published(BallTrack *b) { b->kicked = false; }

} // namespace xbt
