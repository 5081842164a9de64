/* Robot contacts in World: robots driving into each other or into the wall
 * stop there (no tunnelling, overlap bounded) and exchange momentum; a
 * ball shot into the goal stays in it, one shot at the post bounces back. */
#include <cmath>

#include "sim_test_util.h"
#include "world.h"

using namespace sim;

START_TEST(robots_collide)
{
    World w(WorldParams(), field_2008());
    const int a = w.add_robot(0, 0, lukas_params(), Drive::VOLTAGE, -0.5, 0, 0);
    const int b = w.add_robot(1, 0, lukas_params(), Drive::VOLTAGE, 0.5, 0, M_PI);
    w.robot(a).voltage = w.robot(b).voltage = Vec3(6, 6, 0);  // head on
    double closest = 1e9;
    for (int k = 0; k < 2500; k++) {  // 2 s
        w.step();
        const Vec3 pa = robot_pose(w.robot(a).model, w.robot(a).state), pb = robot_pose(w.robot(b).model, w.robot(b).state);
        closest = std::fmin(closest, (pb - pa).head<2>().norm());
    }
    const double touch = 2 * w.robot(a).model.p.radius;
    printf("head-on at full push: closest centres %.4f m (touching at %.3f)\n", closest, touch);
    ck_assert_double_gt(closest, touch - 0.005);
    ck_assert_double_lt(closest, touch + 0.001);
    // pushing equally, neither wins
    const Vec3 pa = robot_pose(w.robot(a).model, w.robot(a).state);
    ck_assert_double_lt(std::fabs(pa.x() + w.robot(a).model.p.radius), 0.05);
}
END_TEST

START_TEST(robot_stops_at_wall)
{
    const xb_field_params_t f = field_2008();
    World w(WorldParams(), f);
    const double X = f.length / 2 + f.boundary;
    const int a = w.add_robot(0, 1, lukas_params(), Drive::VOLTAGE, X - 0.5, 1.0, 0);  // beside the goal
    w.robot(a).voltage = Vec3(10, 10, 0);
    for (int k = 0; k < 2500; k++) {
        w.step();
        const Vec3 p = robot_pose(w.robot(a).model, w.robot(a).state);
        ck_assert_double_le(p.x(), X - w.robot(a).model.p.radius + 0.002);
    }
    const Vec3 p = robot_pose(w.robot(a).model, w.robot(a).state);
    ck_assert_double_gt(p.x(), X - w.robot(a).model.p.radius - 0.005);  // pressed against it
}
END_TEST

START_TEST(ball_into_goal_and_off_the_post)
{
    const xb_field_params_t f = field_2008();
    WorldParams wp;
    World w(wp, f);
    w.ball().pos = Vec2(2.0, 0.1);
    w.ball().vel = w.ball().roll_vel = Vec2(4.0, 0);
    w.run_until(3000000);
    const Vec2 b = w.ball().pos;
    printf("shot into the goal: ball rests at (%.3f, %.3f)\n", b.x(), b.y());
    ck_assert_double_gt(b.x(), f.length / 2);
    ck_assert_double_lt(b.x(), f.length / 2 + f.goal_depth);
    ck_assert_double_lt(std::fabs(b.y()), f.goal_width / 2);

    World w2(wp, f);
    w2.ball().pos = Vec2(2.0, f.goal_width / 2);  // centre on the post's line
    w2.ball().vel = w2.ball().roll_vel = Vec2(3.0, 0);
    double furthest = 0, back = 0;
    while (w2.time_us() < 1000000) {
        w2.step();
        furthest = std::fmax(furthest, w2.ball().pos.x());
        back = std::fmin(back, w2.ball().vel.x());
    }
    ck_assert_double_lt(furthest, f.length / 2);  // stopped by the post, not inside it
    ck_assert_double_lt(back, -0.1);              // and bounced back
}
END_TEST

int main(void) { return run_tests("sim_world", robots_collide, robot_stops_at_wall, ball_into_goal_and_off_the_post); }
