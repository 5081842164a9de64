/* vision's online refinement (vision_loop.hpp) and the capture buffers
 * (capture_ring.hpp).  The loop runs on rendered frames under the uneven
 * light of the lighting test (+-30 % ramp, +-15 % tint), colours taught from
 * one click per class, LCM in process (memq://): the LUT is rebuilt every
 * refine period of frame time, written out, and the robots found with the
 * right team and ID go up to the refined level; time running backwards
 * restarts the schedule.  The queue hands frames out in order and drops
 * only when the consumer is behind by all its buffers; the ring hands out
 * the newest. */
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "../../sim/render/jersey_layout.h"
#include "../capture_ring.hpp"
#include "../vision_loop.hpp"
#include "scenes.hpp"
#include "scoring.hpp"
/* check.h last: it defines a macro named fail. */
#include "../../sim/render/test/check_main.hpp"

using namespace xbv_test;

START_TEST(online_refinement_follows_the_light)
{
    World w(768, 576, 0, 0, 0.30, 0.15);
    xb_render_scene_t ts = teaching_scene();
    std::vector<uint8_t> timg = w.render(ts);
    xbv::Teacher teacher;
    teacher.add(cv::Mat(w.cam.height, w.cam.width, CV_8UC3, timg.data()), clicks(w, ts));
    xbv::ColourModel taught = teacher.model(xbv::default_params(xbv::Space::CHROMA));
    xbv_lut_t lut;
    ck_assert_int_eq(xbv_lut_init(&lut, 5), 0);
    taught.build_lut(&lut);

    xb_proc_t proc;
    ck_assert_int_eq(xb_proc_init(&proc, "vision-test", "memq://"), 0);
    xbv::VisionOutputs out;
    std::string prefix = "/tmp/xbv-online-" + std::to_string(getpid());
    {
        xbv::VisionLoop loop(&proc, std::make_unique<xbv::Pipeline>(w.cam, lut, xbv::PipelineOptions{}), out);
        loop.enable_refine(taught, xbv::OnlineRefine{0.5, 0, prefix});
        std::mt19937 rng(77);
        Figures first, last;
        int64_t utime = 1700000000000000;
        const int seconds = 4;
        for (int q = 0; q < 2 * seconds; q++) { /* sequences of 25 frames at 50 Hz: 0.5 s each */
            xb_render_scene_t s = random_scene(rng, 8, 0.0, 3.0, false);
            for (int k = 0; k < 25; k++, advance(s, 0.02, w.field), utime += 20000) {
                std::vector<uint8_t> img = w.render(s);
                xb_frame_t f = rgb_frame(w, img, utime);
                std::string err;
                ck_assert_msg(loop.frame(f, err), "%s", err.c_str());
                /* the result the loop published on DETECTIONS */
                score(s, loop.result().robots, q < 2 ? first : last, 0.2);
            }
        }
        printf("online refinement, one rebuild per 0.5 s of frames: %ld rebuilds; first second %.1f %% of "
               "%ld robot-frames, last three seconds %.2f %% of %ld\n",
               loop.rebuilds(), 100 * first.rate(), first.robot_frames, 100 * last.rate(), last.robot_frames);
        ck_assert_int_eq(loop.rebuilds(), 2 * seconds - 1);
        ck_assert_msg(last.rate() >= 0.995 && last.rate() > first.rate(), "%.4f after, %.4f before", last.rate(),
                      first.rate());
        ck_assert_msg(last.false_per_frame() <= 0.01, "%.3f false robots per frame", last.false_per_frame());

        /* time running backwards (a log played again): rebuilt at once, the schedule starts anew */
        long before = loop.rebuilds();
        std::vector<uint8_t> img = w.render(random_scene(rng, 8, 0.0, 1.0, false));
        xb_frame_t f = rgb_frame(w, img, 1700000000000000);
        std::string err;
        ck_assert(loop.frame(f, err));
        ck_assert_int_eq(loop.rebuilds(), before + 1);
        f.utime += 100000; /* 0.1 s later: not due */
        ck_assert(loop.frame(f, err));
        ck_assert_int_eq(loop.rebuilds(), before + 1);
    }
    /* the files of the last rebuild load as a LUT and as statistics to refine from */
    char cerr[256];
    xbv_lut_t saved;
    ck_assert_msg(xbv_lut_load(&saved, (prefix + ".lut").c_str(), cerr, sizeof cerr) == 0, "%s", cerr);
    xbv::ColourModel m;
    std::string err;
    ck_assert_msg(m.load(prefix + ".yaml", err), "%s", err.c_str());
    ck_assert(m.params().space == xbv::Space::CHROMA && m.cls(XB_CLASS_YELLOW).n > taught.cls(XB_CLASS_YELLOW).n);
    xbv_lut_free(&saved);
    unlink((prefix + ".lut").c_str());
    unlink((prefix + ".yaml").c_str());
    xb_proc_destroy(&proc);
}
END_TEST

START_TEST(queue_in_order_ring_newest)
{
    xbv::CaptureQueue q(4);
    auto put = [](xbv::FrameBuffers &b, int64_t i) {
        b.back().index = i;
        b.commit();
    };
    ck_assert_ptr_null(q.take());
    put(q, 0);
    put(q, 1);
    const xbv::CapturedFrame *f = q.take();
    ck_assert_int_eq(f->index, 0);
    put(q, 2); /* 1 and 2 wait, 0 is held, one buffer is being filled: all four in use */
    ck_assert_int_eq(q.dropped(), 0);
    put(q, 3); /* behind by all buffers: the oldest waiting (1) makes room */
    ck_assert_int_eq(f->index, 0); /* the held frame is never overwritten */
    ck_assert_int_eq(q.dropped(), 1);
    for (int64_t want : {2, 3})
        ck_assert_int_eq(q.take()->index, want);
    ck_assert_ptr_null(q.take());

    xbv::CaptureRing r;
    for (int64_t i = 0; i < 3; i++)
        put(r, i);
    ck_assert_int_eq(r.take()->index, 2); /* the newest; 0 and 1 were overwritten */
    ck_assert_int_eq(r.dropped(), 2);
    ck_assert_ptr_null(r.take());
}
END_TEST

int main(void)
{
    XbCheckOptions o;
    o.timeout = 120;
    return xb_check_main("vision_online", {online_refinement_follows_the_light, queue_in_order_ring_newest}, o);
}
