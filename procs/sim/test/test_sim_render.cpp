/* The FRAME the sim publishes: every jersey marker of every robot has its
 * colour (team; green = 1 / white = 0 per ID bit) and its centre within
 * 1 px of where the camera model projects it from the simulator's exact
 * state at the frame time, with the robots driving (motion blur on). */
#include <cmath>

#include "jersey_layout.h"
#include "runner.h"
#include "sim_test_util.h"

using namespace sim;

enum Colour { WHITE, GREEN, YELLOW, BLUE };

static bool is(Colour c, const uint8_t *p)
{
    const int r = p[0], g = p[1], b = p[2];
    switch (c) {
    case WHITE: return r > 170 && g > 170 && b > 170;
    case GREEN: return g > 130 && r < 130 && b < 140 && g > r + 60;
    case YELLOW: return r > 160 && g > 150 && b < 130;
    case BLUE: return b > 150 && r < 120 && g < 150;
    }
    return false;
}

struct Centroid {
    double u, v;
    int n;
};

static Centroid centroid(const xb::frame_t &f, double u, double v, double rad, Colour c)
{
    Centroid out = {0, 0, 0};
    for (int y = (int)std::floor(v - rad); y <= (int)std::ceil(v + rad); y++)
        for (int x = (int)std::floor(u - rad); x <= (int)std::ceil(u + rad); x++) {
            if (x < 0 || y < 0 || x >= f.width || y >= f.height || std::hypot(x - u, y - v) > rad)
                continue;
            if (is(c, &f.data[(size_t)y * f.stride + 3 * x])) {
                out.u += x;
                out.v += y;
                out.n++;
            }
        }
    if (out.n) {
        out.u /= out.n;
        out.v /= out.n;
    }
    return out;
}

struct FrameAndTruth : Sink {
    Runner *runner = nullptr;
    xb::frame_t image;
    xb::sim_truth_t truth{};
    bool have = false;
    void frame(const xb::frame_t &f) override
    {
        image = f;
        truth = runner->make_truth();  // the state the frame was rendered from
        have = true;
    }
};

START_TEST(markers_match_truth)
{
    Scenario sc;
    std::string err;
    ck_assert_msg(load_scenario(std::string(xb_config_dir()) + "/scenarios/default.cfg", &sc, &err) == 0, "%s",
                  err.c_str());
    xb_camera_model_t cam;
    xb_camera_overhead(&cam, sc.camera.width, sc.camera.height, sc.camera.height_above_field, &sc.field);
    RunnerOptions ro;
    ro.render = true;
    Runner r(sc, ro, cam);
    ck_assert_str_eq(r.render_error().c_str(), "");
    for (int i = 0; i < r.world().num_robots(); i++)  // drive: motion blur in the frame
        r.world().robot(i).drive = Drive::VOLTAGE, r.world().robot(i).voltage = Vec3(3, 3, 0.3 * (i % 3 - 1));
    FrameAndTruth sink;
    sink.runner = &r;
    r.advance(400000, sink);
    ck_assert(sink.have);
    const xb::frame_t &f = sink.image;
    ck_assert_int_eq(f.size, 768 * 576 * 3);
    ck_assert_int_eq(f.utime, sink.truth.utime);
    double worst = 0, fastest = 0;
    int markers = 0;
    for (const auto &rb : sink.truth.robots) {
        fastest = std::fmax(fastest, std::hypot(rb.vx, rb.vy));
        const double c = std::cos(rb.phi), s = std::sin(rb.phi);
        for (int k = -1; k < 4; k++) {
            const double lx = k < 0 ? 0 : XB_BIT_MARKER_POS[k][0], ly = k < 0 ? 0 : XB_BIT_MARKER_POS[k][1];
            const double rad_m = k < 0 ? XB_TEAM_MARKER_RADIUS : XB_BIT_MARKER_RADIUS;
            const Colour want = k < 0 ? (rb.team ? BLUE : YELLOW) : ((rb.id >> k) & 1 ? GREEN : WHITE);
            double u, v, ue, ve;
            xb_camera_project(&cam, rb.x + c * lx - s * ly, rb.y + s * lx + c * ly, XB_ROBOT_TOP, &u, &v);
            xb_camera_project(&cam, rb.x + c * lx - s * ly + rad_m, rb.y + s * lx + c * ly, XB_ROBOT_TOP, &ue, &ve);
            const double rad_px = std::hypot(ue - u, ve - v);
            const Centroid m = centroid(f, u, v, rad_px + 3, want);
            ck_assert_msg(m.n > 0.5 * M_PI * rad_px * rad_px, "robot %d/%d marker %d: %d pixels of the colour",
                          rb.team, rb.id, k, m.n);
            const double e = std::hypot(m.u - u, m.v - v);
            ck_assert_msg(e < 1.0, "robot %d/%d marker %d: centre %.2f px off", rb.team, rb.id, k, e);
            worst = std::fmax(worst, e);
            markers++;
        }
    }
    printf("FRAME at t = %.3f s: %d markers of %zu robots (up to %.2f m/s), worst centre %.2f px\n",
           (f.utime - ro.epoch_us) * 1e-6, markers, sink.truth.robots.size(), fastest, worst);
    ck_assert_double_gt(fastest, 0.5);
}
END_TEST

int main(void) { return run_tests("sim_render", markers_match_truth); }
