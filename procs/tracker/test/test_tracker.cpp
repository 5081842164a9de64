/* Unit tests of tracker_core against scene ground truth: accuracy of the
 * robot filter (position, velocity, orientation), commands as control input,
 * the kick, hidden and removed robots, incomplete jerseys, duplicate ids,
 * several cameras, latency prediction, determinism and the config loader. */
#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <string>
#include <vector>

#include "../log_replay.h"
#include "../tracker_core.h"
#include "../tracker_io.h"
#include "scene.h"
#include "xb/inputs_t.hpp"
extern "C" {
#include "xb_proc.h"
}

/* Last: its macros (fail, ...) clash with the C++ library headers. */
#include <check.h>

namespace {

const double kDeg = M_PI / 180.0;

struct Stat {
    double sum = 0;
    int n = 0;
    void add(double e) { sum += e * e, n++; }
    double rms() const { return n ? std::sqrt(sum / n) : NAN; }
};

struct Run {
    std::vector<xb::objects_t> objs;
    std::vector<std::string> problems;
    xbt::TrackerStats stats;
    Stat raw_pos; // detection error against the truth
};

/* Feeds frames [0, frames) of the scene (and optionally its commands, sent
 * after each frame as a controller would) through a fresh tracker. */
Run run(const scene::Scene &s, const xbt::Config &cfg, int frames, uint64_t seed, bool cmds,
        std::vector<scene::Scene> extra_cameras = {})
{
    Run r;
    xbt::Tracker tr(cfg);
    std::mt19937_64 rng(seed);
    for (int f = 0; f < frames; f++) {
        std::vector<xb::detections_t> ds{scene::detections(s, f, rng)};
        for (const scene::Scene &e : extra_cameras)
            ds.push_back(scene::detections(e, f, rng));
        for (const xb::detections_t &d : ds) {
            for (const xb::robot_detection_t &rd : d.robots) {
                const scene::Plan *p = scene::find_plan(s, rd.team, rd.id);
                if (!p)
                    continue;
                scene::Truth t = scene::robot_truth(*p, scene::frame_time(s, f));
                r.raw_pos.add(std::hypot(rd.x - t.x, rd.y - t.y));
            }
            if (tr.pending_before(d)) {
                r.objs.emplace_back();
                tr.objects(d.utime, &r.objs.back());
            }
            tr.add_detections(d, &r.problems);
            if (tr.frame_complete()) {
                r.objs.emplace_back();
                tr.objects(d.utime, &r.objs.back());
            }
        }
        if (cmds)
            for (int team = 0; team < 2; team++) {
                std::string why;
                ck_assert(tr.add_commands(scene::commands(s, team, f), &why));
            }
    }
    r.stats = tr.stats();
    return r;
}

const xb::robot_state_t *find(const xb::objects_t &o, int team, int id)
{
    for (const xb::robot_state_t &r : o.robots)
        if (r.team == team && r.id == id)
            return &r;
    return nullptr;
}

/* The truth at the time a published state refers to. */
scene::Truth truth_at(const scene::Scene &s, const scene::Plan &p, const xb::objects_t &o)
{
    return scene::robot_truth(p, scene::time_of(s, o.predict_utime));
}

struct Accuracy {
    Stat pos, vel, phi;
};

/* Errors of every tracked robot against the truth at the prediction time,
 * from frame `from` on. */
Accuracy accuracy(const scene::Scene &s, const Run &r, size_t from)
{
    Accuracy a;
    for (size_t k = from; k < r.objs.size(); k++) {
        const xb::objects_t &o = r.objs[k];
        for (const scene::Plan &p : s.robots) {
            const xb::robot_state_t *e = find(o, p.team, p.id);
            ck_assert_msg(e != nullptr, "robot %d/%d missing in frame %zu", p.team, p.id, k);
            scene::Truth tr = truth_at(s, p, o);
            a.pos.add(std::hypot(e->x - tr.x, e->y - tr.y));
            a.vel.add(std::hypot(e->vx - tr.vx, e->vy - tr.vy));
            a.phi.add(std::remainder(e->phi - tr.phi, 2 * M_PI));
        }
    }
    return a;
}

/* YELLOW 6 standing at (-1, 0.2) facing phi, the ball at its front, kicked at kick_t. */
scene::Scene kick_scene(double phi, double kick_t)
{
    scene::Scene s;
    s.robots = {{0, 6, scene::LINE, -1.0, 0.2, 0.0, 0.0, 0.0, phi}};
    s.ball = true;
    s.kicker_team = 0;
    s.kicker_id = 6;
    s.kick_t = kick_t;
    return s;
}

/* Relative error of the published ball speed. */
double speed_error(const scene::Scene &s, const xb::objects_t &o)
{
    double truth[4];
    scene::ball_truth(s, scene::time_of(s, o.predict_utime), truth);
    return std::hypot(o.ball.vx, o.ball.vy) / std::hypot(truth[2], truth[3]) - 1.0;
}

scene::Scene lines_scene()
{
    scene::Scene s;
    s.robots = {
        {0, 1, scene::LINE, -2.0, -1.0, 0.3, 1.0, 0.0, 0.3},
        {0, 7, scene::LINE, 1.5, 1.0, M_PI, 0.5, 0.0, -2.0},
        {1, 3, scene::LINE, 0.0, -1.5, M_PI / 2, 1.5, 0.0, 3.0},
        /* Spinning at 2 rad/s while driving: the angle wraps every 3 s. */
        {1, 12, scene::LINE, -1.0, 1.5, -0.5, 0.8, 2.0, 3.1},
    };
    return s;
}

scene::Scene curves_scene()
{
    scene::Scene s;
    s.robots = {
        {0, 2, scene::CIRCLE, 0.0, 0.0, 0.0, 1.0, 0.6, 0.0},
        {0, 4, scene::CIRCLE, 1.0, -0.5, 1.0, 0.5, 0.4, 0.0},
        {1, 5, scene::ACCEL, -2.5, 0.0, 0.1, 2.0, 3.0, 0.0},
        {1, 9, scene::ACCEL, 2.5, 1.0, M_PI, 1.5, 2.0, 0.0},
    };
    return s;
}

} // namespace

START_TEST(test_constant_velocity_accuracy)
{
    scene::Scene s = lines_scene();
    Run r = run(s, xbt::tracker_config_defaults(), 300, 1, false);
    ck_assert_int_eq(r.objs.size(), 300);
    Accuracy a = accuracy(s, r, 25);
    printf("constant velocity: raw %.2f mm, position RMSE %.2f mm, velocity %.4f m/s, angle %.3f deg\n",
           r.raw_pos.rms() * 1e3, a.pos.rms() * 1e3, a.vel.rms(), a.phi.rms() / kDeg);
    ck_assert_double_lt(a.pos.rms(), 0.5 * r.raw_pos.rms());
    ck_assert_double_lt(a.vel.rms(), 0.05);
    ck_assert_double_lt(a.phi.rms(), 0.5 * kDeg);
    ck_assert_int_eq(r.stats.created, 4);
    ck_assert_int_eq(r.problems.size(), 0);
}
END_TEST

START_TEST(test_commands_on_curves)
{
    scene::Scene s = curves_scene();
    xbt::Config cfg = xbt::tracker_config_defaults();
    Run with = run(s, cfg, 300, 2, true);
    Run without = run(s, cfg, 300, 2, false);
    Accuracy a = accuracy(s, with, 25), b = accuracy(s, without, 25);
    printf("circles + acceleration: raw %.2f mm; with commands %.2f mm %.4f m/s %.3f deg; "
           "without %.2f mm %.4f m/s %.3f deg\n",
           with.raw_pos.rms() * 1e3, a.pos.rms() * 1e3, a.vel.rms(), a.phi.rms() / kDeg, b.pos.rms() * 1e3,
           b.vel.rms(), b.phi.rms() / kDeg);
    ck_assert_double_lt(a.pos.rms(), 0.5 * with.raw_pos.rms());
    ck_assert_double_lt(a.phi.rms(), 0.5 * kDeg);
    ck_assert_double_lt(a.pos.rms(), b.pos.rms());
    ck_assert_double_lt(a.vel.rms(), b.vel.rms());
}
END_TEST

/* A robot stands still with the ball at its front; the ball leaves at
 * 1.8 m/s along the robot's heading, at 100 instants spread over a frame
 * interval.  Ball detection noise 1 mm: with three frames the speed is a
 * slope through three points, sigma_v = 1 mm / 28 ms = 2 %, so a few of the
 * 100 kicks are off by more than 5 % in the 3rd frame; from the 5th frame on
 * every one must be within 5 %. */
START_TEST(test_kick)
{
    Stat third;
    int within3 = 0, n = 100;
    for (int k = 0; k < n; k++) {
        /* Kicked at frame 50 plus 0..19.8 ms, with a robot driving by. */
        scene::Scene s = kick_scene(-3.0 + 0.06 * k, 1.0 + 0.0002 * k);
        s.robots.push_back({1, 2, scene::LINE, 1.0, -1.0, 1.0, 0.5, 0.0, 0.0});
        Run r = run(s, xbt::tracker_config_defaults(), 100, 100 + k, false);
        int first = -1, kicks = 0;
        for (size_t f = 0; f < r.objs.size(); f++) {
            if (first < 0 && scene::time_of(s, r.objs[f].frame_utime) > s.kick_t)
                first = (int)f; // the first frame captured after the kick
            kicks += r.objs[f].ball.kicked;
        }
        ck_assert_int_eq(kicks, 1);
        ck_assert_int_eq(r.stats.kicks, 1);
        for (int f = first + 2; f < first + 40; f++) {
            const xb::ball_state_t &b = r.objs[f].ball;
            double err = speed_error(s, r.objs[f]);
            if (f == first + 2) {
                third.add(err);
                within3 += std::fabs(err) < 0.05;
                continue;
            }
            ck_assert_msg(f < first + 4 || std::fabs(err) < 0.05, "kick %d frame %d: error %.3f", k, f - first + 1, err);
            ck_assert(b.moving && !b.held);
        }
        bool reported = false;
        for (int f = first; f < first + 3; f++) {
            const xb::ball_state_t &b = r.objs[f].ball;
            if (!b.kicked)
                continue;
            reported = true;
            ck_assert_int_eq(b.last_touch_team, 0);
            ck_assert_int_eq(b.last_touch_id, 6);
        }
        ck_assert_msg(reported, "kick %d not reported within 3 frames", k);
        /* Refined over the next frames: speed and instant of the kick. */
        const xb::ball_state_t &b = r.objs[first + 5].ball;
        ck_assert_double_lt(std::fabs(b.kick_speed - s.kick_speed), 0.05 * s.kick_speed);
        ck_assert_double_lt(std::fabs(scene::time_of(s, b.kick_utime) - s.kick_t), 0.003);
        /* Before the kick the ball lay at the dribbler. */
        ck_assert(r.objs[first - 2].ball.held);
        ck_assert(!r.objs[first - 2].ball.moving);
    }
    printf("kick 1.8 m/s, 100 kicks: speed error in the 3rd frame RMS %.1f %%, within 5 %% in %d\n",
           third.rms() * 100, within3);
    ck_assert_double_lt(third.rms(), 0.03);
    ck_assert_int_ge(within3, 90);
}
END_TEST

/* The same kick seen by a tracker that models no sliding: its speed lags the
 * sliding ball, the modelled slide does not. */
START_TEST(test_slide_model)
{
    scene::Scene s = kick_scene(0.5, 1.005);
    xbt::Config cfg = xbt::tracker_config_defaults();
    Stat with, without;
    for (int seed = 0; seed < 20; seed++) {
        Run a = run(s, cfg, 58, 200 + seed, false);
        xbt::Config flat = cfg;
        flat.ball.slide_decel = 0;
        Run b = run(s, flat, 58, 200 + seed, false);
        with.add(speed_error(s, a.objs[57]));
        without.add(speed_error(s, b.objs[57]));
    }
    printf("7 frames after the kick: speed error RMS %.1f %% with the slide model, %.1f %% without\n",
           with.rms() * 100, without.rms() * 100);
    ck_assert_double_lt(with.rms(), 0.02);
    ck_assert_double_gt(without.rms(), 0.05);
}
END_TEST

/* A robot drives at 0.5 m/s with the ball at its dribbler; the ball is
 * unseen for 10 frames (under the robot's shadow) and is carried along. */
START_TEST(test_dribble)
{
    scene::Scene s;
    s.robots = {{1, 9, scene::LINE, -1.5, 0.0, 0.3, 0.5, 0.0, 0.3}};
    s.ball = true;
    s.kicker_team = 1;
    s.kicker_id = 9;
    s.ball_hidden_from = 60;
    s.ball_hidden_to = 70;
    Run r = run(s, xbt::tracker_config_defaults(), 100, 21, false);
    for (int f = 20; f < 100; f++) {
        const xb::ball_state_t &b = r.objs[f].ball;
        ck_assert_msg(b.held, "frame %d: not held", f);
        ck_assert_int_eq(b.last_touch_team, 1);
        ck_assert_int_eq(b.last_touch_id, 9);
        ck_assert_int_eq(b.visible, f < 60 || f >= 70);
        double truth[4];
        scene::ball_truth(s, scene::time_of(s, r.objs[f].predict_utime), truth);
        ck_assert_msg(std::hypot(b.x - truth[0], b.y - truth[1]) < 0.01, "frame %d: %.1f mm off", f,
                      std::hypot(b.x - truth[0], b.y - truth[1]) * 1e3);
        ck_assert(!b.kicked);
    }
}
END_TEST

/* A robot driving past a ball at 0.3 m is no kicker, and the ball is no kick. */
START_TEST(test_no_kick_without_robot)
{
    scene::Scene s = kick_scene(0.0, 1e9); // never kicked
    s.robots.push_back({1, 4, scene::LINE, -2.0, 0.5, 0.0, 1.0, 0.0, 0.0});
    Run r = run(s, xbt::tracker_config_defaults(), 150, 3, false);
    ck_assert_int_eq(r.stats.kicks, 0);
    for (const xb::objects_t &o : r.objs)
        ck_assert_msg(!o.ball.kicked && !o.ball.moving, "frame %lld: kicked %d, speed %.3f", (long long)o.seq,
                      o.ball.kicked, std::hypot(o.ball.vx, o.ball.vy));
    ck_assert_int_eq(r.objs.back().ball.last_touch_id, 6);
}
END_TEST

START_TEST(test_hidden_robot_keeps_track)
{
    scene::Scene s = lines_scene();
    s.hidden = {{1, 3, 100, 110}};
    Run r = run(s, xbt::tracker_config_defaults(), 160, 4, false);
    for (int f = 100; f < 110; f++) {
        const xb::robot_state_t *e = find(r.objs[f], 1, 3);
        ck_assert_msg(e != nullptr, "track lost in hidden frame %d", f);
        ck_assert_int_eq(e->track_state, f == 100 ? xb::robot_state_t::TRACK_CONFIRMED : xb::robot_state_t::TRACK_COASTING);
        ck_assert_int_eq(e->last_seen_utime, scene::frame_utime(s, 99));
    }
    const xb::robot_state_t *back = find(r.objs[110], 1, 3);
    ck_assert(back != nullptr);
    ck_assert_int_eq(back->track_state, xb::robot_state_t::TRACK_CONFIRMED);
    ck_assert_double_gt(back->age, 2.1); // the same track, not a new one
    scene::Truth t = truth_at(s, s.robots[2], r.objs[109]);
    const xb::robot_state_t *pred = find(r.objs[109], 1, 3);
    printf("hidden 10 frames: prediction error %.1f mm at the end\n", std::hypot(pred->x - t.x, pred->y - t.y) * 1e3);
    ck_assert_double_lt(std::hypot(pred->x - t.x, pred->y - t.y), 0.02);
    ck_assert_int_eq(r.stats.created, 4);
    ck_assert_int_eq(r.stats.dropped, 0);
}
END_TEST

START_TEST(test_removed_robot_dropped)
{
    scene::Scene s = lines_scene();
    s.removed_team = 0;
    s.removed_id = 7;
    s.removed_from = 60;
    xbt::Config cfg = xbt::tracker_config_defaults();
    cfg.robot.drop_timeout = 1.0; /* the default (5 s) outlasts the scene */
    Run r = run(s, cfg, 160, 5, false);
    int last = -1;
    const int invisible_from = 59 + (int)std::ceil(cfg.robot.coast_limit * s.fps + 1e-9);
    const xb::robot_state_t *held = nullptr;
    for (size_t f = 0; f < r.objs.size(); f++) {
        const xb::robot_state_t *st = find(r.objs[f], 0, 7);
        if (!st)
            continue;
        last = (int)f;
        /* Past coast_limit: INVISIBLE, held where the extrapolation stopped, not moving. */
        if ((int)f > invisible_from) {
            ck_assert_int_eq(st->track_state, xb::robot_state_t::TRACK_INVISIBLE);
            ck_assert_double_eq(st->vx, 0.0);
            ck_assert_double_eq(st->vy, 0.0);
            if (held) {
                ck_assert_double_eq(st->x, held->x);
                ck_assert_double_eq(st->y, held->y);
                ck_assert_double_gt(st->pos_sigma, held->pos_sigma); /* where it may be grows */
            }
            held = st;
        } else if (((int)f - 59) / s.fps > cfg.robot.coast_after && (int)f < invisible_from) {
            ck_assert_int_eq(st->track_state, xb::robot_state_t::TRACK_COASTING);
        }
    }
    ck_assert_ptr_nonnull(held);
    /* Last seen in frame 59; gone once more than drop_timeout has passed. */
    int expect = 59 + (int)std::lround(cfg.robot.drop_timeout * s.fps);
    ck_assert_int_eq(last, expect);
    ck_assert_int_eq(r.stats.dropped, 1);
    ck_assert_uint_eq(r.objs.back().robots.size(), 3);
}
END_TEST

/* Two ID markers lost for 10 frames: the id reads wrong and the angle is
 * off by 2 rad; the track keeps id and orientation. */
START_TEST(test_incomplete_jersey)
{
    scene::Scene s = lines_scene();
    s.incomplete = {{1, 12, 80, 90}};
    Run r = run(s, xbt::tracker_config_defaults(), 120, 6, false);
    for (int f = 80; f < 90; f++) {
        const xb::robot_state_t *e = find(r.objs[f], 1, 12);
        ck_assert(e != nullptr);
        ck_assert_int_eq(e->track_state, xb::robot_state_t::TRACK_CONFIRMED);
        scene::Truth t = truth_at(s, s.robots[3], r.objs[f]);
        ck_assert_double_lt(std::fabs(std::remainder(e->phi - t.phi, 2 * M_PI)), 2 * kDeg);
        ck_assert_double_lt(std::hypot(e->x - t.x, e->y - t.y), 0.01);
        ck_assert(find(r.objs[f], 1, 12 & 3) == nullptr); // no track for the misread id
    }
    ck_assert_int_eq(r.stats.created, 4);
    ck_assert_int_eq(r.stats.reassigned, 10);
}
END_TEST

/* A second detection claims the id of a tracked robot 1 m away. */
START_TEST(test_duplicate_id)
{
    scene::Scene s = lines_scene();
    xbt::Tracker tr(xbt::tracker_config_defaults());
    std::mt19937_64 rng(7);
    std::vector<std::string> problems;
    xb::objects_t o;
    for (int f = 0; f < 60; f++) {
        xb::detections_t d = scene::detections(s, f, rng);
        if (f >= 40) {
            xb::robot_detection_t fake = d.robots[0];
            fake.x += 1.0;
            /* Either order: the one that fits the track must win. */
            d.robots.insert(f % 2 ? d.robots.begin() : d.robots.end(), fake);
            d.num_robots++;
        }
        tr.add_detections(d, &problems);
        tr.objects(d.utime, &o);
    }
    ck_assert_int_eq(tr.stats().duplicate_ids, 20);
    ck_assert_uint_eq(problems.size(), 20);
    ck_assert_msg(problems[0].find("duplicate YELLOW 1") != std::string::npos, "%s", problems[0].c_str());
    scene::Truth t = truth_at(s, s.robots[0], o);
    const xb::robot_state_t *e = find(o, 0, 1);
    ck_assert_double_lt(std::hypot(e->x - t.x, e->y - t.y), 0.01);
    ck_assert_uint_eq(o.robots.size(), 4);
}
END_TEST

/* Two cameras see the same robots, with independent noise: the merged
 * estimate is better than one camera's, and OBJECTS comes once per frame. */
START_TEST(test_two_cameras)
{
    scene::Scene a = lines_scene(), b = lines_scene();
    b.camera_id = 1;
    b.vision_latency = 0.006;
    xbt::Config cfg = xbt::tracker_config_defaults();
    Run one = run(a, cfg, 300, 8, false);
    cfg.cameras = 2;
    Run two = run(a, cfg, 300, 8, false, {b});
    ck_assert_uint_eq(two.objs.size(), 300);
    double e1 = accuracy(a, one, 25).pos.rms(), e2 = accuracy(a, two, 25).pos.rms();
    printf("one camera %.2f mm, two cameras %.2f mm\n", e1 * 1e3, e2 * 1e3);
    ck_assert_double_lt(e2, 0.85 * e1);
    ck_assert_int_eq(two.objs[10].frame_utime, scene::frame_utime(a, 10));
    /* The second camera's message completes the frame: 6 ms after capture. */
    ck_assert_double_eq_tol(two.objs[10].latency, 0.006, 1e-9);
}
END_TEST

/* A second camera whose frames are 8 ms older than the first one's and
 * arrive after them: its measurements are carried forward to the filter
 * time and still improve the estimate. */
START_TEST(test_lagging_camera)
{
    scene::Scene a = lines_scene(), b = lines_scene();
    b.camera_id = 1;
    b.t0 = a.t0 - 8000;
    b.vision_latency = 0.016;
    xbt::Config cfg = xbt::tracker_config_defaults();
    Run one = run(a, cfg, 300, 16, false);
    cfg.cameras = 2;
    cfg.frame_tolerance = 0.010;
    Run two = run(a, cfg, 300, 16, false, {b});
    ck_assert_uint_eq(two.objs.size(), 300);
    ck_assert_int_eq(two.objs[10].frame_utime, scene::frame_utime(a, 10));
    double e1 = accuracy(a, one, 25).pos.rms(), e2 = accuracy(a, two, 25).pos.rms();
    printf("one camera %.2f mm, with a camera 8 ms behind %.2f mm\n", e1 * 1e3, e2 * 1e3);
    ck_assert_double_lt(e2, 0.9 * e1);
    ck_assert_int_eq(two.stats.late_frames, 0);
}
END_TEST

/* A camera whose message for a frame is lost: that frame is published when
 * the next frame begins. */
START_TEST(test_missing_camera_message)
{
    scene::Scene a = lines_scene(), b = lines_scene();
    b.camera_id = 1;
    xbt::Config cfg = xbt::tracker_config_defaults();
    cfg.cameras = 2;
    xbt::Tracker tr(cfg);
    std::mt19937_64 rng(9);
    std::vector<std::string> problems;
    int published = 0;
    xb::objects_t o;
    for (int f = 0; f < 20; f++) {
        std::vector<xb::detections_t> ds{scene::detections(a, f, rng)};
        if (f != 10)
            ds.push_back(scene::detections(b, f, rng));
        for (const xb::detections_t &d : ds) {
            if (tr.pending_before(d)) {
                tr.objects(d.utime, &o);
                published++;
                ck_assert_int_eq(o.frame_utime, scene::frame_utime(a, 10));
            }
            tr.add_detections(d, &problems);
            if (tr.frame_complete()) {
                tr.objects(d.utime, &o);
                published++;
            }
        }
    }
    ck_assert_int_eq(published, 20);
}
END_TEST

/* The published state is predicted to utime + actuation latency. */
START_TEST(test_latency_prediction)
{
    scene::Scene s = lines_scene();
    s.vision_latency = 0.030;
    xbt::Config cfg = xbt::tracker_config_defaults();
    cfg.actuation_latency = 0.070;
    Run r = run(s, cfg, 200, 11, false);
    const xb::objects_t &o = r.objs[150];
    ck_assert_int_eq(o.predict_utime - o.frame_utime, 100000);
    ck_assert_double_eq_tol(o.latency, 0.030, 1e-9);
    Accuracy a = accuracy(s, r, 25);
    printf("predicted 100 ms ahead: position RMSE %.2f mm\n", a.pos.rms() * 1e3);
    /* 100 ms at up to 1.5 m/s is 150 mm of motion. */
    ck_assert_double_lt(a.pos.rms(), 0.006);
}
END_TEST

static std::vector<uint8_t> encode_all(const Run &r)
{
    std::vector<uint8_t> bytes;
    for (const xb::objects_t &o : r.objs) {
        std::vector<uint8_t> buf(o.getEncodedSize());
        ck_assert_int_eq(o.encode(buf.data(), 0, (int)buf.size()), (int)buf.size());
        bytes.insert(bytes.end(), buf.begin(), buf.end());
    }
    return bytes;
}

START_TEST(test_determinism)
{
    scene::Scene s = curves_scene();
    s.robots.push_back({0, 6, scene::LINE, -1.0, 0.2, 0.0, 0.0, 0.0, 0.4});
    s.ball = true;
    s.kicker_id = 6;
    s.kick_t = 1.5;
    s.hidden = {{0, 2, 30, 40}};
    xbt::Config cfg = xbt::tracker_config_defaults();
    cfg.actuation_latency = 0.03;
    std::vector<uint8_t> a = encode_all(run(s, cfg, 200, 12, true));
    std::vector<uint8_t> b = encode_all(run(s, cfg, 200, 12, true));
    std::vector<uint8_t> c = encode_all(run(s, cfg, 200, 13, true));
    ck_assert_uint_gt(a.size(), 200 * 100);
    ck_assert(a == b);
    ck_assert(a != c); // other noise, other output: the comparison can fail
}
END_TEST

START_TEST(test_bad_input)
{
    scene::Scene s = lines_scene();
    xbt::Tracker tr(xbt::tracker_config_defaults());
    std::mt19937_64 rng(14);
    std::vector<std::string> problems;
    xb::detections_t d = scene::detections(s, 0, rng);
    d.robots[0].team = 5;
    d.robots[1].x = NAN;
    d.balls.push_back(xb::ball_detection_t());
    d.balls.back().y = INFINITY;
    d.num_balls = 1;
    tr.add_detections(d, &problems);
    ck_assert_int_eq(tr.stats().bad_detections, 3);
    ck_assert_uint_eq(problems.size(), 3);
    ck_assert_msg(problems[0].find("team 5") != std::string::npos, "%s", problems[0].c_str());
    xb::objects_t o;
    tr.objects(d.utime, &o);
    ck_assert_uint_eq(o.robots.size(), 2); // the good entries still count
    xb::detections_t old = scene::detections(s, 1, rng);
    old.frame_utime -= 1000000;
    tr.add_detections(old, &problems);
    ck_assert_int_eq(tr.stats().late_frames, 1);
    xb::robot_cmd_t cmd = scene::commands(s, 0, 1);
    cmd.commands[0].id = 40;
    std::string why;
    ck_assert(!tr.add_commands(cmd, &why));
    ck_assert_msg(why.find("id 40") != std::string::npos, "%s", why.c_str());
    xb::detections_t absurd = scene::detections(s, 2, rng);
    absurd.utime = INT64_MIN;
    tr.add_detections(absurd, &problems);
    ck_assert_int_eq(tr.stats().bad_detections, 4);

    /* A malformed count never reaches the generated decoder's allocation. */
    xb::detections_t d2 = scene::detections(s, 3, rng);
    std::vector<uint8_t> buf(d2.getEncodedSize());
    d2.encode(buf.data(), 0, (int)buf.size());
    xb::detections_t back;
    ck_assert(xbt::decode_input(buf.data(), (int)buf.size(), &back, &why));
    ck_assert_int_eq(back.num_robots, 4);
    for (int32_t bad : {-1, 0x7fffffff, 5}) {
        std::vector<uint8_t> b2 = buf;
        for (int k = 0; k < 4; k++)
            b2[34 + k] = (uint8_t)((uint32_t)bad >> (24 - 8 * k));
        ck_assert_msg(!xbt::decode_input(b2.data(), (int)b2.size(), &back, &why), "count %d", bad);
    }
    ck_assert(!xbt::decode_input(buf.data(), 20, &back, &why));
}
END_TEST

START_TEST(test_paths)
{
    scene::Scene s = lines_scene();
    xbt::Config cfg = xbt::tracker_config_defaults();
    cfg.path_points = 50;
    xbt::Tracker tr(cfg);
    std::mt19937_64 rng(15);
    std::vector<std::string> problems;
    xb::objects_t o;
    xb::paths_t p;
    int due = 0;
    for (int f = 0; f < 200; f++) {
        xb::detections_t d = scene::detections(s, f, rng);
        tr.add_detections(d, &problems);
        tr.objects(d.utime, &o);
        if (tr.paths_due()) {
            tr.paths(d.utime, &p);
            due++;
        }
    }
    ck_assert_int_eq(due, 200 / cfg.paths_every);
    ck_assert_int_eq(p.num_paths, 4);
    /* Robot 1/3 drove 1.5 m/s * 4 s = 6 m: the buffer is full (2.5 m). */
    for (const xb::path_t &path : p.paths) {
        if (path.id != 3)
            continue;
        ck_assert_int_eq(path.num_points, cfg.path_points);
        for (int i = 1; i < path.num_points; i++) {
            double step = std::hypot(path.x[i] - path.x[i - 1], path.y[i] - path.y[i - 1]);
            ck_assert_double_ge(step, cfg.path_spacing);
            ck_assert_double_lt(step, cfg.path_spacing + 0.035);
            ck_assert_int_gt(path.t[i], path.t[i - 1]);
        }
    }
}
END_TEST

static std::vector<char> read_all(const std::string &path)
{
    std::vector<char> out;
    FILE *f = fopen(path.c_str(), "rb");
    ck_assert_msg(f != nullptr, "%s", path.c_str());
    char buf[65536];
    for (size_t n; (n = fread(buf, 1, sizeof buf, f)) > 0;)
        out.insert(out.end(), buf, buf + n);
    fclose(f);
    return out;
}

/* tracker --replay: a log of 8 robots + ball with commands, run offline
 * twice, gives byte-identical output files with one OBJECTS per frame. */
START_TEST(test_log_replay)
{
    char dir[] = "/tmp/tracker-replay-XXXXXX";
    ck_assert(mkdtemp(dir) != nullptr);
    std::string in = std::string(dir) + "/in.lcm", out1 = std::string(dir) + "/o1.lcm",
                out2 = std::string(dir) + "/o2.lcm";
    lcm_eventlog_t *log = lcm_eventlog_create(in.c_str(), "w");
    ck_assert(log != nullptr);
    scene::Scene s = scene::crowd(8);
    std::mt19937_64 rng(17);
    int64_t n = 0;
    for (int f = 0; f < 100; f++) {
        ck_assert(xbt::log_write(log, &n, "DETECTIONS", scene::detections(s, f, rng)));
        ck_assert(xbt::log_write(log, &n, "COMMANDS_BLUE", scene::commands(s, 1, f)));
    }
    lcm_eventlog_destroy(log);
    xbt::Config cfg = xbt::tracker_config_defaults();
    xbt::ReplayCounts c1, c2;
    std::string err;
    ck_assert_int_eq(xbt::replay_log(in.c_str(), out1.c_str(), cfg, &c1, &err), 0);
    ck_assert_int_eq(xbt::replay_log(in.c_str(), out2.c_str(), cfg, &c2, &err), 0);
    ck_assert_int_eq(c1.detections, 100);
    ck_assert_int_eq(c1.commands, 100);
    ck_assert_int_eq(c1.objects, 100);
    ck_assert_int_eq(c1.paths, 20);
    ck_assert_int_eq(c1.bad, 0);
    std::vector<char> a = read_all(out1), b = read_all(out2);
    ck_assert_uint_gt(a.size(), 100 * 500);
    ck_assert(a == b);
    ck_assert_int_eq(xbt::replay_log("/nonexistent.lcm", out1.c_str(), cfg, &c1, &err), -1);
    ck_assert_msg(err.find("/nonexistent.lcm") != std::string::npos, "%s", err.c_str());
    for (const std::string &p : {in, out1, out2})
        unlink(p.c_str());
    rmdir(dir);
}
END_TEST

template <typename T>
static std::vector<uint8_t> encoded(const T &m)
{
    std::vector<uint8_t> b(m.getEncodedSize());
    m.encode(b.data(), 0, (int)b.size());
    return b;
}

/* Exact replay (docs/DEVELOPING.md "Replay"): the live tracker lost frame
 * 40's DETECTIONS, got frame 60's COMMANDS after frame 61's DETECTIONS, and
 * was restarted at frame 80 (a second pid); the logger saw everything in
 * order.  From the INPUTS records the replay reproduces the live OBJECTS
 * byte for byte; in log order it cannot. */
START_TEST(test_log_replay_follows_inputs)
{
    char dir[] = "/tmp/tracker-inputs-XXXXXX";
    ck_assert(mkdtemp(dir) != nullptr);
    std::string in = std::string(dir) + "/in.lcm", out = std::string(dir) + "/out.lcm",
                plain = std::string(dir) + "/plain.lcm";
    scene::Scene s = scene::crowd(6);
    std::mt19937_64 rng(5);
    std::vector<xb::detections_t> det;
    std::vector<xb::robot_cmd_t> cmd;
    for (int f = 0; f < 100; f++) {
        det.push_back(scene::detections(s, f, rng));
        cmd.push_back(scene::commands(s, 1, f));
    }
    /* what the live trackers consumed: (is_detection, frame) per instance */
    std::vector<std::vector<std::pair<bool, int>>> consumed(2);
    for (int f = 0; f < 100; f++) {
        auto &c = consumed[f >= 80];
        if (f != 40 && f != 61)
            c.push_back({true, f});
        if (f == 61) { /* frame 60's commands late, after frame 61's detections */
            c.push_back({true, 61});
            c.push_back({false, 60});
        }
        if (f != 60)
            c.push_back({false, f});
    }
    /* the live output, and the log: every message in order, INPUTS per frame */
    std::vector<std::vector<uint8_t>> live;
    lcm_eventlog_t *log = lcm_eventlog_create(in.c_str(), "w");
    ck_assert(log != nullptr);
    int64_t n = 0;
    for (int f = 0; f < 100; f++) {
        ck_assert(xbt::log_write(log, &n, "DETECTIONS", det[f]));
        ck_assert(xbt::log_write(log, &n, "COMMANDS_BLUE", cmd[f]));
    }
    for (int k = 0; k < 2; k++) {
        xbt::Tracker tr(xbt::tracker_config_defaults());
        xb::inputs_t rec{};
        rec.source = "tracker";
        rec.pid = 100 + k;
        for (auto [is_det, f] : consumed[k]) {
            std::vector<uint8_t> b = is_det ? encoded(det[f]) : encoded(cmd[f]);
            rec.channel.push_back(is_det ? "DETECTIONS" : "COMMANDS_BLUE");
            rec.hash.push_back(xb_input_hash(b.data(), (int)b.size()));
            if (!is_det) {
                std::string why;
                ck_assert(tr.add_commands(cmd[f], &why));
                continue;
            }
            std::vector<std::string> problems;
            xbt::tracker_feed(&tr, det[f], det[f].utime, &problems, [&](const char *ch, const auto &m) {
                if (strcmp(ch, "OBJECTS") == 0)
                    live.push_back(encoded(m));
            });
            rec.num_inputs = (int32_t)rec.hash.size();
            rec.utime = det[f].utime;
            ck_assert(xbt::log_write(log, &n, "INPUTS", rec));
            rec.seq++;
            rec.channel.clear();
            rec.hash.clear();
        }
    }
    lcm_eventlog_destroy(log);
    xbt::Config cfg = xbt::tracker_config_defaults();
    xbt::ReplayCounts c;
    std::string err;
    ck_assert_int_eq(xbt::replay_log(in.c_str(), out.c_str(), cfg, &c, &err), 0);
    ck_assert_int_eq(c.instances, 2);
    ck_assert_int_eq(c.missing, 0);
    ck_assert_int_eq(c.inputs_lost, 0);
    ck_assert_int_eq(c.detections, 99);
    std::vector<std::vector<uint8_t>> replayed, in_order;
    for (auto [path, dst] : {std::make_pair(out, &replayed), std::make_pair(plain, &in_order)}) {
        if (dst == &in_order) {
            xbt::ReplayOptions o;
            o.use_inputs = false;
            ck_assert_int_eq(xbt::replay_log(in.c_str(), plain.c_str(), cfg, &c, &err, o), 0);
        }
        lcm_eventlog_t *r = lcm_eventlog_create(path.c_str(), "r");
        for (lcm_eventlog_event_t *ev; (ev = lcm_eventlog_read_next_event(r));) {
            if (strcmp(ev->channel, "OBJECTS") == 0)
                dst->emplace_back((uint8_t *)ev->data, (uint8_t *)ev->data + ev->datalen);
            lcm_eventlog_free_event(ev);
        }
        lcm_eventlog_destroy(r);
    }
    ck_assert_uint_eq(live.size(), 99);
    ck_assert(replayed == live);
    ck_assert_uint_eq(in_order.size(), 100);
    ck_assert(in_order != live);
    for (const std::string &p : {in, out, plain})
        unlink(p.c_str());
    rmdir(dir);
}
END_TEST

static std::string write_file(const char *text)
{
    char path[] = "/tmp/tracker-cfg-XXXXXX";
    int fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    FILE *f = fdopen(fd, "w");
    fputs(text, f);
    fclose(f);
    return path;
}

START_TEST(test_config)
{
    xbt::Config c = xbt::tracker_config_defaults();
    std::string err;
    std::string good = write_file("actuation_latency = 0.05;\ncameras = 2;\nrobot: { pos_sigma = 0.003; };\n"
                                  "ball: { roll_decel = 0.5; };\n");
    ck_assert_int_eq(xbt::tracker_config_load(good.c_str(), &c, &err), 0);
    ck_assert_double_eq(c.actuation_latency, 0.05);
    ck_assert_int_eq(c.cameras, 2);
    ck_assert_double_eq(c.robot.pos_sigma, 0.003);
    ck_assert_double_eq(c.ball.roll_decel, 0.5);
    ck_assert_double_eq(c.robot.phi_sigma, xbt::tracker_config_defaults().robot.phi_sigma);
    std::string typo = write_file("robot: { pos_sigmaa = 0.003; };\n");
    ck_assert_int_eq(xbt::tracker_config_load(typo.c_str(), &c, &err), -1);
    ck_assert_msg(err.find("unknown setting 'robot.pos_sigmaa'") != std::string::npos, "%s", err.c_str());
    std::string wrong = write_file("cameras = 1.5;\n");
    ck_assert_int_eq(xbt::tracker_config_load(wrong.c_str(), &c, &err), -1);
    ck_assert_msg(err.find("integer") != std::string::npos, "%s", err.c_str());
    ck_assert_int_eq(xbt::tracker_config_load("/nonexistent/tracker.cfg", &c, &err), -1);
    ck_assert_msg(err.find("/nonexistent/tracker.cfg") != std::string::npos, "%s", err.c_str());
    unlink(good.c_str());
    unlink(typo.c_str());
    unlink(wrong.c_str());
}
END_TEST

/* A capture clock 11 ms ahead of ours (the simulator after a stall): the
 * DETECTIONS arrive "before" they were taken.  The latency is reported as
 * 0, never negative, and no state is predicted back behind its frame. */
START_TEST(test_clock_ahead_no_negative_latency)
{
    xbt::Tracker tr(xbt::tracker_config_defaults());
    std::vector<std::string> problems;
    xb::objects_t o;
    const int64_t t0 = 1700000000000000;
    for (int f = 0; f < 60; f++) {
        xb::detections_t d{};
        d.frame_utime = t0 + f * 20000;
        d.utime = d.frame_utime - 11000;
        xb::robot_detection_t r{};
        r.team = 0;
        r.id = 2;
        r.x = 1.0 * f * 0.02; /* 1 m/s along x */
        r.confidence = 1;
        r.markers_seen = 0x1F;
        d.robots.push_back(r);
        d.num_robots = 1;
        tr.add_detections(d, &problems);
        ck_assert(tr.frame_complete());
        tr.objects(d.utime, &o);
        ck_assert_double_ge(o.latency, 0.0);
        ck_assert_int_eq(o.num_robots, 1);
        if (f > 20) /* predicted forward or not at all: never behind the frame's detection */
            ck_assert_double_ge(o.robots[0].x, r.x - 0.01);
    }
    ck_assert(problems.empty());
}
END_TEST

START_TEST(test_shipped_config)
{
    xbt::Config c = xbt::tracker_config_defaults();
    std::string err;
    ck_assert_msg(xbt::tracker_config_load(XB_SOURCE_CONFIG_DIR "/../procs/tracker/tracker.cfg", &c, &err) == 0, "%s",
                  err.c_str());
}
END_TEST

Suite *tracker_suite()
{
    Suite *s = suite_create("tracker");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, test_constant_velocity_accuracy);
    tcase_add_test(tc, test_commands_on_curves);
    tcase_add_test(tc, test_kick);
    tcase_add_test(tc, test_no_kick_without_robot);
    tcase_add_test(tc, test_slide_model);
    tcase_add_test(tc, test_dribble);
    tcase_add_test(tc, test_hidden_robot_keeps_track);
    tcase_add_test(tc, test_removed_robot_dropped);
    tcase_add_test(tc, test_incomplete_jersey);
    tcase_add_test(tc, test_duplicate_id);
    tcase_add_test(tc, test_two_cameras);
    tcase_add_test(tc, test_missing_camera_message);
    tcase_add_test(tc, test_lagging_camera);
    tcase_add_test(tc, test_latency_prediction);
    tcase_add_test(tc, test_determinism);
    tcase_add_test(tc, test_log_replay);
    tcase_add_test(tc, test_log_replay_follows_inputs);
    tcase_add_test(tc, test_bad_input);
    tcase_add_test(tc, test_paths);
    tcase_add_test(tc, test_config);
    tcase_add_test(tc, test_shipped_config);
    tcase_add_test(tc, test_clock_ahead_no_negative_latency);
    suite_add_tcase(s, tc);
    return s;
}

int main()
{
    SRunner *sr = srunner_create(tracker_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}
