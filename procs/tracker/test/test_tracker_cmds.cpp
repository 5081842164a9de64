/* Regression tests of the robot filter's command input: a robot that follows
 * its body-velocity commands only after a 100 ms delay and within 3 m/s^2
 * (20 rad/s^2), that is blocked while commanded at 1 m/s, and that gets the
 * frame-to-frame alternating commands of a control loop fed a bad estimate.
 * The detections (1 mm noise) must win throughout: the published estimate
 * stays within 15 mm of the truth and never oscillates from frame to frame,
 * with the host clock of COMMANDS and DETECTIONS utime equal to the capture
 * clock and 430 ms ahead of it (a simulator running behind).  And an
 * excerpt of the whole-chain demo log where the estimate of yellow 0 jumped
 * by 0.5 m and oscillated (test/data/demo-pose-jump-excerpt.lcm: DETECTIONS,
 * COMMANDS_YELLOW, every 4th SIM_TRUTH of frames 125..265). */
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include <lcm/eventlog.h>
#include <unistd.h>

#include "../log_replay.h"
#include "../tracker_core.h"
#include "xb/sim_truth_t.hpp"

/* Last: its macros (fail, ...) clash with the C++ library headers. */
#include <check.h>

namespace {

const double kFrame = 0.02, kStep = 0.001, kDelay = 0.1, kAccel = 3.0, kAlpha = 20.0;
const int64_t kT0 = 1700000000000000;
const int kFrames = 250; // 5 s

struct Cmd {
    double t; // capture-clock time it was sent
    double vx, vy, omega;
    bool stop;
};

/* Truth on the capture clock, integrated in 1 ms steps. */
struct Bot {
    double x = -1.5, y = -0.3, phi = 0, vx = 0, vy = 0, omega = 0;
};

/* What the agent commands at time t (s from the start) -- partly wrong. */
Cmd agent(double t, int frame)
{
    if (t < 0.5)
        return {t, 0, 0, 0, true};
    if (t < 1.5)
        return {t, 0.9, 0, 1.5, false}; // forward while turning left
    if (t < 2.5)
        return {t, 0.3, -0.6, -2.0, false}; // sideways, turning right
    if (t < 3.0)
        return {t, 0, 0, 0, true};
    if (t < 4.0)
        return {t, 1.0, 0, 0, false}; // the robot is blocked: plainly wrong
    /* A control loop chasing a jumping estimate: the sign flips every frame. */
    double s = frame % 2 ? 1.0 : -1.0;
    return {t, 1.5 * s, -0.3 * s, 4.0 * s, false};
}

bool blocked(double t) { return t >= 3.0 && t < 4.0; }

double toward(double v, double target, double max_step)
{
    return v + std::max(-max_step, std::min(max_step, target - v));
}

/* One 1 ms step of the robot under the command it received by now. */
void bot_step(Bot *b, const Cmd &c, double t)
{
    double tx = 0, ty = 0, tw = 0;
    if (!c.stop) {
        tx = std::cos(b->phi) * c.vx - std::sin(b->phi) * c.vy;
        ty = std::sin(b->phi) * c.vx + std::cos(b->phi) * c.vy;
        tw = c.omega;
    }
    double dvx = tx - b->vx, dvy = ty - b->vy, dv = std::hypot(dvx, dvy), lim = kAccel * kStep;
    if (dv > lim)
        dvx *= lim / dv, dvy *= lim / dv;
    b->vx += dvx;
    b->vy += dvy;
    b->omega = toward(b->omega, tw, kAlpha * kStep);
    if (blocked(t))
        b->vx = b->vy = b->omega = 0;
    b->x += b->vx * kStep;
    b->y += b->vy * kStep;
    b->phi = std::remainder(b->phi + b->omega * kStep, 2 * M_PI);
}

struct Result {
    double max_err = 0, max_phi_err = 0, max_jump = 0, rms = 0;
    int n = 0;
};

/* Runs the scenario; host clock = capture clock + offset_s; DETECTIONS
 * leave 8 ms after capture, the command 2 ms after that. */
Result run(double offset_s, uint64_t seed)
{
    xbt::Tracker tr(xbt::tracker_config_defaults());
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n01(0.0, 1.0);
    const int64_t off = (int64_t)std::llround(offset_s * 1e6), lat = 8000;
    std::deque<Cmd> sent;
    std::vector<Bot> truth; // truth[i] at i ms
    Bot b;
    Cmd active{0, 0, 0, 0, true};
    Result r;
    double prev_ex = 0, prev_ey = 0;
    for (int f = 0; f < kFrames; f++) {
        double tf = f * kFrame;
        while ((int)truth.size() <= (int)std::lround(tf / kStep)) {
            double t = truth.size() * kStep;
            while (!sent.empty() && sent.front().t + kDelay <= t + 1e-9) {
                active = sent.front();
                sent.pop_front();
            }
            truth.push_back(b);
            bot_step(&b, active, t);
        }
        const Bot &now = truth.back();
        xb::detections_t d;
        d.frame_utime = kT0 + (int64_t)std::llround(tf * 1e6);
        d.utime = d.frame_utime + off + lat;
        d.seq = f;
        xb::robot_detection_t rd{};
        rd.team = 0;
        rd.id = 0;
        rd.x = now.x + 0.001 * n01(rng);
        rd.y = now.y + 0.001 * n01(rng);
        rd.phi = std::remainder(now.phi + 0.5 * M_PI / 180 * n01(rng), 2 * M_PI);
        rd.confidence = 1.0;
        rd.markers_seen = 0x1F;
        d.robots.push_back(rd);
        d.num_robots = 1;
        std::vector<std::string> problems;
        tr.add_detections(d, &problems);
        ck_assert_int_eq(problems.size(), 0);
        ck_assert(tr.frame_complete());
        xb::objects_t o;
        tr.objects(d.utime, &o);
        ck_assert_int_eq(o.robots.size(), 1);
        /* The state published for host time predict_utime, against the
         * truth at the capture time the offset maps it to. */
        double tp = (double)(o.predict_utime - off - kT0) * 1e-6;
        const Bot &t = truth[std::min(truth.size() - 1, (size_t)std::lround(tp / kStep))];
        double ex = o.robots[0].x - t.x - t.vx * (tp - std::lround(tp / kStep) * kStep);
        double ey = o.robots[0].y - t.y - t.vy * (tp - std::lround(tp / kStep) * kStep);
        if (f >= 5) {
            double e = std::hypot(ex, ey);
            r.max_err = std::max(r.max_err, e);
            r.max_phi_err = std::max(r.max_phi_err, std::fabs(std::remainder(o.robots[0].phi - t.phi, 2 * M_PI)));
            r.max_jump = std::max(r.max_jump, std::hypot(ex - prev_ex, ey - prev_ey));
            r.rms += e * e;
            r.n++;
        }
        prev_ex = ex;
        prev_ey = ey;
        Cmd c = agent(tf, f);
        c.t = tf + (lat + 2000) * 1e-6;
        sent.push_back(c);
        xb::robot_cmd_t m{};
        m.utime = d.frame_utime + off + lat + 2000;
        m.team = 0;
        xb::robot_command_t rc{};
        rc.id = 0;
        rc.level = c.stop ? xb::robot_command_t::LEVEL_STOP : xb::robot_command_t::LEVEL_BODY_VELOCITY;
        rc.vx = c.vx;
        rc.vy = c.vy;
        rc.omega = c.omega;
        m.commands.push_back(rc);
        m.num_commands = 1;
        std::string why;
        ck_assert(tr.add_commands(m, &why));
    }
    r.rms = std::sqrt(r.rms / r.n);
    return r;
}

void check_run(double offset_s)
{
    for (uint64_t seed = 1; seed <= 3; seed++) {
        Result r = run(offset_s, seed);
        printf("delayed, limited, blocked robot, clock offset %.0f ms, seed %d: position error RMS %.2f mm, "
               "max %.2f mm, angle max %.2f deg, frame-to-frame error change max %.2f mm\n",
               offset_s * 1e3, (int)seed, r.rms * 1e3, r.max_err * 1e3, r.max_phi_err * 180 / M_PI,
               r.max_jump * 1e3);
        ck_assert_double_lt(r.max_err, 0.015);
        ck_assert_double_lt(r.max_phi_err, 5.0 * M_PI / 180);
        ck_assert_double_lt(r.max_jump, 0.005);
    }
}

/* The decoded events of one channel of an LCM log. */
template <typename T>
std::vector<T> read_channel(const std::string &path, const char *channel)
{
    std::vector<T> out;
    lcm_eventlog_t *log = lcm_eventlog_create(path.c_str(), "r");
    ck_assert_msg(log != nullptr, "cannot open %s", path.c_str());
    while (lcm_eventlog_event_t *ev = lcm_eventlog_read_next_event(log)) {
        if (std::string(ev->channel) == channel) {
            out.emplace_back();
            ck_assert_int_ge(out.back().decode(ev->data, 0, ev->datalen), 0);
        }
        lcm_eventlog_free_event(ev);
    }
    lcm_eventlog_destroy(log);
    return out;
}

/* Yellow 0 of the truth sample nearest t (capture clock), carried to t. */
void truth_at(const std::vector<xb::sim_truth_t> &truth, int64_t t, double *x, double *y)
{
    const xb::sim_truth_t *best = &truth[0];
    for (const xb::sim_truth_t &m : truth)
        if (std::llabs(m.utime - t) < std::llabs(best->utime - t))
            best = &m;
    for (const xb::sim_robot_t &r : best->robots)
        if (r.team == 0 && r.id == 0) {
            double dt = (double)(t - best->utime) * 1e-6;
            *x = r.x + r.vx * dt;
            *y = r.y + r.vy * dt;
            return;
        }
    ck_abort_msg("no yellow 0 in SIM_TRUTH");
}

} // namespace

START_TEST(test_command_not_followed_same_clock) { check_run(0.0); }
END_TEST

START_TEST(test_command_not_followed_clock_offset) { check_run(0.43); }
END_TEST

/* A robot carried by hand 0.5 m away while its command says drive 1 m/s
 * the other way: the new detections are consistent with each other, so the
 * track re-anchors on them after reinit_frames gate misses, and stays. */
START_TEST(test_reanchor_against_command)
{
    xbt::Config cfg = xbt::tracker_config_defaults();
    xbt::Tracker tr(cfg);
    std::vector<std::string> problems;
    int anchored_at = -1;
    for (int f = 0; f < 100; f++) {
        double x = f < 50 ? 0.0 : 0.5, y = f < 50 ? 0.0 : 0.2;
        xb::detections_t d;
        d.frame_utime = kT0 + f * 20000;
        d.utime = d.frame_utime + 8000;
        xb::robot_detection_t rd{};
        rd.x = x;
        rd.y = y;
        rd.confidence = 1.0;
        rd.markers_seen = 0x1F;
        d.robots.push_back(rd);
        d.num_robots = 1;
        tr.add_detections(d, &problems);
        xb::objects_t o;
        tr.objects(d.utime, &o);
        ck_assert_int_eq(o.robots.size(), 1);
        double e = std::hypot(o.robots[0].x - x, o.robots[0].y - y);
        if (f >= 50 && anchored_at < 0 && e < 0.015)
            anchored_at = f;
        if (anchored_at >= 0 || f < 50)
            ck_assert_msg(e < 0.015, "frame %d: %.1f mm off the detections", f, e * 1e3);
        xb::robot_cmd_t m{};
        m.utime = d.utime + 2000;
        m.team = 0;
        xb::robot_command_t rc{};
        rc.level = xb::robot_command_t::LEVEL_BODY_VELOCITY;
        rc.vx = f < 50 ? 0.0 : -1.0;
        m.commands.push_back(rc);
        m.num_commands = 1;
        std::string why;
        ck_assert(tr.add_commands(m, &why));
    }
    printf("carried 0.54 m against the command: re-anchored after %d frames\n", anchored_at - 50 + 1);
    ck_assert_int_ge(anchored_at, 50);
    ck_assert_int_le(anchored_at, 50 + cfg.robot.reinit_frames);
    ck_assert_int_eq(tr.stats().reinits, 1);
}
END_TEST

/* The demo's robot starts under commands the robot follows late; the sim's
 * clock runs 515 ms behind the host's.  Before the fix the estimate jumped
 * 0.45 m and oscillated by up to 0.76 m from frame to frame. */
START_TEST(test_demo_pose_jump_excerpt)
{
    const std::string in = XB_SOURCE_CONFIG_DIR "/../procs/tracker/test/data/demo-pose-jump-excerpt.lcm";
    char dir[] = "/tmp/tracker-demo-XXXXXX";
    ck_assert(mkdtemp(dir) != nullptr);
    std::string out = std::string(dir) + "/out.lcm", err;
    xbt::ReplayCounts counts;
    ck_assert_msg(xbt::replay_log(in.c_str(), out.c_str(), xbt::tracker_config_defaults(), &counts, &err) == 0, "%s",
                  err.c_str());
    ck_assert_int_eq(counts.detections, 140);
    ck_assert_int_eq(counts.bad, 0);
    std::vector<xb::detections_t> dets = read_channel<xb::detections_t>(in, "DETECTIONS");
    std::vector<xb::sim_truth_t> truth = read_channel<xb::sim_truth_t>(in, "SIM_TRUTH");
    std::vector<xb::objects_t> objs = read_channel<xb::objects_t>(out, "OBJECTS");
    ck_assert_int_eq(objs.size(), 140);
    /* The sim publishes at once: the shortest delay is the clock offset. */
    int64_t offset = INT64_MAX;
    for (const xb::detections_t &d : dets)
        offset = std::min(offset, d.utime - d.frame_utime);
    ck_assert_int_gt(offset, 500000);
    double max_err = 0, sum = 0;
    for (size_t f = 5; f < objs.size(); f++)
        for (const xb::robot_state_t &r : objs[f].robots)
            if (r.team == 0 && r.id == 0) {
                double x, y;
                truth_at(truth, objs[f].predict_utime - offset, &x, &y);
                double e = std::hypot(r.x - x, r.y - y);
                max_err = std::max(max_err, e);
                sum += e * e;
            }
    printf("demo excerpt: yellow 0 position error RMS %.2f mm, max %.2f mm\n",
           std::sqrt(sum / (double)(objs.size() - 5)) * 1e3, max_err * 1e3);
    ck_assert_double_lt(max_err, 0.03);
    unlink(out.c_str());
    rmdir(dir);
}
END_TEST

static Suite *cmds_suite()
{
    Suite *s = suite_create("tracker_cmds");
    TCase *tc = tcase_create("commands");
    tcase_add_test(tc, test_command_not_followed_same_clock);
    tcase_add_test(tc, test_command_not_followed_clock_offset);
    tcase_add_test(tc, test_reanchor_against_command);
    tcase_add_test(tc, test_demo_pose_jump_excerpt);
    suite_add_tcase(s, tc);
    return s;
}

int main()
{
    SRunner *sr = srunner_create(cmds_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}
