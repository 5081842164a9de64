/* Ball model: a ball kicked at 1.8 m/s (the kicker at 25 V, §3.2.2) rolls
 * the distance of the friction model's closed form within 2 %; walls and
 * robots reflect it; the kicker and the dribbler act on it in World. */
#include <cmath>

#include "sim_test_util.h"
#include "world.h"

using namespace sim;

START_TEST(kicked_ball_rolls_predicted_distance)
{
    const xb_robot_params_t p = lukas_params();
    WorldParams wp;
    World w(wp, field_2008());
    const int i = w.add_robot(0, 1, p, Drive::VOLTAGE, -2.5, 0, 0);
    SimRobot &r = w.robot(i);
    const double start = -2.5 + wp.front + w.params().ball.radius;
    w.ball().pos = Vec2(start, 0);
    w.step();  // sensors see the ball at the plate
    w.step();
    ck_assert(r.light_barrier);
    const double v = w.kick_speed(r, wp.kicker.full_pulse_ms, p.kicker.voltage);
    ck_assert_double_eq_tol(v, 1.8, 1e-9);
    ck_assert(w.kick(r, v));
    const double x0 = w.ball().pos.x();
    int64_t t_end = w.time_us() + 20 * 1000000LL;
    while (w.time_us() < t_end && (w.ball().vel.norm() > 0 || w.time_us() < 1000))
        w.step();
    const double rolled = w.ball().pos.x() - x0, predicted = ball_stop_distance(w.params().ball, 1.8);
    printf("kick 1.8 m/s: rolled %.3f m, predicted %.3f m (%.2f %%), stopped after %.2f s\n", rolled, predicted,
           100 * (rolled - predicted) / predicted, w.time_us() * 1e-6);
    ck_assert_double_lt(std::fabs(rolled - predicted), 0.02 * predicted);
    ck_assert_double_eq_tol(w.ball().pos.y(), 0, 1e-9);
    ck_assert_double_eq_tol(w.ball().vel.norm(), 0, 1e-12);
}
END_TEST

START_TEST(ball_bounces_off_wall_and_robot)
{
    WorldParams wp;
    const xb_field_params_t f = field_2008();
    World w(wp, f);
    const double X = f.length / 2 + f.boundary;
    w.ball().pos = Vec2(X - 0.1, 0);
    w.ball().vel = w.ball().roll_vel = Vec2(2, 0);
    w.run_until(200000);
    ck_assert_double_lt(w.ball().vel.x(), 0);
    ck_assert_double_le(w.ball().pos.x(), X - f.ball_radius + 1e-12);

    World w2(wp, f);
    const int i = w2.add_robot(1, 3, lukas_params(), Drive::VOLTAGE, 0, 0, M_PI / 2);
    w2.ball().pos = Vec2(0.5, 0);
    w2.ball().vel = w2.ball().roll_vel = Vec2(-2, 0);  // hits the robot's side
    w2.run_until(500000);
    ck_assert_double_gt(w2.ball().vel.x(), 0);
    const Vec3 o = robot_pose(w2.robot(i).model, w2.robot(i).state);
    ck_assert_double_lt(o.x(), 0);  // momentum went into the robot
    ck_assert_double_gt((w2.ball().pos - o.head<2>()).norm(), w2.robot(i).model.p.radius);
}
END_TEST

START_TEST(dribbler_holds_ball)
{
    WorldParams wp;
    World w(wp, field_2008());
    const int i = w.add_robot(0, 2, lukas_params(), Drive::VOLTAGE, 0, 0, 0);
    SimRobot &r = w.robot(i);
    w.ball().pos = Vec2(wp.front + w.params().ball.radius + 0.002, 0.01);
    r.dribbler = 1.0;
    r.voltage = Vec3(1.5, 1.5, 0);  // drive forward gently, ball ahead
    w.run_until(1000000);
    const Vec2 p = ball_in_robot(r, w.ball());
    ck_assert(w.ball().held);
    ck_assert_double_eq_tol(p.x(), wp.front + w.params().ball.radius, 1e-9);
    ck_assert_double_gt(robot_pose(r.model, r.state).x(), 0.05);
    r.dribbler = 0;
    r.voltage = Vec3(-1.5, -1.5, 0);  // back off: the ball stays behind
    w.run_until(2000000);
    ck_assert(!w.ball().held);
    ck_assert_double_gt(ball_in_robot(r, w.ball()).x(), wp.front + w.params().ball.radius + 0.01);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("sim_ball");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, kicked_ball_rolls_predicted_distance);
    tcase_add_test(tc, ball_bounces_off_wall_and_robot);
    tcase_add_test(tc, dribbler_holds_ball);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
