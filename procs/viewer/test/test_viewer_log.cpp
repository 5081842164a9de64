/* Log index and player: seeking rebuilds the state at any time, marks for
 * goals / referee commands / bad input, and a corrupt or cut log is read up
 * to what is left, with the lost events counted. */
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <unistd.h>

#include "../log_player.hpp"
#include "logs.hpp"
#include "xb/frame_t.hpp"
#include "xb/proc_status_t.hpp"
#include "xb/referee_t.hpp"
#include "xb_check.h"

using namespace viewer;

static const int64_t T0 = 1700000000000000LL;
static std::string tmp_path(const char *name) { return std::string("/tmp/xbviewer-") + std::to_string(getpid()) + "-" + name; }

/* 20 s: OBJECTS 50 Hz, REFEREE 10 Hz (goal for BLUE at 8 s, STOP at 8 s, FORCE_START at 12 s),
 * PROC_STATUS of the tracker 1 Hz (one bad input at 5 s), FRAME 5 Hz. */
static std::string make_log(const char *name)
{
    std::string path = tmp_path(name);
    viewer_test::LogWriter w(path);
    for (int k = 0; k < 1000; k++) {
        int64_t t = T0 + k * 20000;
        if (k % 50 == 0) {
            xb::proc_status_t p{};
            p.utime = t;
            p.seq = k / 50;
            p.name = "tracker";
            p.bad_input = t >= T0 + 5000000 ? 1 : 0;
            p.last_error = p.bad_input ? "DETECTIONS: truncated" : "";
            w.write("PROC_STATUS", p, t + 500);
        }
        if (k % 5 == 0) {
            xb::referee_t r{};
            r.utime = t;
            r.seq = k / 5;
            r.command = t >= T0 + 12000000 ? xb::referee_t::COMMAND_FORCE_START
                        : t >= T0 + 8000000 ? xb::referee_t::COMMAND_STOP
                                            : xb::referee_t::COMMAND_NORMAL_START;
            r.command_counter = t >= T0 + 12000000 ? 3 : t >= T0 + 8000000 ? 2 : 1;
            r.blue.score = t >= T0 + 8000000 ? 1 : 0;
            r.reason = t >= T0 + 8000000 ? "goal" : "";
            r.next_command = -1;
            w.write("REFEREE", r, t + 1000);
        }
        if (k % 10 == 0) {
            xb::frame_t f{};
            f.utime = t;
            f.seq = k / 10;
            f.width = 8;
            f.height = 4;
            f.stride = 24;
            f.size = 96;
            f.data.assign(96, (uint8_t)(k / 10));
            w.write("FRAME", f, t + 2000);
        }
        w.write("OBJECTS", viewer_test::objects_at(6, t, k), t + 3000);
    }
    return path;
}

START_TEST(index_and_marks)
{
    std::string path = make_log("a.lcm");
    LogIndex log;
    std::string err;
    ck_assert_int_eq(log.open(path, &err), 0);
    ck_assert_int_eq((int)log.size(), 1000 + 200 + 20 + 100);
    ck_assert_int_eq((int)log.lost_events(), 0);
    ck_assert(!log.truncated());
    ck_assert_int_eq((int)(log.start_utime() - T0), 500); /* the first PROC_STATUS */
    int goals = 0, refs = 0, bads = 0;
    for (const auto &m : log.marks()) {
        if (m.kind == LogMark::GOAL) {
            goals++;
            ck_assert_int_eq((int)(m.utime - T0), 8000000 + 1000);
            ck_assert_str_eq(m.text.c_str(), "goal BLUE 0:1");
        }
        refs += m.kind == LogMark::REFEREE;
        if (m.kind == LogMark::BAD_INPUT) {
            bads++;
            ck_assert_int_eq((int)(m.utime - T0), 5000000 + 500);
            ck_assert(m.text.find("DETECTIONS: truncated") != std::string::npos);
        }
    }
    ck_assert_int_eq(goals, 1);
    ck_assert_int_eq(refs, 2); /* STOP and FORCE_START */
    ck_assert_int_eq(bads, 1);
    unlink(path.c_str());
}
END_TEST

START_TEST(seek_rebuilds_the_state)
{
    std::string path = make_log("b.lcm");
    LogIndex log;
    std::string err;
    ck_assert_int_eq(log.open(path, &err), 0);
    World w;
    LogPlayer p(log, w);
    for (int64_t t : {T0 + 15000000, T0 + 1000000, T0 + 9999999, T0 + 19000000}) {
        p.seek(t);
        ck_assert(w.has_objects && w.has_referee);
        /* the newest OBJECTS logged at or before t */
        int64_t want = ((t - T0 - 3000) / 20000) * 20000 + T0;
        ck_assert_int_eq((int)(w.objects.msg.frame_utime - want), 0);
        ck_assert_int_eq((int)(w.frames.at(0).msg.utime - ((t - T0 - 2000) / 200000) * 200000 - T0), 0);
        ck_assert_int_eq(w.referee.msg.blue.score, t >= T0 + 8001000 ? 1 : 0);
        ck_assert(w.procs.count("tracker"));
        /* the plot window: 3 s of speeds */
        RobotKey k01{0, 1};
        int want_points = (int)std::min<int64_t>(149, (t - T0) / 20000 - 1);
        ck_assert_int_ge((int)w.history[k01].speed.points.size(), want_points);
    }
    /* stepping goes frame by frame */
    p.seek(T0 + 4000000);
    int64_t f0 = w.objects.msg.frame_utime;
    p.step(+1);
    ck_assert_int_eq((int)(w.objects.msg.frame_utime - f0), 20000);
    p.step(-1);
    ck_assert_int_eq((int)(w.objects.msg.frame_utime - f0), 0);
    /* playing at 4x: 0.5 s of wall time is 2 s of log, frames decoded once per advance */
    p.seek(T0 + 2000000);
    int64_t m0 = w.messages();
    p.playing = true;
    p.speed = 4;
    p.tick(0.5);
    ck_assert_int_eq((int)(p.time() - T0), 4000000);
    ck_assert_int_eq((int)(w.messages() - m0), 100 + 20 + 2 + 1);
    p.tick(10); /* runs off the end: stops there */
    ck_assert(!p.playing && p.at_end());
    unlink(path.c_str());
}
END_TEST

static std::vector<char> slurp(const std::string &p)
{
    std::ifstream f(p, std::ios::binary);
    return std::vector<char>(std::istreambuf_iterator<char>(f), {});
}
static void spit(const std::string &p, const std::vector<char> &d)
{
    std::ofstream f(p, std::ios::binary);
    f.write(d.data(), d.size());
}
/* Offsets of the event headers (sync words) of a clean log. */
static std::vector<size_t> headers(const std::vector<char> &d)
{
    std::vector<size_t> h;
    size_t off = 0;
    while (off + 28 <= d.size()) {
        auto u = [&](size_t o) { return (uint32_t)(uint8_t)d[o] << 24 | (uint32_t)(uint8_t)d[o + 1] << 16 | (uint32_t)(uint8_t)d[o + 2] << 8 | (uint8_t)d[o + 3]; };
        h.push_back(off);
        off += 28 + u(off + 20) + u(off + 24);
    }
    return h;
}

START_TEST(corrupt_log_is_read_around_the_damage)
{
    std::string path = make_log("c.lcm"), bad = tmp_path("c-bad.lcm");
    std::vector<char> d = slurp(path);
    auto h = headers(d);
    ck_assert_int_eq((int)h.size(), 1320);
    /* event 300: data length 0x7fffffff; event 700: channel length -1; event 900: sync word gone;
     * and the last event cut in half */
    d[h[300] + 24] = 0x7f, d[h[300] + 25] = d[h[300] + 26] = d[h[300] + 27] = (char)0xff;
    d[h[700] + 20] = d[h[700] + 21] = d[h[700] + 22] = d[h[700] + 23] = (char)0xff;
    d[h[900]] = 0;
    d.resize(h[1319] + 40);
    spit(bad, d);
    LogIndex log;
    std::string err;
    ck_assert_int_eq(log.open(bad, &err), 0);
    ck_assert_int_eq((int)log.size(), 1320 - 4);
    ck_assert_int_eq((int)log.lost_events(), 4);
    ck_assert_int_eq((int)log.resyncs(), 3);
    ck_assert(log.truncated());
    int corrupt = 0;
    for (const auto &m : log.marks())
        corrupt += m.kind == LogMark::CORRUPT;
    ck_assert_int_eq(corrupt, 3);
    /* every event the index kept decodes */
    World w;
    LogPlayer p(log, w);
    p.seek(log.end_utime());
    p.seek(log.start_utime());
    p.playing = true;
    p.speed = 1;
    while (!p.at_end())
        p.tick(0.25);
    ck_assert_int_eq((int)w.bad_input(), 0);
    ck_assert_int_eq((int)p.read_failures(), 0);
    /* a file that is no log at all */
    std::vector<char> junk(100000);
    for (size_t i = 0; i < junk.size(); i++)
        junk[i] = (char)(i * 7919 % 251);
    spit(bad, junk);
    LogIndex none;
    ck_assert_int_eq(none.open(bad, &err), -1);
    ck_assert(err.find("no LCM log events") != std::string::npos);
    ck_assert_int_eq(none.open("/nonexistent/x.lcm", &err), -1);
    ck_assert(err.find("/nonexistent/x.lcm") == 0);
    unlink(path.c_str());
    unlink(bad.c_str());
}
END_TEST

int main(void)
{
    Suite *s = suite_create("viewer_log");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 30);
    tcase_add_test(tc, index_and_marks);
    tcase_add_test(tc, seek_rebuilds_the_state);
    tcase_add_test(tc, corrupt_log_is_read_around_the_damage);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
