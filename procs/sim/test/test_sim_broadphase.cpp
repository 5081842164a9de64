/* The contact broad phase (WorldParams::broad_phase) changes nothing: a
 * crowd of robots pushed about at random beside the wall and the goal, with
 * the ball among them, follows the same trajectory bit for bit as with every
 * pair through the narrow phase, and the run has robot-robot, robot-wall and
 * ball-robot contacts (so the comparison covers all three). */
#include <cmath>
#include <random>

#include "sim_test_util.h"
#include "world.h"

using namespace sim;

namespace {

struct Crowd {
    std::unique_ptr<World> w;
    std::mt19937 rng{7};
};

Crowd make_crowd(bool broad)
{
    WorldParams wp;
    wp.broad_phase = broad;
    const xb_field_params_t f = field_2008();
    Crowd c;
    c.w = std::make_unique<World>(wp, f);
    // 4 x 4 robots 0.22 m apart, the last column 0.1 m from the goal line's wall
    const double X = f.length / 2 + f.boundary;
    for (int i = 0; i < 16; i++)
        c.w->add_robot(i % 2, i / 2, lukas_params(), Drive::VOLTAGE, X - 0.1 - 0.22 * (i % 4),
                       0.22 * (i / 4) - 0.33, 0.4 * i);
    c.w->ball().pos = Vec2(X - 0.32, 0.0);
    return c;
}

void push_at_random(Crowd &c)
{
    std::uniform_real_distribution<double> u(-12, 12);
    for (int i = 0; i < c.w->num_robots(); i++)
        c.w->robot(i).voltage = Vec3(u(c.rng), u(c.rng), u(c.rng));
}

bool same_state(const RobotState &a, const RobotState &b)
{
    return a.cog_pos == b.cog_pos && a.phi == b.phi && a.cog_vel == b.cog_vel && a.omega == b.omega &&
           a.v_r == b.v_r && a.slip == b.slip;
}

}  // namespace

START_TEST(broad_phase_keeps_the_trajectory)
{
    Crowd fast = make_crowd(true), brute = make_crowd(false);
    const World &w = *fast.w;
    const double r = w.robot(0).model.p.radius;
    const xb_field_params_t f = field_2008();
    const double X = f.length / 2 + f.boundary;
    int robot_contacts = 0, wall_contacts = 0, ball_contacts = 0, first_diff = -1;
    for (int k = 0; k < 3750 && first_diff < 0; k++) {  // 3 s
        if (k % 250 == 0) {  // new pushes every 0.2 s
            push_at_random(fast);
            push_at_random(brute);
        }
        fast.w->step();
        brute.w->step();
        for (int i = 0; i < w.num_robots(); i++) {
            if (!same_state(w.robot(i).state, brute.w->robot(i).state))
                first_diff = k;
            const Vec3 p = robot_pose(w.robot(i).model, w.robot(i).state);
            wall_contacts += p.x() > X - r - 1e-4;
            ball_contacts += (w.ball().pos - p.head<2>()).norm() < r + w.params().ball.radius + 1e-4;
            for (int j = i + 1; j < w.num_robots(); j++)
                robot_contacts +=
                    (robot_pose(w.robot(j).model, w.robot(j).state) - p).head<2>().norm() < 2 * r + 1e-4;
        }
        if (!(w.ball().pos == brute.w->ball().pos && w.ball().vel == brute.w->ball().vel))
            first_diff = k;
    }
    printf("broad phase vs brute force, 16 robots 3 s: first difference at step %d; contact steps robot-robot %d, "
           "robot-wall %d, ball-robot %d\n",
           first_diff, robot_contacts, wall_contacts, ball_contacts);
    ck_assert_int_eq(first_diff, -1);
    ck_assert_int_gt(robot_contacts, 100);
    ck_assert_int_gt(wall_contacts, 100);
    ck_assert_int_gt(ball_contacts, 10);
}
END_TEST

int main(void) { return run_tests("sim_broadphase", broad_phase_keeps_the_trajectory); }
