/* vision-capture (§4.6.1): publishes FRAME from a V4L2 camera, a video file
 * or a directory of images.  A capture thread fills the 3-buffer ring
 * (capture_ring.hpp) at the source rate or --fps; the LCM loop publishes
 * the newest frame when the thread signals it (eventfd), so capture never
 * waits on publishing or on anyone's processing. */
#include <getopt.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

#include "capture_ring.hpp"
#include "capture_source.hpp"
#include "xb_frame_t.h"
#include "xb_opt.h"
#include "xb_proc.h"

namespace {
struct Options {
    xbv::CaptureSource::Kind kind = xbv::CaptureSource::DEVICE;
    std::string source, url, channel = "FRAME";
    double fps = 0;
    long count = 0;
    int camera_id = 0;
    bool loop = false;
};

void usage(FILE *f)
{
    fprintf(f, "usage: vision-capture (--device N|PATH | --video FILE | --images DIR) [options]\n"
               "Publishes camera frames (BGR8) on FRAME.\n"
               "  --device N|PATH   V4L2 camera (index or /dev/videoN)\n"
               "  --video FILE      a video file\n"
               "  --images DIR      the images of a directory, in name order\n"
               "  --fps F           frame rate (default: the source's; images 50)\n"
               "  --loop            start a file or directory again at its end\n"
               "  --count N         stop after N frames\n"
               "  --camera-id N     camera id in FRAME (default 0)\n"
               "  --channel CH      output channel (default FRAME)\n"
               "  --lcm-url URL     LCM provider (default $LCM_DEFAULT_URL)\n"
               "  --help\n");
}

int parse(int argc, char **argv, Options &o)
{
    static const struct option longopts[] = {
        {"device", required_argument, 0, 'd'}, {"video", required_argument, 0, 'v'},
        {"images", required_argument, 0, 'i'}, {"fps", required_argument, 0, 'f'},
        {"loop", no_argument, 0, 'l'},         {"count", required_argument, 0, 'n'},
        {"camera-id", required_argument, 0, 'c'}, {"channel", required_argument, 0, 'C'},
        {"lcm-url", required_argument, 0, 'u'}, {"help", no_argument, 0, 'h'},
        {0, 0, 0, 0}};
    int sources = 0;
    for (int c; (c = getopt_long(argc, argv, "", longopts, nullptr)) != -1;) {
        switch (c) {
        case 'd': o.kind = xbv::CaptureSource::DEVICE, o.source = optarg, sources++; break;
        case 'v': o.kind = xbv::CaptureSource::VIDEO, o.source = optarg, sources++; break;
        case 'i': o.kind = xbv::CaptureSource::IMAGES, o.source = optarg, sources++; break;
        case 'f':
            if (xb_opt_double("vision-capture", "--fps", optarg, 0, 1000, &o.fps))
                return 1;
            break;
        case 'l': o.loop = true; break;
        case 'n':
            if (xb_opt_long("vision-capture", "--count", optarg, 0, LONG_MAX, &o.count))
                return 1;
            break;
        case 'c':
            if (xb_opt_int("vision-capture", "--camera-id", optarg, 0, 32767, &o.camera_id))
                return 1;
            break;
        case 'C': o.channel = optarg; break;
        case 'u': o.url = optarg; break;
        case 'h': usage(stdout); exit(0);
        default: usage(stderr); return 2;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "vision-capture: unexpected argument '%s'\n", argv[optind]);
        return 1;
    }
    if (sources != 1) {
        usage(stderr);
        return 2;
    }
    return 0;
}

int64_t mono_us()
{
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

struct Capture {
    xb_proc_t proc;
    Options opt;
    xbv::CaptureSource src;
    xbv::CaptureRing ring;
    int efd = -1;
    std::atomic<bool> done{false}, quit{false};
    std::mutex err_mu;
    std::string pending_err; /* a read error of the thread, reported by the loop */
    int64_t seq = 0, published = 0;
};

/* The capture thread: read, commit, signal; paced for files and directories. */
void capture_loop(Capture *c)
{
    double fps = c->opt.fps > 0 ? c->opt.fps : (c->src.live() ? 0 : (c->src.rate() > 0 ? c->src.rate() : 50.0));
    int64_t period = fps > 0 ? (int64_t)std::llround(1e6 / fps) : 0, next = mono_us(), index = 0;
    while (!c->quit.load()) {
        xbv::CapturedFrame &f = c->ring.back();
        std::string err;
        if (!c->src.read(f.bgr, err)) {
            if (!err.empty()) {
                std::lock_guard<std::mutex> lock(c->err_mu);
                c->pending_err = err;
            } else if (c->opt.loop && c->src.rewind()) {
                continue;
            } else {
                break; /* end of the file or directory */
            }
            if (!c->src.live() && !err.empty())
                continue; /* skip an undecodable image */
        } else {
            f.mono_us = mono_us();
            f.index = index++;
            if (f.index == 0)
                next = f.mono_us; /* the schedule starts at the first frame, not at a slow open */
            c->ring.commit();
        }
        uint64_t one = 1;
        if (write(c->efd, &one, sizeof one) < 0)
            break;
        if (period) {
            next += period;
            int64_t wait = next - mono_us();
            if (wait > 0)
                std::this_thread::sleep_for(std::chrono::microseconds(wait));
            else
                next = mono_us();
        }
    }
    c->done.store(true);
    uint64_t one = 1;
    (void)!write(c->efd, &one, sizeof one);
}

void publish(Capture *c, const xbv::CapturedFrame &f)
{
    const cv::Mat &m = f.bgr;
    xb_frame_t msg{};
    /* Monotonic capture time -> wall-clock utime, so a clock step cannot reorder frames. */
    msg.utime = xb_now_utime() - (mono_us() - f.mono_us);
    msg.seq = c->seq++;
    msg.camera_id = (int16_t)c->opt.camera_id;
    msg.width = m.cols;
    msg.height = m.rows;
    msg.stride = (int32_t)m.step;
    msg.pixel_format = XB_FRAME_T_PIXEL_BGR8;
    msg.size = (int32_t)(m.step * m.rows);
    msg.data = m.data;
    xb_frame_t_publish(c->proc.lcm, c->opt.channel.c_str(), &msg);
    c->proc.messages_out++;
    c->published++;
}

void on_signal(void *ctx, int fd)
{
    Capture *c = static_cast<Capture *>(ctx);
    uint64_t n;
    if (read(fd, &n, sizeof n) < 0)
        return;
    {
        std::lock_guard<std::mutex> lock(c->err_mu);
        if (!c->pending_err.empty()) {
            xb_proc_bad_input(&c->proc, "%s", c->pending_err.c_str());
            c->pending_err.clear();
        }
    }
    if (const xbv::CapturedFrame *f = c->ring.take())
        if (!c->opt.count || c->published < c->opt.count)
            publish(c, *f);
    if (c->done.load() || (c->opt.count && c->published >= c->opt.count))
        xb_proc_stop();
}
} // namespace

int main(int argc, char **argv)
{
    Capture c;
    if (int bad = parse(argc, argv, c.opt))
        return bad;
    std::string err;
    if (!c.src.open(c.opt.kind, c.opt.source, err)) {
        fprintf(stderr, "vision-capture: %s\n", err.c_str());
        return 1;
    }
    if (xb_proc_init(&c.proc, "vision-capture", c.opt.url.empty() ? nullptr : c.opt.url.c_str()))
        return 1;
    c.efd = eventfd(0, EFD_CLOEXEC);
    if (c.efd < 0) {
        perror("vision-capture: eventfd");
        return 1;
    }
    xb_proc_watch_fd(&c.proc, c.efd, on_signal, &c);
    std::thread t(capture_loop, &c);
    int rc = xb_proc_run(&c.proc);
    c.quit.store(true);
    t.join();
    if (c.ring.dropped())
        fprintf(stderr, "vision-capture: %lld frames dropped (the publisher was behind)\n", (long long)c.ring.dropped());
    xb_proc_publish_status(&c.proc, xb_now_utime());
    xb_proc_destroy(&c.proc);
    close(c.efd);
    return rc ? 1 : 0;
}
