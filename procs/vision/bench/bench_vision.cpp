/* make bench: classify + segment + jersey (+ ball) per frame, single thread,
 * at 768x576 and 1920x1200 with 16 robots and a ball, against two
 * baselines measured in the same run: one memcpy of the frame, and an
 * OpenCV reference (cv::LUT quantisation, the class image, then
 * cv::connectedComponentsWithStats per class).  Frames come from a pool
 * larger than the last-level cache, each used once per pass, so every frame
 * arrives in memory the cache has not seen recently.  memcpy and the
 * pipeline each have a pool of their own and take turns frame by frame
 * (three passes), so a change in the machine's load hits both alike; times
 * are the thread's CPU time (a preempted frame does not count the other
 * job's time) and, beside them, wall time. */
#include <opencv2/imgproc.hpp>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include "../test/scenes.hpp"
#include "../xbv_frame_view.h"
#include "xb_msg_types.h"

using namespace xbv_test;
using Clock = std::chrono::steady_clock;

namespace {
size_t llc_bytes()
{
    std::ifstream f("/sys/devices/system/cpu/cpu0/cache/index3/size");
    size_t kb = 0;
    if (f >> kb)
        return kb * 1024;
    return 64u << 20;
}

struct Stats {
    double median, p95, mean;
};

Stats stats(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    double sum = 0;
    for (double x : v)
        sum += x;
    return {v[v.size() / 2], v[std::min(v.size() - 1, (size_t)(0.95 * (v.size() - 1) + 0.5))], sum / v.size()};
}

double thread_cpu_ms()
{
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct Times {
    std::vector<double> cpu, wall; /* ms per call */
};

template <class F> void time_each(size_t first, size_t count, size_t pool, Times &t, F f)
{
    for (size_t k = 0; k < count; k++) {
        size_t i = (first + k) % pool;
        auto w0 = Clock::now();
        double c0 = thread_cpu_ms();
        f(i);
        t.cpu.push_back(thread_cpu_ms() - c0);
        t.wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - w0).count());
    }
}

/* The OpenCV reference: quantise with cv::LUT, gather the class image, one
 * connectedComponentsWithStats (4-connectivity) per segmented class. */
int opencv_reference(const cv::Mat &rgb, const xbv_lut_t &lut, uint32_t mask, cv::Mat &q, cv::Mat &cls)
{
    static const cv::Mat quant = [] {
        cv::Mat t(1, 256, CV_8U);
        for (int i = 0; i < 256; i++)
            t.at<uint8_t>(i) = (uint8_t)(i >> 3);
        return t;
    }();
    cv::LUT(rgb, quant, q);
    cls.create(rgb.size(), CV_8U);
    for (int y = 0; y < rgb.rows; y++) {
        const uint8_t *p = q.ptr<uint8_t>(y);
        uint8_t *o = cls.ptr<uint8_t>(y);
        for (int x = 0; x < rgb.cols; x++, p += 3)
            o[x] = lut.table[(p[0] << 10) | (p[1] << 5) | p[2]];
    }
    int n = 0;
    cv::Mat labels, st, cents;
    for (int c = 0; c < 7; c++)
        if (mask & (1u << c))
            n += cv::connectedComponentsWithStats(cls == c, labels, st, cents, 4, CV_32S) - 1;
    return n;
}

void bench_size(int w, int h, xbv::Space space)
{
    World world(w, h);
    xbv_lut_t lut = teach_rendered(world, 2, 3, xbv::default_params(space));
    xbv_lut_t lut_ref;
    xbv_lut_init(&lut_ref, lut.bits);
    std::memcpy(lut_ref.table, lut.table, lut.size);
    xbv::PipelineOptions opt;
    xbv::Pipeline pipe(world.cam, lut, opt);
    size_t frame = (size_t)w * h * 3;
    size_t pool = std::max<size_t>(24, (size_t)(1.3 * llc_bytes()) / frame + 1);
    std::vector<std::vector<uint8_t>> distinct;
    std::mt19937 rng(1234);
    for (int k = 0; k < 16; k++)
        distinct.push_back(world.render(random_scene(rng, 8, 0.0, 3.0, true)));
    std::vector<uint8_t *> frames(pool), copy_src(pool); /* the pipeline's pool, memcpy's pool */
    for (size_t i = 0; i < pool; i++) {
        frames[i] = static_cast<uint8_t *>(aligned_alloc(64, frame));
        copy_src[i] = static_cast<uint8_t *>(aligned_alloc(64, frame));
        std::memcpy(frames[i], distinct[i % distinct.size()].data(), frame);
        std::memcpy(copy_src[i], distinct[i % distinct.size()].data(), frame);
    }
    std::vector<uint8_t> dst(frame);
    Times t_copy, t_ours, t_cached;
    long robots = 0, balls = 0;
    auto ours = [&](const uint8_t *img) {
        pipe.reset_tracking();
        const xbv::Result &r = pipe.process_rgb(img, (size_t)w * 3, XBV_RGB);
        robots += (long)r.robots.size();
        balls += r.has_ball;
    };
    for (size_t k = 0; k < 3 * pool; k++) {
        time_each(k, 1, pool, t_copy, [&](size_t i) { std::memcpy(dst.data(), copy_src[i], frame); });
        time_each(k, 1, pool, t_ours, [&](size_t i) { ours(frames[i]); });
    }
    time_each(0, 50, pool, t_cached, [&](size_t) { ours(distinct[0].data()); });
    cv::Mat q, cls;
    long comps = 0;
    Times t_ref;
    size_t nref = std::min<size_t>(pool / 4, w > 1000 ? 10 : 30);
    time_each(0, nref, pool, t_ref, [&](size_t i) {
        comps += opencv_reference(cv::Mat(h, w, CV_8UC3, frames[i]), lut_ref, opt.class_mask, q, cls);
    });
    Stats c = stats(t_copy.cpu), o = stats(t_ours.cpu), r = stats(t_ref.cpu), cw = stats(t_copy.wall),
          ow = stats(t_ours.wall), k = stats(t_cached.cpu);
    printf("%dx%d, 16 robots + ball, %s LUT, two pools of %zu frames (%.0f MB each > LLC %.0f MB), single thread, "
           "3 passes\n",
           w, h, space == xbv::Space::RGB ? "thesis RGB" : "chroma", pool, pool * frame / 1e6, llc_bytes() / 1e6);
    printf("  memcpy of one frame           cpu median %7.3f ms  p95 %7.3f ms   wall median %7.3f ms\n", c.median,
           c.p95, cw.median);
    printf("  classify+segment+jersey+ball  cpu median %7.3f ms  p95 %7.3f ms   wall median %7.3f ms  %6.0f fps"
           "  = %.2fx memcpy (goal <= %.1fx)\n",
           o.median, o.p95, ow.median, 1000.0 / o.mean, o.median / c.median, w > 1000 ? 1.2 : 1.5);
    printf("  the same on one frame in cache cpu median %7.3f ms (the compute alone)\n", k.median);
    printf("  OpenCV reference (%zu frames)  cpu median %7.3f ms  p95 %7.3f ms  %6.0f fps  = %.0fx memcpy\n", nref,
           r.median, r.p95, 1000.0 / r.mean, r.median / c.median);
    printf("  found per frame: %.2f robots, %.2f balls; OpenCV components per frame %.0f\n",
           (double)robots / (3 * pool + 50), (double)balls / (3 * pool + 50), (double)comps / nref);
    for (size_t i = 0; i < pool; i++) {
        free(frames[i]);
        free(copy_src[i]);
    }
    xbv_lut_free(&lut_ref);
}
} // namespace

/* FRAME received over LCM at 1920x1200: the generated decoder's copy of
 * the pixels (checked first, as the harness does) and the pipeline on that
 * copy, against the pipeline on the encoded bytes in place
 * (xbv_frame_view.h); each from a pool of encoded frames larger than the
 * cache, taking turns. */
void bench_frame_decode(int w, int h)
{
    World world(w, h);
    xbv::Pipeline pipe(world.cam, teach_rendered(world, 2, 3), xbv::PipelineOptions{});
    std::mt19937 rng(99);
    std::vector<uint8_t> img = world.render(random_scene(rng, 8, 0.0, 3.0, true));
    xb_frame_t f = rgb_frame(world, img, 1);
    size_t n = (size_t)xb_frame_t_encoded_size(&f), pool = std::max<size_t>(8, (size_t)(1.3 * llc_bytes()) / n + 1);
    std::vector<std::vector<uint8_t>> copy_pool(pool, std::vector<uint8_t>(n)), view_pool(pool, std::vector<uint8_t>(n));
    for (size_t i = 0; i < pool; i++) {
        xb_frame_t_encode(copy_pool[i].data(), 0, (int)n, &f);
        xb_frame_t_encode(view_pool[i].data(), 0, (int)n, &f);
    }
    Times t_copy, t_view;
    long robots = 0;
    std::string err;
    for (size_t k = 0; k < 2 * pool; k++) {
        time_each(k, 1, pool, t_copy, [&](size_t i) {
            xb_frame_t d;
            char why[128];
            if (xb_msg_decode(XB_MSG(frame_t), copy_pool[i].data(), (int)n, &d, why, sizeof why) == 0) {
                robots += pipe.process_frame(d, err) ? (long)pipe.result().robots.size() : 0;
                xb_msg_free(XB_MSG(frame_t), &d);
            }
        });
        time_each(k, 1, pool, t_view, [&](size_t i) {
            xb_frame_t v;
            const char *why;
            if (xbv_frame_view(view_pool[i].data(), (int)n, &v, &why) == 0)
                robots += pipe.process_frame(v, err) ? (long)pipe.result().robots.size() : 0;
        });
    }
    Stats c = stats(t_copy.cpu), v = stats(t_view.cpu);
    printf("FRAME %dx%d from LCM's buffer, pool of %zu encoded frames: checked decode (copy) + pipeline cpu median %.3f ms,"
           " pipeline in place %.3f ms (%.2f robots per frame)\n",
           w, h, pool, c.median, v.median, (double)robots / (4 * pool));
}

/* The renderer the simulator publishes FRAME with: 12 robots and a ball, default blur. */
void bench_render()
{
    World world;
    std::mt19937 rng(77);
    xb_render_scene_t s = random_scene(rng, 6, 0.0, 3.0, true);
    std::vector<uint8_t> img((size_t)world.cam.width * world.cam.height * 3);
    Times t;
    time_each(0, 100, 100, t, [&](size_t) {
        advance(s, 0.02, world.field);
        xb_renderer_render(world.renderer, &s, img.data(), (size_t)world.cam.width * 3);
    });
    Stats r = stats(t.cpu);
    printf("renderer %dx%d, 12 robots + ball, 8 sub-frames: cpu median %.3f ms  p95 %.3f ms (50 fps needs < 20 ms)\n",
           world.cam.width, world.cam.height, r.median, r.p95);
}

int main()
{
    bench_render();
    /* The speed depends on the LUT (how much of the carpet the classifier's NONE box holds): both methods. */
    for (xbv::Space sp : {xbv::Space::CHROMA, xbv::Space::RGB}) {
        bench_size(768, 576, sp);
        bench_size(1920, 1200, sp);
    }
    bench_frame_decode(1920, 1200);
    return 0;
}
