/* Contacts counted for SIM_TRUTH (contact_log.h) and SIM_CONTROL placements
 * (sim_control.h): a head-on crash is a robot-robot contact with the
 * approach speed, each bounce one more (slower), robots that keep pushing
 * stay one contact, near misses are none; a robot against the wall and the ball against a robot are
 * counted by kind; placements set pose and velocity, bad entries are
 * refused and do not touch the world. */
#include <cmath>

#include "runner.h"
#include "sim_control.h"
#include "sim_test_util.h"
#include "world.h"

using namespace sim;

namespace {

Vec3 pose_of(const World &w, int i) { return robot_pose(w.robot(i).model, w.robot(i).state); }
Vec3 vel_of(const World &w, int i) { return robot_velocity(w.robot(i).model, w.robot(i).state); }

}  // namespace

START_TEST(head_on_crash_and_bounces)
{
    World w(WorldParams(), field_2008());
    w.ball().pos = Vec2(0, 1.5);  // out of the way
    const int a = w.add_robot(0, 3, lukas_params(), Drive::VOLTAGE, -0.5, 0, 0);
    const int b = w.add_robot(1, 4, lukas_params(), Drive::VOLTAGE, 0.5, 0, M_PI);
    w.robot(a).voltage = w.robot(b).voltage = Vec3(6, 6, 0);
    double approach = 0;
    std::vector<ContactEvent> ev;
    for (int k = 0; k < 3750; k++) {  // 3 s: crash, bounces, then both keep pushing
        const double gap = (pose_of(w, b) - pose_of(w, a)).head<2>().norm() - 0.18;
        if (gap > 0 && ev.empty())
            approach = vel_of(w, a).x() - vel_of(w, b).x();
        w.step();
        for (const ContactEvent &e : w.contacts().take())
            ev.push_back(e);
    }
    ck_assert_int_ge((int)ev.size(), 1);
    ck_assert_int_eq(w.contacts().robot_contacts(), (int)ev.size());
    const ContactEvent &e = ev[0];
    printf("head-on: %zu touches (the crash, then bounces), first at %.3f m/s (closing speed %.3f), at (%.3f, %.3f)\n",
           ev.size(), e.rel_speed, approach, e.point.x(), e.point.y());
    ck_assert_int_eq(e.kind, xb::sim_contact_t::KIND_ROBOT_ROBOT);
    ck_assert_int_eq(e.team_a, 0);
    ck_assert_int_eq(e.id_a, 3);
    ck_assert_int_eq(e.team_b, 1);
    ck_assert_int_eq(e.id_b, 4);
    ck_assert_double_gt(e.rel_speed, 1.0);
    ck_assert_double_lt(std::fabs(e.rel_speed - approach), 0.05 * approach);
    ck_assert_double_lt(std::fabs(e.point.x()), 0.01);
    for (size_t i = 1; i < ev.size(); i++) {
        ck_assert_double_lt(ev[i].rel_speed, ev[i - 1].rel_speed);  // each bounce is slower
        ck_assert_int_lt(ev[i].t_us, 1500000);                      // then one lasting contact
    }
    // pressed together at the end
    ck_assert_double_lt((pose_of(w, b) - pose_of(w, a)).head<2>().norm() - 0.18, ContactLog::kTouch);
}
END_TEST

START_TEST(near_miss_is_no_contact)
{
    World w(WorldParams(), field_2008());
    // Side by side, 2 mm apart, driving in parallel.
    const int a = w.add_robot(0, 0, lukas_params(), Drive::VOLTAGE, -1.0, 0, 0);
    const int b = w.add_robot(0, 1, lukas_params(), Drive::VOLTAGE, -1.0, 0.182, 0);
    w.robot(a).voltage = w.robot(b).voltage = Vec3(3, 3, 0);
    for (int k = 0; k < 1000; k++)
        w.step();
    ck_assert_int_eq(w.contacts().robot_contacts(), 0);
    ck_assert_int_eq((int)w.contacts().take().size(), 0);
}
END_TEST

START_TEST(wall_and_ball_by_kind)
{
    const xb_field_params_t f = field_2008();
    World w(WorldParams(), f);
    const double X = f.length / 2 + f.boundary;
    const int a = w.add_robot(0, 1, lukas_params(), Drive::VOLTAGE, X - 0.5, 1.0, 0);
    w.robot(a).voltage = Vec3(10, 10, 0);
    const int b = w.add_robot(1, 2, lukas_params(), Drive::VOLTAGE, 0, -1.0, M_PI / 2);
    w.ball().pos = Vec2(0, -0.3);
    w.ball().vel = w.ball().roll_vel = Vec2(0, -1.5);  // rolls into b's kicker plate
    (void)b;
    for (int k = 0; k < 2500; k++)
        w.step();
    const std::vector<ContactEvent> ev = w.contacts().take();
    int walls = 0, balls = 0;
    double last_wall = 1e9;
    for (const ContactEvent &e : ev) {
        if (e.kind == xb::sim_contact_t::KIND_ROBOT_WALL) {
            if (walls++ == 0)
                ck_assert_double_gt(e.rel_speed, 1.0);
            ck_assert_double_lt(e.rel_speed, last_wall);  // the crash, then slower bounces
            last_wall = e.rel_speed;
            ck_assert_int_eq(e.id_a, 1);
            ck_assert_double_lt(std::fabs(e.point.x() - X), 1e-6);
        }
        if (e.kind == xb::sim_contact_t::KIND_ROBOT_BALL && e.team_a == 1) {
            if (balls++ == 0) {
                printf("ball onto the plate: rel speed %.3f m/s\n", e.rel_speed);
                ck_assert_double_gt(e.rel_speed, 1.0);
                ck_assert_double_lt(e.rel_speed, 1.6);
            }
        }
    }
    ck_assert_int_ge(walls, 1);
    ck_assert_int_ge(balls, 1);
    ck_assert_int_eq(w.contacts().robot_contacts(), 0);
    ck_assert_int_eq(w.contacts().count(xb::sim_contact_t::KIND_ROBOT_WALL), walls);
}
END_TEST

START_TEST(truth_carries_contacts_once)
{
    Scenario s;
    s.robot = lukas_params();
    s.field = field_2008();
    s.robots = {{0, 0, -0.5, 0, 0, Drive::VOLTAGE}, {0, 1, 0.5, 0, M_PI, Drive::VOLTAGE}};
    xb_camera_model_t cam;
    xb_camera_overhead(&cam, 768, 576, 4.0, &s.field);
    RunnerOptions o;
    o.epoch_us = 1000000000;
    Runner run(s, o, cam);
    run.world().robot(0).voltage = run.world().robot(1).voltage = Vec3(6, 6, 0);
    s.ball_pos = Vec2(0, 1.5);
    struct S : Sink {
        int events = 0, last_counter = 0;
        int64_t t_event = 0;
        void truth(const xb::sim_truth_t &t) override
        {
            ck_assert_int_eq(t.num_contacts, (int)t.contacts.size());
            for (const auto &c : t.contacts)
                if (c.kind == xb::sim_contact_t::KIND_ROBOT_ROBOT) {
                    events++;
                    t_event = c.utime;
                    ck_assert_int_le(c.utime, t.utime);
                }
            last_counter = t.robot_contacts;
        }
    } sink;
    run.advance(2000000, sink);
    ck_assert_int_ge(sink.events, 1);
    ck_assert_int_eq(sink.last_counter, sink.events);  // every event once, the counter agrees
    ck_assert_int_gt(sink.t_event, o.epoch_us);
}
END_TEST

START_TEST(place_robot_and_ball)
{
    World w(WorldParams(), field_2008());
    w.add_robot(0, 5, lukas_params(), Drive::VOLTAGE, -1, -1, 0);
    w.add_robot(1, 2, lukas_params(), Drive::VOLTAGE, 1, 1, 0);
    for (int k = 0; k < 100; k++)
        w.step();
    const Vec3 wheel_angle = w.robot(0).state.wheel_angle;
    xb_sim_robot_t r[3] = {};
    r[0].team = 0, r[0].id = 5, r[0].x = 0.4, r[0].y = -0.2, r[0].phi = 1.0, r[0].vx = 0.5, r[0].vy = 0.25;
    r[1].team = 1, r[1].id = 9;                              // no such robot
    r[2].team = 1, r[2].id = 2, r[2].x = NAN;                // not finite
    xb_sim_control_t m = {};
    m.num_robots = 3;
    m.robots = r;
    m.ball_valid = 1;
    m.ball_x = 1.5, m.ball_y = 0.5, m.ball_vx = -1.0;
    std::vector<std::string> problems;
    ck_assert_int_eq(apply_sim_control(w, m, &problems), 2);
    ck_assert_int_eq((int)problems.size(), 2);
    const Vec3 p = pose_of(w, 0), v = vel_of(w, 0);
    ck_assert_double_lt((p - Vec3(0.4, -0.2, 1.0)).norm(), 1e-9);
    ck_assert_double_lt((v - Vec3(0.5, 0.25, 0)).norm(), 1e-9);
    ck_assert(w.robot(0).state.wheel_angle == wheel_angle);
    ck_assert_double_lt((pose_of(w, 1) - Vec3(1, 1, 0)).norm(), 1e-6);  // the refused entry left it
    // The placed robot coasts on (motors off): it moved along its velocity.
    for (int k = 0; k < 50; k++)
        w.step();
    const Vec3 p2 = pose_of(w, 0);
    ck_assert_double_gt(p2.x() - 0.4, 0.5 * 0.04 * 0.5);
    ck_assert_double_gt(w.ball().pos.x(), 1.5 - 0.04 - 1e-3);
    ck_assert_double_lt(w.ball().pos.x(), 1.5 - 0.035);
    // Out of the walls, too fast, a bad count: refused.
    xb_sim_robot_t far = r[0];
    far.x = 5.0;
    m.robots = &far;
    m.num_robots = 1;
    m.ball_vx = 30;
    problems.clear();
    ck_assert_int_eq(apply_sim_control(w, m, &problems), 0);
    ck_assert_int_eq((int)problems.size(), 2);
    m.num_robots = -4;
    problems.clear();
    ck_assert_int_eq(apply_sim_control(w, m, &problems), 0);
    ck_assert_int_eq((int)problems.size(), 1);
}
END_TEST

START_TEST(placement_into_touch_is_no_contact)
{
    World w(WorldParams(), field_2008());
    w.add_robot(0, 0, lukas_params(), Drive::VOLTAGE, -1, 0, 0);
    w.add_robot(0, 1, lukas_params(), Drive::VOLTAGE, 1, 0, 0);
    w.step();
    xb_sim_robot_t r = {};
    r.team = 0, r.id = 1, r.x = -1 + 0.18, r.y = 0;
    xb_sim_control_t m = {};
    m.num_robots = 1;
    m.robots = &r;
    std::vector<std::string> problems;
    ck_assert_int_eq(apply_sim_control(w, m, &problems), 1);
    for (int k = 0; k < 100; k++)
        w.step();
    ck_assert_int_eq(w.contacts().robot_contacts(), 0);
}
END_TEST

int main(void)
{
    return run_tests("sim_contacts", head_on_crash_and_bounces, near_miss_is_no_contact, wall_and_ball_by_kind,
                     truth_carries_contacts_once, place_robot_and_ball, placement_into_touch_is_no_contact);
}
