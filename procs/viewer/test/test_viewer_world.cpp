/* The world model: every topic lands where the painters look, bad bytes and
 * bad values are counted and change nothing, seq gaps per sender. */
#include <cmath>

#include "../info.hpp"
#include "../world.hpp"
#include "logs.hpp"
#include "xb/robot_cmd_t.hpp"
#include "xb_check.h"

using namespace viewer;

template <class T> static std::vector<uint8_t> enc(const T &m)
{
    std::vector<uint8_t> b(m.getEncodedSize());
    m.encode(b.data(), 0, (int)b.size());
    return b;
}
template <class T> static bool put(World &w, const std::string &ch, const T &m, int64_t rx)
{
    auto b = enc(m);
    return w.apply(ch, b.data(), b.size(), rx);
}

START_TEST(objects_and_history)
{
    World w;
    for (int k = 0; k < 10; k++) /* arriving 2.5 ms after capture */
        ck_assert(put(w, "OBJECTS", viewer_test::objects_at(22, 1000000 + k * 20000, k), 1002500 + k * 20000));
    ck_assert(w.has_objects);
    ck_assert_int_eq(w.objects.msg.num_robots, 22);
    ck_assert_int_eq((int)w.objects.msg.seq, 9);
    ck_assert_int_eq((int)w.seq_gaps(), 0);
    RobotKey k13{1, 3};
    const auto &h = w.history[k13];
    ck_assert_int_eq((int)h.speed.points.size(), 10);
    ck_assert_double_eq_tol(h.speed.points.back().second, std::hypot(w.objects.msg.robots[7].vx, w.objects.msg.robots[7].vy),
                            1e-12);
    ck_assert_double_eq_tol(w.latency["OBJECTS"].mean(), 0.0025, 1e-12);
    /* a gap of 5 */
    ck_assert(put(w, "OBJECTS", viewer_test::objects_at(22, 2000000, 15), 2000000));
    ck_assert_int_eq((int)w.seq_gaps(), 5);
}
END_TEST

START_TEST(bad_bytes_and_values_are_counted)
{
    World w;
    ck_assert(put(w, "OBJECTS", viewer_test::objects_at(4, 1000000, 0), 1000000));
    auto b = enc(viewer_test::objects_at(4, 1020000, 1));
    ck_assert(!w.apply("OBJECTS", b.data(), b.size() - 7, 1020000)); /* truncated */
    ck_assert_int_eq((int)w.bad_input(), 1);
    ck_assert(w.last_error().find("OBJECTS") == 0);
    std::vector<uint8_t> junk(50, 0xab);
    ck_assert(!w.apply("REFEREE", junk.data(), junk.size(), 1030000)); /* wrong fingerprint */
    ck_assert_int_eq((int)w.bad_input(), 2);
    xb::objects_t nan = viewer_test::objects_at(4, 1040000, 2);
    nan.robots[2].x = NAN;
    ck_assert(!put(w, "OBJECTS", nan, 1040000));
    xb::objects_t far = viewer_test::objects_at(4, 1040000, 2);
    far.robots[0].team = 7;
    ck_assert(!put(w, "OBJECTS", far, 1040000));
    xb::objects_t ahead = viewer_test::objects_at(4, 1040000, 2);
    ahead.utime += 2LL * 86400 * 1000000;
    ck_assert(!put(w, "OBJECTS", ahead, 1040000));
    ck_assert_int_eq((int)w.bad_input(), 5);
    /* the state is the last good message */
    ck_assert_int_eq((int)w.objects.msg.seq, 0);
    ck_assert_int_eq(w.objects.msg.num_robots, 4);
    /* an unknown channel is not bad input */
    ck_assert(w.apply("SOMETHING_ELSE", junk.data(), junk.size(), 1050000));
    ck_assert_int_eq((int)w.bad_input(), 5);
}
END_TEST

START_TEST(team_channels)
{
    ck_assert_int_eq(channel_team("FORMATION_BLUE", "FORMATION_"), 1);
    ck_assert_int_eq(channel_team("ACTION_STATE_YELLOW", "ACTION_STATE_"), 0);
    ck_assert_int_eq(channel_team("ACTION_STATE_RED", "ACTION_STATE_"), -1);
    ck_assert_int_eq(channel_team("OBJECTS", "FORMATION_"), -1);
    World w;
    xb::formation_t f{};
    f.team = 1;
    f.name = "wall";
    f.virtual_id = 20;
    f.x = 1;
    f.num_bonds = 1;
    f.bonds.resize(1);
    f.bonds[0].id = 3;
    f.bonds[0].ref_id = -1;
    f.bonds[0].mask_x = 1.2;
    ck_assert(put(w, "FORMATION_BLUE", f, 5));
    ck_assert_int_eq((int)w.formations.size(), 1);
    ck_assert_str_eq(w.formations.begin()->second.msg.name.c_str(), "wall");
    xb::action_state_t a{};
    a.team = 0;
    a.frame_utime = 1000;
    a.utime = 4000;
    a.num_robots = 1;
    a.robots.resize(1);
    a.robots[0].id = 2;
    a.robots[0].error = 0.25;
    a.robots[0].phase_name = "approach";
    ck_assert(put(w, "ACTION_STATE_YELLOW", a, 4000));
    ck_assert(w.has_action_state[0] && !w.has_action_state[1]);
    RobotKey k02{0, 2};
    ck_assert_double_eq(w.history[k02].error.points.back().second, 0.25);
    ck_assert_double_eq_tol(w.latency["ACTION_STATE_YELLOW"].mean(), 0.003, 1e-12);
    xb::robot_cmd_t c{};
    c.team = 1;
    c.frame_utime = 1000;
    c.utime = 6000;
    ck_assert(put(w, "COMMANDS_BLUE", c, 6000));
    ck_assert_double_eq_tol(w.latency["COMMANDS_BLUE"].max(), 0.005, 1e-12);
}
END_TEST

START_TEST(proc_status_per_process_and_radio_rates)
{
    World w;
    for (int k = 0; k < 3; k++) {
        xb::proc_status_t p{};
        p.name = "tracker";
        p.seq = k;
        p.rate = 50;
        ck_assert(put(w, "PROC_STATUS", p, k * 1000000));
        p.name = "vision";
        p.seq = 10 + 2 * k; /* vision misses one each time */
        ck_assert(put(w, "PROC_STATUS", p, k * 1000000));
    }
    ck_assert_int_eq((int)w.procs.size(), 2);
    ck_assert_int_eq((int)w.seq_gaps(), 2);
    /* STATUS: 50 accepted commands a second, counter wrapping at 256 */
    for (int k = 0; k <= 100; k++) {
        xb::robot_status_t s{};
        s.team = 1;
        s.id = 4;
        s.accepted = (250 + k) & 255;
        s.rejected = k / 50;
        s.battery = 14.8;
        s.utime = 1000000 + k * 20000;
        ck_assert(put(w, "STATUS", s, s.utime));
    }
    RobotKey k14{1, 4};
    const RadioLink &l = w.radio[k14];
    ck_assert_double_eq_tol(l.ack_rate, 50, 1e-9);
    ck_assert_double_eq_tol(l.reject_rate, 1, 1e-9);
    ck_assert_int_eq((int)l.messages, 101);
    ck_assert_int_eq((int)w.history[k14].wheel[0].points.size(), 101);
}
END_TEST

START_TEST(frames_checked)
{
    World w;
    xb::frame_t f{};
    f.width = 4;
    f.height = 2;
    f.stride = 12;
    f.pixel_format = xb::frame_t::PIXEL_RGB8;
    f.size = 24;
    f.data.resize(24, 7);
    ck_assert(put(w, "FRAME", f, 1));
    ck_assert_int_eq((int)w.frames.size(), 1);
    f.stride = 8; /* smaller than a row */
    ck_assert(!put(w, "FRAME", f, 2));
    f.stride = 12;
    f.height = 3; /* more rows than bytes */
    ck_assert(!put(w, "FRAME", f, 3));
    ck_assert_int_eq((int)w.bad_input(), 2);
}
END_TEST

START_TEST(info_tables)
{
    World w;
    xb::proc_status_t p{};
    p.name = "vision";
    p.rate = 49.5;
    p.loop_time = 0.0021;
    p.bad_input = 3;
    p.last_error = "FRAME: truncated";
    ck_assert(put(w, "PROC_STATUS", p, 1000000));
    p.name = "tracker";
    p.bad_input = 0;
    p.last_error = "";
    ck_assert(put(w, "PROC_STATUS", p, 5000000));
    InfoTable t = process_table(w);
    ck_assert_int_eq((int)t.rows.size(), 2);
    /* map order: tracker, vision */
    ck_assert_str_eq(t.rows[0].cells[0].c_str(), "tracker");
    ck_assert(!t.rows[0].alarm);
    ck_assert_str_eq(t.rows[1].cells[1].c_str(), "49.5");
    ck_assert_str_eq(t.rows[1].cells[2].c_str(), "2.10");
    ck_assert_str_eq(t.rows[1].cells[8].c_str(), "4.0 s"); /* silent for 4 s */
    ck_assert(t.rows[1].alarm);
    xb::objects_t o = viewer_test::objects_at(2, 4998000, 0); /* arrives 2 ms after capture */
    ck_assert(put(w, "OBJECTS", o, 5000000));
    xb::action_state_t a{};
    a.frame_utime = 5000000;
    a.utime = 5009000;
    ck_assert(put(w, "ACTION_STATE_BLUE", a, 5009000));
    InfoTable l = latency_table(w);
    ck_assert_int_eq((int)l.rows.size(), 2);
    ck_assert_str_eq(l.rows[0].cells[0].c_str(), "OBJECTS"); /* chain order */
    ck_assert_str_eq(l.rows[1].cells[0].c_str(), "ACTION_STATE_BLUE");
    ck_assert_str_eq(l.rows[1].cells[1].c_str(), "9.0");
    xb::robot_status_t s{};
    s.team = 0;
    s.id = 3;
    s.battery = 14.25;
    s.watchdog = true;
    ck_assert(put(w, "STATUS", s, 5009000));
    InfoTable r = radio_table(w);
    ck_assert_str_eq(r.rows[0].cells[0].c_str(), "YELLOW 3");
    ck_assert_str_eq(r.rows[0].cells[4].c_str(), "14.25");
    ck_assert(r.rows[0].alarm); /* the watchdog stopped it */
}
END_TEST

int main(void)
{
    Suite *s = suite_create("viewer_world");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, objects_and_history);
    tcase_add_test(tc, bad_bytes_and_values_are_counted);
    tcase_add_test(tc, team_channels);
    tcase_add_test(tc, proc_status_per_process_and_radio_rates);
    tcase_add_test(tc, frames_checked);
    tcase_add_test(tc, info_tables);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
