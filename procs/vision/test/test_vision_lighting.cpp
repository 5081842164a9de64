/* Colours that hold across uneven, coloured light (issue 19).  Frames from
 * our renderer with a +-30 % brightness ramp along the diagonal on top of
 * the 15 % radial fall-off, and coloured light (warm on the left, cool on
 * the right).  The colours are taught from one clicked point per class
 * (a disc of radius 2 px) on two robots and the ball in the image centre,
 * with the thesis's RGB Mahalanobis and with the chroma model, each
 * without and with self-supervised refinement (refine.hpp) on separate
 * training sequences.  Then 0-4 m/s sequences: per variant the share of
 * robot-frames found with the right team and ID, false robots per frame,
 * and the share of marker pixels in their class, printed side by side.
 * Asserted: chroma + refinement >= 99.9 % and <= 0.01 false robots per
 * frame, at 768x576 and 1920x1200. */
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "../../sim/render/jersey_layout.h"
#include "../refine.hpp"
#include "../xbv_classify.h"
#include "scenes.hpp"
#include "scoring.hpp"
/* check.h last: it defines a macro named fail. */
#include "../../sim/render/test/check_main.hpp"

using namespace xbv_test;

namespace {
constexpr double kRamp = 0.30, kTint = 0.15;

xbv_lut_t lut_of(const xbv::ColourModel &m)
{
    xbv_lut_t lut;
    ck_assert_int_eq(xbv_lut_init(&lut, 5), 0);
    m.build_lut(&lut);
    return lut;
}

/* Online refinement on training sequences (seeds apart from the test's):
 * the vision runs with the current LUT, the refiner collects, and after
 * every sequence the LUT is rebuilt from taught + collected statistics. */
xbv::ColourModel refine(const World &w, const xbv::ColourModel &taught, int sequences, int frames, unsigned seed)
{
    xbv::Refiner ref(w.cam, taught);
    xbv::Pipeline pipe(w.cam, lut_of(taught), xbv::PipelineOptions{});
    std::mt19937 rng(seed);
    xbv::ColourModel m = taught;
    for (int q = 0; q < sequences; q++) {
        xb_render_scene_t s = random_scene(rng, 8, 0.0, 4.0, true);
        pipe.reset_tracking();
        for (int k = 0; k < frames; k++, advance(s, 0.02, w.field)) {
            std::vector<uint8_t> img = w.render(s);
            const xbv::Result &res = pipe.process_rgb(img.data(), (size_t)w.cam.width * 3, XBV_RGB);
            ref.collect(img.data(), (size_t)w.cam.width * 3, XBV_RGB, res, 20000 * (int64_t)k);
        }
        m = ref.model();
        ref.set_current(m);
        xbv_lut_t lut = lut_of(m);
        pipe.set_lut(lut);
        xbv_lut_free(&lut);
    }
    printf("  refinement: %d sequences of %d frames, %ld confident robot-frames; samples yellow %.0f blue %.0f "
           "white %.0f green %.0f orange %.0f black %.0f carpet %.0f\n",
           sequences, frames, ref.confident_robots(), ref.collected(XB_CLASS_YELLOW), ref.collected(XB_CLASS_BLUE),
           ref.collected(XB_CLASS_WHITE), ref.collected(XB_CLASS_GREEN), ref.collected(XB_CLASS_ORANGE),
           ref.collected(XB_CLASS_BLACK), ref.collected(XB_CLASS_CARPET));
    return m;
}

struct Variant {
    const char *name;
    std::unique_ptr<xbv::Pipeline> pipe;
    xbv_lut_t lut; /* a copy for the pixel statistics */
    Figures fig, fast; /* all robots; those at 2-4 m/s */
    long marker_px[7] = {}, marker_ok[7] = {};
};

/* Share of the truth marker pixels (inner 60 % discs) that the LUT puts into their class. */
void pixel_shares(const World &w, const xb_render_scene_t &s, const std::vector<uint8_t> &img, Variant &v)
{
    std::vector<uint8_t> cls((size_t)w.cam.width * w.cam.height);
    xbv_classify_image(&v.lut, img.data(), w.cam.width, w.cam.height, (size_t)w.cam.width * 3, XBV_RGB, cls.data(),
                       (size_t)w.cam.width);
    for (const xbv::Region &r : truth_regions(w, s)) {
        if (r.cls == XB_CLASS_CARPET || r.cls == XB_CLASS_BLACK || r.cls == XB_CLASS_ORANGE)
            continue;
        cv::Rect box = cv::boundingRect(r.poly) & cv::Rect(0, 0, w.cam.width, w.cam.height);
        for (int y = box.y; y < box.y + box.height; y++)
            for (int x = box.x; x < box.x + box.width; x++)
                if (cv::pointPolygonTest(r.poly, cv::Point2f((float)x, (float)y), false) >= 0) {
                    v.marker_px[r.cls]++;
                    v.marker_ok[r.cls] += cls[(size_t)y * w.cam.width + x] == r.cls;
                }
    }
}

void run_case(int width, int height, int train_seq, int test_seq, int frames, unsigned seed)
{
    World w(width, height, 0, 0, kRamp, kTint);
    xb_render_scene_t ts = teaching_scene();
    std::vector<uint8_t> timg = w.render(ts);
    xbv::Teacher teacher;
    teacher.add(cv::Mat(w.cam.height, w.cam.width, CV_8UC3, timg.data()), clicks(w, ts));
    printf("%dx%d, light ramp +-%.0f %% and tint +-%.0f %%; taught from one click per class (%zu yellow, %zu green "
           "pixels)\n",
           width, height, kRamp * 100, kTint * 100, teacher.samples(XB_CLASS_YELLOW).size(),
           teacher.samples(XB_CLASS_GREEN).size());
    std::vector<Variant> vs;
    for (xbv::Space sp : {xbv::Space::RGB, xbv::Space::CHROMA}) {
        xbv::ColourModel taught = teacher.model(xbv::default_params(sp));
        xbv::ColourModel refined = refine(w, taught, train_seq, frames, seed + 1000);
        for (int k = 0; k < 2; k++) {
            Variant v;
            v.name = sp == xbv::Space::RGB ? (k ? "rgb (eq. 4.1), refined" : "rgb (eq. 4.1), taught")
                                           : (k ? "chroma, refined" : "chroma, taught");
            v.lut = lut_of(k ? refined : taught);
            xbv_lut_t copy = lut_of(k ? refined : taught);
            v.pipe = std::make_unique<xbv::Pipeline>(w.cam, copy, xbv::PipelineOptions{});
            vs.push_back(std::move(v));
        }
    }
    std::mt19937 rng(seed);
    for (int q = 0; q < test_seq; q++) {
        xb_render_scene_t s = random_scene(rng, 8, 0.0, 4.0, true);
        for (Variant &v : vs)
            v.pipe->reset_tracking();
        for (int k = 0; k < frames; k++, advance(s, 0.02, w.field)) {
            std::vector<uint8_t> img = w.render(s);
            for (Variant &v : vs) {
                const xbv::Result &res = v.pipe->process_rgb(img.data(), (size_t)w.cam.width * 3, XBV_RGB);
                score(s, res.robots, v.fig, 0.2);
                score(s, res.robots, v.fast, 0.2, 2.0);
                if (k % 8 == 0)
                    pixel_shares(w, s, img, v);
            }
        }
    }
    printf("  %-24s %12s %9s %9s %9s %7s   marker pixels in their class: yellow, blue, white, green\n",
           "colour model", "robot-frames", "found", "2-4 m/s", "false/fr", "p95 mm");
    for (Variant &v : vs) {
        auto share = [&](int c) { return 100.0 * v.marker_ok[c] / std::max(1L, v.marker_px[c]); };
        printf("  %-24s %12ld %8.3f%% %8.3f%% %9.4f %7.2f   %5.1f%% %5.1f%% %5.1f%% %5.1f%%\n", v.name,
               v.fig.robot_frames, 100 * v.fig.rate(), 100 * v.fast.rate(), v.fig.false_per_frame(),
               quantile(v.fig.pos_err, 0.95), share(XB_CLASS_YELLOW), share(XB_CLASS_BLUE), share(XB_CLASS_WHITE),
               share(XB_CLASS_GREEN));
    }
    const Figures &best = vs[3].fig;
    /* The comparison docs/vision.md states: brightness apart helps already, refinement does the rest. */
    ck_assert_msg(vs[2].fig.rate() > vs[0].fig.rate(), "chroma taught not better than rgb taught");
    ck_assert_msg(best.rate() > vs[2].fig.rate(), "refinement did not help");
    ck_assert_msg(best.robot_frames >= 2500, "%ld robot-frames", best.robot_frames);
    ck_assert_msg(vs[3].fast.rate() >= 0.999, "chroma + refinement at 2-4 m/s found %.3f %%", 100 * vs[3].fast.rate());
    ck_assert_msg(best.rate() >= 0.999, "chroma + refinement found %.3f %%", 100 * best.rate());
    ck_assert_msg(best.false_per_frame() <= 0.01, "chroma + refinement: %.4f false robots per frame",
                  best.false_per_frame());
    ck_assert_msg(quantile(best.pos_err, 0.95) <= 10.0, "position p95 %.2f mm", quantile(best.pos_err, 0.95));
    for (Variant &v : vs)
        xbv_lut_free(&v.lut);
}
} // namespace

START_TEST(lighting_768x576) { run_case(768, 576, 8, 20, 25, 41); }
END_TEST

START_TEST(lighting_1920x1200) { run_case(1920, 1200, 4, 10, 25, 42); }
END_TEST

int main(void)
{
    XbCheckOptions o;
    o.timeout = 240;
    return xb_check_main("vision_lighting", {lighting_768x576, lighting_1920x1200}, o);
}
