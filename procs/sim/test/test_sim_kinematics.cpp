/* Kinematic limit of the robot model (no slip, ideal motors), §3.3.2:
 * constant wheel speeds give the closed-form circle of eq. 3.15, and the five
 * kinds of path of Abb. 3.16.  The figure's numbers are not in the text, so
 * the five sets are chosen to show what the text names: translation (A
 * diagonal, E lateral: omnidirectional), rotation on the spot (C), an arc
 * like a differential drive (D) and an omnidirectional arc (B). */
#include <cmath>
#include <vector>

#include "robot.h"
#include "sim_test_util.h"

extern "C" {
#include "xb_kinematics.h"
}

using namespace sim;

static const double kDt = 0.001;

struct Track {
    std::vector<Vec3> pose;  // jersey centre, field frame
    std::vector<Vec3> vel;
};

static Track drive(const RobotModel &m, const Vec3 &w, double t_end)
{
    RobotState s;
    robot_place(m, s, 0, 0, 0);
    Track tr;
    tr.pose.push_back(robot_pose(m, s));
    tr.vel.push_back(Vec3::Zero());
    for (int k = 0; k < (int)std::lround(t_end / kDt); k++) {
        step_kinematic(m, s, w, kDt);
        tr.pose.push_back(robot_pose(m, s));
        tr.vel.push_back(robot_velocity(m, s));
    }
    return tr;
}

static Vec3 local_velocity(const RobotModel &m, const Vec3 &w)
{
    const xb_wheel_geom_t g = {m.p.wheel_a, m.p.wheel_b, m.p.wheel_radius};
    xb_vec3 wv = {w(0), w(1), w(2)}, v;
    xb_kin_wheels_to_local(&g, wv, v);
    return Vec3(v[0], v[1], v[2]);
}

START_TEST(circle_matches_eq_3_15)
{
    const RobotModel m = make_robot_model(lukas_params());
    const Vec3 w(40, 25, 10);
    const Vec3 v = local_velocity(m, w);
    const double T = 2 * M_PI / std::fabs(v(2));
    const Track tr = drive(m, w, T);
    double worst = 0;
    for (size_t k = 0; k < tr.pose.size(); k++) {
        xb_vec3 vt = {v(0), v(1), v(2)}, thesis, field;
        xb_kin_circle(vt, k * kDt, thesis);
        xb_kin_to_robot(thesis, field);  // start frame = field frame at phi 0
        worst = std::fmax(worst, std::hypot(tr.pose[k](0) - field[0], tr.pose[k](1) - field[1]));
        ck_assert_double_eq_tol(tr.pose[k](2), thesis[2], 1e-9);
    }
    const double radius = std::hypot(v(0), v(1)) / std::fabs(v(2));
    printf("eq. 3.15 circle: radius %.3f m, %zu steps of %.0f ms, max error %.2e m\n", radius,
           tr.pose.size() - 1, kDt * 1e3, worst);
    ck_assert_double_lt(worst, 1e-3);
    ck_assert_double_gt(radius, 0.2);  // a real circle, not a point turn
}
END_TEST

// Angle of the path relative to the heading, and the distance from the
// start; for a circle its curvature radius from three points.
static double heading_offset(const Track &tr, size_t k)
{
    const Vec3 &v = tr.vel[k];
    return std::remainder(std::atan2(v(1), v(0)) - tr.pose[k](2), 2 * M_PI);
}

static double circumradius(const Vec3 &a, const Vec3 &b, const Vec3 &c)
{
    const double ab = std::hypot(a(0) - b(0), a(1) - b(1)), bc = std::hypot(b(0) - c(0), b(1) - c(1)),
                 ca = std::hypot(c(0) - a(0), c(1) - a(1));
    const double area2 = std::fabs((b(0) - a(0)) * (c(1) - a(1)) - (b(1) - a(1)) * (c(0) - a(0)));
    return area2 < 1e-15 ? INFINITY : ab * bc * ca / (2 * area2);
}

static double max_line_deviation(const Track &tr)
{
    const Vec3 &a = tr.pose.front(), &b = tr.pose.back();
    const double L = std::hypot(b(0) - a(0), b(1) - a(1));
    double worst = 0;
    for (const Vec3 &p : tr.pose)
        worst = std::fmax(worst, std::fabs((b(0) - a(0)) * (p(1) - a(1)) - (b(1) - a(1)) * (p(0) - a(0))) / L);
    return worst;
}

START_TEST(abb_3_16_shapes)
{
    const RobotModel m = make_robot_model(lukas_params());
    const double a = m.p.wheel_a, b = m.p.wheel_b;
    // w3 = b (w1 - w2) / 2a cancels the lateral component: x_dot = 0.
    const Vec3 A(20, 20, 20), B(30, 15, 25), C(10, -10, b * 20 / (2 * a)), D(30, 15, b * 15 / (2 * a)),
        E(0, 0, 20);
    const double t = 1.0;

    const Track ta = drive(m, A, t), te = drive(m, E, t);
    for (const Track *tr : {&ta, &te}) {
        ck_assert_double_lt(max_line_deviation(*tr), 1e-9);  // straight
        ck_assert_double_eq_tol(tr->pose.back()(2), 0, 1e-12);  // no turn
    }
    printf("A: straight at %+.1f deg to the heading, %.2f m in %.0f s\n",
           heading_offset(ta, ta.pose.size() - 1) * 180 / M_PI, ta.pose.back().head<2>().norm(), t);
    printf("E: straight at %+.1f deg to the heading (lateral)\n",
           heading_offset(te, te.pose.size() - 1) * 180 / M_PI);
    ck_assert_double_eq_tol(std::fabs(heading_offset(ta, 10)), M_PI / 4, 1e-9);   // diagonal
    ck_assert_double_eq_tol(heading_offset(te, 10), -M_PI / 2, 1e-9);             // to the right

    const Track tc = drive(m, C, t);
    double wander = 0;
    for (const Vec3 &p : tc.pose)
        wander = std::fmax(wander, p.head<2>().norm());
    printf("C: turn on the spot, %.1f rad, centre wanders %.1e m\n", tc.pose.back()(2), wander);
    ck_assert_double_lt(wander, 1e-9);
    ck_assert_double_gt(std::fabs(tc.pose.back()(2)), 1.0);

    const Track tb = drive(m, B, t), td = drive(m, D, t);
    for (const Track *tr : {&tb, &td}) {
        const size_t n = tr->pose.size();
        const double r0 = circumradius(tr->pose[0], tr->pose[n / 3], tr->pose[2 * n / 3]);
        const double r1 = circumradius(tr->pose[n / 4], tr->pose[n / 2], tr->pose[n - 1]);
        ck_assert(std::isfinite(r0));
        ck_assert_double_eq_tol(r0, r1, 1e-6);  // constant curvature: an arc
        const double off0 = heading_offset(*tr, 5), off1 = heading_offset(*tr, n - 1);
        ck_assert_double_eq_tol(off0, off1, 1e-9);  // fixed angle to the heading
        printf("%s: arc of radius %.3f m, path at %+.1f deg to the heading\n", tr == &tb ? "B" : "D", r0,
               off0 * 180 / M_PI);
    }
    ck_assert_double_eq_tol(heading_offset(td, 5), 0, 1e-9);         // differential-drive arc
    ck_assert_double_gt(std::fabs(heading_offset(tb, 5)), 0.2);      // omnidirectional arc
}
END_TEST

int main(void)
{
    Suite *s = suite_create("sim_kinematics");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, circle_matches_eq_3_15);
    tcase_add_test(tc, abb_3_16_shapes);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
