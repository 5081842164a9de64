/* vision-capture (§4.6.1): publishes FRAME from a V4L2 camera, a video file
 * or a directory of images.  A capture thread fills the 3-buffer ring
 * (capture_ring.hpp) at the source rate or --fps; the LCM loop publishes
 * the newest frame when the thread signals it (eventfd), so capture never
 * waits on publishing or on anyone's processing. */
#include <getopt.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "capture_thread.hpp"
#include "xb_msg_types.h"
#include "xb_opt.h"
#include "xb_proc.h"

namespace {
struct Options {
    xbv::CaptureSource::Kind kind = xbv::CaptureSource::DEVICE;
    std::string source, url, channel = "FRAME";
    double fps = 0;
    long count = 0;
    int camera_id = 0, preload = 0;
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
               "  --preload K       images: decode them all at start, K copies each in memory (benchmarks)\n"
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
        {"preload", required_argument, 0, 'p'},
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
        case 'p':
            if (xb_opt_int("vision-capture", "--preload", optarg, 0, 1000, &o.preload))
                return 1;
            break;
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
    if (sources != 1 || (o.preload && o.kind != xbv::CaptureSource::IMAGES)) {
        usage(stderr);
        return 2;
    }
    return 0;
}

struct Capture {
    xb_proc_t proc;
    Options opt;
    xbv::CaptureThread cap;
    int64_t seq = 0, published = 0;
};

void publish(Capture *c, const xbv::CapturedFrame &f)
{
    xb_frame_t msg = xbv::frame_message(f, c->opt.camera_id, xb_now_utime());
    msg.seq = c->seq++;
    xb_proc_publish(&c->proc, c->opt.channel.c_str(), XB_MSG(frame_t), &msg);
    c->published++;
}

void on_signal(void *ctx, int)
{
    Capture *c = static_cast<Capture *>(ctx);
    std::string err;
    const xbv::CapturedFrame *f = c->cap.take(err);
    if (!err.empty())
        xb_proc_bad_input(&c->proc, "%s", err.c_str());
    if (f && (!c->opt.count || c->published < c->opt.count))
        publish(c, *f);
    if (c->cap.done() || (c->opt.count && c->published >= c->opt.count))
        xb_proc_stop();
}
} // namespace

int main(int argc, char **argv)
{
    Capture c;
    if (int bad = parse(argc, argv, c.opt))
        return bad;
    std::string err;
    xbv::CaptureOptions co;
    co.kind = c.opt.kind;
    co.source = c.opt.source;
    co.fps = c.opt.fps;
    co.loop = c.opt.loop;
    co.preload = c.opt.preload;
    if (!c.cap.start(co, err)) {
        fprintf(stderr, "vision-capture: %s\n", err.c_str());
        return 1;
    }
    if (xb_proc_init(&c.proc, "vision-capture", c.opt.url.empty() ? nullptr : c.opt.url.c_str()))
        return 1;
    xb_proc_watch_fd(&c.proc, c.cap.fd(), on_signal, &c);
    int rc = xb_proc_run(&c.proc);
    c.cap.stop();
    if (c.cap.dropped())
        fprintf(stderr, "vision-capture: %lld frames dropped (the publisher was behind)\n", (long long)c.cap.dropped());
    xb_proc_publish_status(&c.proc, xb_now_utime());
    xb_proc_destroy(&c.proc);
    return rc ? 1 : 0;
}
