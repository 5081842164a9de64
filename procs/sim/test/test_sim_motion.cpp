/* The robot does what it is told, measured against the simulator's truth
 * (issue 12): the firmware in the physical simulator, with slip, each level
 * over many periods or elements, with and without the pose corrections the
 * running system gives (motion_rig.h).
 *  - Lissajous circle 1 m at 1 m/s, 10 periods: radial RMS, centre drift,
 *    heading; the same circle asked at 2 m/s (beyond adhesion: the firmware
 *    slows the figure's clock, the path holds); 2 m at 1.5 m/s: no wall;
 *    the 2:1 figure of Tab. 3.3 (Abb. 3.27).
 *  - every track element kind, speeds 1 and 2, three shapes each: the end
 *    pose at rest.
 *  - body velocity steps to 2 m/s in 12 directions: direction, heading,
 *    acceleration against the reach of that direction. */
#include <algorithm>
#include <cmath>
#include <vector>

#include "motion_rig.h"

extern "C" {
#include "rc_pathspeed.h"
}

using namespace sim;

static const double kDeg = M_PI / 180;

struct FigureResult {
    double rms, worst, centre_drift, heading_deg, speed, duration;
    double sigma;  // the firmware's bound on the figure's clock (1 = as commanded)
    int wall_contacts;
};

// One Lissajous command from rest at (x0, y0, 0), run to its end; sampled
// every 10 ms.  `dist` gives the distance of a start-frame point from the
// path.  The centre of each period is the mean of the robot's positions over
// it, weighted by the figure clock (a period of the clock covers the figure
// once, whatever its speed profile); the drift is the largest distance of a
// period's centre from `centre`, the figure's own.
template <typename Dist>
static FigureResult run_figure(const PoseFeed &feed, double x0, double y0, const xb_lissajous_params_t &l,
                               Dist dist, const Vec2 &centre)
{
    MotionRig rig(feed, x0, y0, 0.0);
    const Vec3 start = rig.pose();
    xb_msg_t m = {};
    m.code = XB_CMD_LISSAJOUS;
    m.u.liss = l;
    rig.send(m);
    FigureResult r = {0, 0, 0, 0, 0, 0, 1, 0};
    const double period = l.dur_y <= l.dur_x ? l.dur_x : l.dur_y;  // ticks of the counting oscillation
    std::vector<Vec2> sum(l.periods + 1, Vec2::Zero());
    std::vector<double> weight(l.periods + 1, 0.0);
    double sum2 = 0, path = 0, last_clock = 0;
    int n = 0;
    const double t0 = rig.time();
    Vec2 last = start.head<2>();
    rig.run_for(40000);
    while (rig.time() - t0 < 120 && (rig.fw().liss.running || rig.fw().position.path)) {
        rig.step();
        if (rig.world().time_us() % 10000)
            continue;
        const Vec3 p = rig.pose();
        const Vec2 q = p.head<2>() - start.head<2>();
        const double e = dist(q.x(), q.y());
        sum2 += e * e;
        r.worst = std::max(r.worst, std::fabs(e));
        r.heading_deg = std::max(r.heading_deg, std::fabs(std::remainder(p.z() - start.z(), 2 * M_PI)) / kDeg);
        path += (p.head<2>() - last).norm();
        last = p.head<2>();
        n++;
        const double clock = rig.fw().liss.clock + rig.fw().liss.clock_frac;
        const size_t k = std::min((size_t)(last_clock / period), (size_t)l.periods);
        sum[k] += (clock - last_clock) * q;
        weight[k] += clock - last_clock;
        last_clock = clock;
    }
    r.duration = rig.time() - t0;
    r.rms = std::sqrt(sum2 / std::max(n, 1));
    for (int k = 0; k < l.periods; k++)
        if (weight[k] > 0)
            r.centre_drift = std::max(r.centre_drift, (sum[k] / weight[k] - centre).norm());
    r.speed = path / r.duration;
    r.sigma = rig.fw().liss.sigma_max;
    r.wall_contacts = rig.wall_contacts();
    return r;
}

static xb_lissajous_params_t circle_params(double D, double v, int periods)
{
    const double A = D / 2;
    const uint16_t ticks = (uint16_t)std::lround(M_PI * D / v / XB_GENERATOR_TICK_S);
    xb_lissajous_params_t l = {};
    l.amp_x = l.amp_y = (float)A;
    l.phase = (float)(M_PI / 2);
    l.dur_x = l.dur_y = ticks;
    l.periods = (uint16_t)periods;
    return l;
}

// A circle starting at the robot: centre (-A, 0) of the start frame.
static FigureResult circle(const PoseFeed &feed, double D, double v, int periods, double x0 = 0.5)
{
    const double A = D / 2;
    const xb_lissajous_params_t l = circle_params(D, v, periods);
    const FigureResult r =
        run_figure(feed, x0, 0.0, l, [A](double x, double y) { return std::hypot(x + A, y) - A; }, Vec2(-A, 0));
    printf("circle %.0f m at %.1f m/s, %d periods, %s: radial RMS %.1f mm (max %.1f), centre drift %.1f mm, "
           "heading within %.2f deg, clock x %.3f (%.2f m/s), %.1f s, %d wall contacts\n",
           D, v, periods, feed_name(feed), r.rms * 1e3, r.worst * 1e3, r.centre_drift * 1e3, r.heading_deg,
           r.sigma, r.sigma * v, r.duration, r.wall_contacts);
    return r;
}

START_TEST(circle_1m_at_1ms)
{
    const FigureResult c = circle(with_pose_correction(), 1.0, 1.0, 10);
    ck_assert_double_le(c.rms, 0.010);
    ck_assert_double_le(c.centre_drift, 0.020);
    ck_assert_double_le(c.heading_deg, 2.0);
    ck_assert_double_ge(c.sigma, 1.0);  // at the commanded speed
    const FigureResult o = circle(odometry_only(), 1.0, 1.0, 10);
    ck_assert_double_le(o.rms, 0.010);
    ck_assert_double_le(o.heading_deg, 2.0);
}
END_TEST

START_TEST(circle_1m_at_2ms)
{
    // 8 m/s^2 centripetal, far beyond adhesion: the figure's clock is slowed
    // to what the weakest direction reaches, the path holds.
    const FigureResult c = circle(with_pose_correction(), 1.0, 2.0, 10);
    ck_assert_double_le(c.rms, 0.030);
    ck_assert_double_le(c.centre_drift, 0.020);
    ck_assert_double_le(c.heading_deg, 2.0);
    const FigureResult o = circle(odometry_only(), 1.0, 2.0, 10);
    ck_assert_double_le(o.rms, 0.030);
}
END_TEST

START_TEST(circle_2m_no_wall)
{
    // Centred on the field: the playing area leaves 1.0 m around the circle in y.
    const FigureResult c = circle(with_pose_correction(), 2.0, 1.5, 3, 1.0);
    ck_assert_int_eq(c.wall_contacts, 0);
    ck_assert_double_le(c.rms, 0.010);
    ck_assert_double_le(c.heading_deg, 2.0);
    const FigureResult o = circle(odometry_only(), 2.0, 1.5, 3, 1.0);
    ck_assert_int_eq(o.wall_contacts, 0);
}
END_TEST

// The 2:1 figure of Abb. 3.27 (a : b = 2 : 1, delta = 0): x = A sin 2t,
// y = B sin t, a figure eight; distance to it from a dense sampling.
START_TEST(figure_two_to_one)
{
    const double A = 0.4, B = 0.8, T = 5.0;  // peak speed 1.1 m/s
    xb_lissajous_params_t l = {};
    l.amp_x = (float)A;
    l.amp_y = (float)B;
    l.phase = 0.0f;
    l.dur_x = (uint16_t)std::lround(T / 2 / XB_GENERATOR_TICK_S);
    l.dur_y = (uint16_t)std::lround(T / XB_GENERATOR_TICK_S);
    l.periods = 4;
    std::vector<Vec2> curve;
    for (int i = 0; i < 4000; i++) {
        const double t = 2 * M_PI * i / 4000;
        curve.emplace_back(A * std::sin(2 * t), B * std::sin(t));
    }
    auto dist = [&curve](double x, double y) {
        double best = 1e9;
        for (const Vec2 &c : curve)
            best = std::min(best, (c - Vec2(x, y)).squaredNorm());
        return std::sqrt(best);
    };
    for (const PoseFeed &feed : {with_pose_correction(), odometry_only()}) {
        const FigureResult r = run_figure(feed, 0.0, 0.0, l, dist, Vec2(0, 0));
        printf("2:1 figure %.1f x %.1f m, %.0f s per period, 4 periods, %s: path error RMS %.1f mm (max %.1f), "
               "centre drift %.1f mm, heading within %.2f deg, %.2f m/s mean\n",
               2 * A, 2 * B, T, feed_name(feed), r.rms * 1e3, r.worst * 1e3, r.centre_drift * 1e3, r.heading_deg,
               r.speed);
        ck_assert_double_le(r.rms, 0.010);
        ck_assert_double_le(r.heading_deg, 2.0);
        if (feed.on)
            ck_assert_double_le(r.centre_drift, 0.020);
    }
}
END_TEST

struct TrackCase {
    double direction, end_phi, width;
};

// One element from rest; the end pose at rest against start (+) (L, dir, end_phi).
static void track_end(const PoseFeed &feed, int kind, double speed, const TrackCase &c, double *dist, double *dphi)
{
    MotionRig rig(feed, -0.8, -0.3, 0.4);
    const Vec3 s = rig.pose();
    xb_msg_t m = {};
    m.code = XB_CMD_TRACK;
    m.u.track.kind = (uint8_t)kind;
    m.u.track.length = 1.0f;
    m.u.track.direction = (float)c.direction;
    m.u.track.end_phi = (float)c.end_phi;
    m.u.track.width = (float)c.width;
    m.u.track.speed = (float)speed;
    rig.send(m);
    ck_assert(rig.run_until_idle(10.0, 0.5));
    const Vec3 p = rig.pose();
    const Vec2 want = s.head<2>() + Vec2(std::cos(s.z() + c.direction), std::sin(s.z() + c.direction));
    *dist = (p.head<2>() - want).norm();
    *dphi = std::fabs(std::remainder(p.z() - s.z() - c.end_phi, 2 * M_PI));
}

START_TEST(track_elements_end_where_told)
{
    const TrackCase cases[] = {{0.3, 0.8, 0.2}, {-1.2, -1.5, -0.25}, {2.5, 0.0, 0.15}};
    for (const PoseFeed &feed : {with_pose_correction(), odometry_only()}) {
        for (double speed : {1.0, 2.0}) {
            double worst = 0, worst_phi = 0, sum = 0;
            int n = 0;
            for (int kind = 0; kind < XB_TRACK_KINDS; kind++)
                for (const TrackCase &c : cases) {
                    double d, a;
                    track_end(feed, kind, speed, c, &d, &a);
                    worst = std::max(worst, d);
                    worst_phi = std::max(worst_phi, a);
                    sum += d;
                    n++;
                    ck_assert_msg(d <= 0.010 && a <= 1 * kDeg, "%s kind %d speed %.0f dir %.1f: %.1f mm %.2f deg",
                                  feed_name(feed), kind, speed, c.direction, d * 1e3, a / kDeg);
                }
            printf("track elements, 8 kinds x 3 shapes, speed %.0f, %s: end off by %.1f mm mean, %.1f mm / %.2f deg "
                   "worst\n",
                   speed, feed_name(feed), sum / n * 1e3, worst * 1e3, worst_phi / kDeg);
        }
    }
}
END_TEST

struct StepResult {
    double dir_err_deg, heading_deg, accel, reach, t_to_speed;
};

// Body velocity 2 m/s at `dir` (robot frame at the start) from rest, 1.2 s,
// the command repeated every 20 ms like the radio does.
static StepResult body_step(const PoseFeed &feed, double dir)
{
    MotionRig rig(feed, 0.0, 0.0, 0.0);  // 1.2 s leave 2 m in any direction: no wall
    const Vec3 s = rig.pose();
    const double v = 2.0;
    StepResult r = {0, 0, 0, 0, -1};
    const double t0 = rig.time();
    double t_lo = -1;
    while (rig.time() - t0 < 1.2) {
        if (rig.world().time_us() % 20000 == 0) {
            xb_msg_t m = {};
            m.code = XB_CMD_BODY_VELOCITY;
            m.u.vel.vx = (float)(v * std::cos(dir));
            m.u.vel.vy = (float)(v * std::sin(dir));
            rig.send(m);
        }
        rig.step();
        const Vec3 u = rig.velocity();
        const double speed = u.head<2>().norm();
        if (speed > 0.2) {
            const double e = std::remainder(std::atan2(u.y(), u.x()) - s.z() - dir, 2 * M_PI);
            r.dir_err_deg = std::max(r.dir_err_deg, std::fabs(e) / kDeg);
        }
        if (t_lo < 0 && speed >= 0.1 * v)
            t_lo = rig.time();
        if (r.t_to_speed < 0 && speed >= 0.9 * v) {
            r.t_to_speed = rig.time() - t0;
            r.accel = 0.8 * v / (rig.time() - t_lo);  // mean from 10 % to 90 % of the speed
        }
        r.heading_deg = std::max(r.heading_deg, std::fabs(std::remainder(rig.pose().z() - s.z(), 2 * M_PI)) / kDeg);
    }
    rc_params_t prm;
    rc_params_default(&prm);
    r.reach = rc_accel_reach(&prm, (float)std::cos(dir), (float)std::sin(dir));
    return r;
}

START_TEST(body_velocity_direction_and_acceleration)
{
    for (const PoseFeed &feed : {with_pose_correction(), odometry_only()}) {
        double worst_dir = 0, worst_heading = 0, frontal = 0, worst_share = 1e9;
        for (int d = 0; d < 360; d += 30) {
            const StepResult r = body_step(feed, d * kDeg);
            printf("body velocity 2 m/s at %3d deg, %s: direction within %.2f deg, heading within %.2f deg, "
                   "%.2f m/s^2 (10-90 %%; the robot's reach there %.2f, max_accel %.1f)\n",
                   d, feed_name(feed), r.dir_err_deg, r.heading_deg, r.accel, r.reach, 4.0);
            ck_assert_double_gt(r.t_to_speed, 0);
            worst_dir = std::max(worst_dir, r.dir_err_deg);
            worst_heading = std::max(worst_heading, r.heading_deg);
            if (d == 0)
                frontal = r.accel;
            worst_share = std::min(worst_share, r.accel / std::min(r.reach, 4.0));
        }
        printf("body velocity, %s: direction within %.2f deg, heading within %.2f deg, frontal %.2f m/s^2, "
               "elsewhere at least %.0f %% of the reach\n",
               feed_name(feed), worst_dir, worst_heading, frontal, 100 * worst_share);
        ck_assert_double_le(worst_dir, 2.0);
        ck_assert_double_le(worst_heading, 2.0);
        ck_assert_double_ge(frontal, 4.0);  // the thesis's target, > 4 m/s^2 frontal
        // Elsewhere what the adhesion allows, less the ramp's margin for the
        // feedback and the rollers' drag across the wheels (0.8 m/s^2 sideways at 2 m/s).
        ck_assert_double_ge(worst_share, 0.75);
    }
}
END_TEST

int main(void)
{
    // Each test drives 20-50 s of simulated time, about a second here.
    return run_tests_timeout("sim_motion", 60.0, circle_1m_at_1ms, circle_1m_at_2ms, circle_2m_no_wall,
                             figure_two_to_one, track_elements_end_where_told,
                             body_velocity_direction_and_acceleration);
}
