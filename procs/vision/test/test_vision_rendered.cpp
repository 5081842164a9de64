/* The vision on rendered frames (issue 5, first "must show"): colours
 * taught from rendered frames, then sequences of 50 fps frames with 8
 * robots of each team at random poses, speeds and turn rates, default
 * motion blur (1/120 s).  Per speed band it prints and asserts the share
 * of robot-frames found with the right team and ID, the position and
 * orientation errors against the true mid-exposure pose, and that no robot
 * is reported that is not there. */
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "../../sim/render/jersey_layout.h"
#include "scenes.hpp"
#include "scoring.hpp"
/* check.h last: it defines a macro named fail. */
#include "../../sim/render/test/check_main.hpp"

using namespace xbv_test;

namespace {
Figures run_band(const World &w, const xbv_lut_t &lut_src, double vmin, double vmax, int sequences, int frames,
                 unsigned seed)
{
    xbv_lut_t lut;
    xbv_lut_init(&lut, lut_src.bits);
    std::copy(lut_src.table, lut_src.table + lut.size, lut.table);
    xbv::Pipeline pipe(w.cam, lut, xbv::PipelineOptions{});
    std::mt19937 rng(seed);
    Figures f;
    for (int q = 0; q < sequences; q++) {
        xb_render_scene_t s = random_scene(rng, 8, vmin, vmax, true);
        pipe.reset_tracking();
        for (int k = 0; k < frames; k++, advance(s, 0.02, w.field)) {
            std::vector<uint8_t> img = w.render(s);
            const xbv::Result &res = pipe.process_rgb(img.data(), (size_t)w.cam.width * 3, XBV_RGB);
            if (!overlapping(s))
                score(s, res.robots, f);
        }
    }
    return f;
}

void report(const char *band, const Figures &f)
{
    printf("%s: %ld robot-frames, found with right team+ID %.3f %% (%ld reconstructed), false robots %ld\n", band,
           f.robot_frames, 100.0 * f.found / f.robot_frames, f.reconstructed, f.false_robots);
    printf("%s: position error median %.2f mm p95 %.2f mm; orientation error median %.2f deg p95 %.2f deg\n", band,
           quantile(f.pos_err, 0.5), quantile(f.pos_err, 0.95), quantile(f.ang_err, 0.5), quantile(f.ang_err, 0.95));
}

void assert_accuracy(const Figures &f, double min_rate)
{
    ck_assert_msg(f.found >= min_rate * f.robot_frames, "found %ld of %ld", f.found, f.robot_frames);
    ck_assert_int_eq(f.false_robots, 0);
    ck_assert_msg(quantile(f.pos_err, 0.5) <= 5.0, "position median %.2f mm", quantile(f.pos_err, 0.5));
    ck_assert_msg(quantile(f.pos_err, 0.95) <= 10.0, "position p95 %.2f mm", quantile(f.pos_err, 0.95));
    ck_assert_msg(quantile(f.ang_err, 0.5) <= 1.0, "orientation median %.2f deg", quantile(f.ang_err, 0.5));
    ck_assert_msg(quantile(f.ang_err, 0.95) <= 3.0, "orientation p95 %.2f deg", quantile(f.ang_err, 0.95));
}

World *g_world;
xbv_lut_t g_lut;

void setup()
{
    g_world = new World();
    g_lut = teach_rendered(*g_world, 4, 1);
}
void teardown()
{
    xbv_lut_free(&g_lut);
    delete g_world;
}
} // namespace

START_TEST(up_to_2_mps)
{
    Figures f = run_band(*g_world, g_lut, 0.0, 2.0, 12, 25, 21);
    report("0-2 m/s", f);
    assert_accuracy(f, 0.999);
}
END_TEST

START_TEST(from_2_to_4_mps)
{
    Figures f = run_band(*g_world, g_lut, 2.0, 4.0, 12, 25, 22);
    report("2-4 m/s", f);
    assert_accuracy(f, 0.99);
}
END_TEST

/* A camera with barrel distortion and a 2 degree tilt: the calibration path
 * (undistortion grid, rotated rays) keeps the same accuracy. */
START_TEST(distorted_tilted_camera)
{
    World w(0, 0, -0.12, 0.035);
    xbv_lut_t lut = teach_rendered(w, 3, 9);
    Figures f = run_band(w, lut, 0.0, 2.0, 6, 15, 23);
    report("0-2 m/s, k1 -0.12, tilt 2 deg", f);
    assert_accuracy(f, 0.999);
    xbv_lut_free(&lut);
}
END_TEST

/* The 1920x1200 camera option, all speeds up to 4 m/s. */
START_TEST(camera_1920x1200)
{
    World w(1920, 1200);
    xbv_lut_t lut = teach_rendered(w, 2, 10);
    Figures f = run_band(w, lut, 0.0, 4.0, 4, 10, 24);
    report("1920x1200, 0-4 m/s", f);
    assert_accuracy(f, 0.99);
    xbv_lut_free(&lut);
}
END_TEST

START_TEST(empty_field_has_no_robots)
{
    xb_render_scene_t s{};
    s.seed = 5;
    xbv_lut_t lut;
    xbv_lut_init(&lut, g_lut.bits);
    std::copy(g_lut.table, g_lut.table + lut.size, lut.table);
    xbv::Pipeline pipe(g_world->cam, lut, xbv::PipelineOptions{});
    std::vector<uint8_t> img = g_world->render(s);
    const xbv::Result &res = pipe.process_rgb(img.data(), (size_t)g_world->cam.width * 3, XBV_RGB);
    ck_assert_int_eq((int)res.robots.size(), 0);
    ck_assert(!res.has_ball);
}
END_TEST

int main(void)
{
    XbCheckOptions o;
    o.timeout = 120;
    o.nofork = true;
    o.setup = setup;
    o.teardown = teardown;
    return xb_check_main("vision_rendered", {up_to_2_mps, from_2_to_4_mps, distorted_tilted_camera, camera_1920x1200, empty_field_has_no_robots}, o);
}
