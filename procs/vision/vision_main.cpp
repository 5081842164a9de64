/* vision (§4.6): frames in; classification through the LUT, line-coincidence
 * segmentation, jersey recognition, ball, pixel -> field; SEGMENTS and
 * DETECTIONS out.  Frames come from FRAME (decoded in place, no copy), or,
 * for large cameras, from a capture thread in this process (--device,
 * --video, --images; FRAME then only for viewers, --frame-rate).  With
 * --refine the colours follow the light (refine.hpp).  The work is in
 * vision_loop.hpp and pipeline.hpp; this file is options and wiring. */
#include <getopt.h>
#include <malloc.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>

#include "capture_thread.hpp"
#include "teach.hpp"
#include "vision_loop.hpp"
#include "xb_msg_types.h"
#include "xb_opt.h"
#include "xb_proc.h"
#include "xbv_frame_view.h"

namespace {
xbv::CaptureOptions default_capture()
{
    xbv::CaptureOptions c;
    c.queue = 8;
    return c;
}

struct Options {
    std::string url, lut, stats, calibration, config, frame_ch = "FRAME";
    xbv::VisionOutputs out;
    std::string classes;
    int camera_id = -1; /* FRAME mode: -1 = every camera; capture mode: the id to stamp (default 0) */
    bool refine = false;
    xbv::OnlineRefine ref;
    bool capture = false;
    xbv::CaptureOptions cap = default_capture();
    long count = 0;
};

void usage(FILE *f)
{
    fprintf(f,
            "usage: vision --lut FILE --calibration FILE [options]\n"
            "Classifies, segments and recognises robots and the ball in every frame.\n"
            "  --lut FILE              colour look-up table from teach-colors\n"
            "  --calibration FILE      camera calibration (OpenCV YAML: camera_matrix, distortion_coefficients,\n"
            "                          rvec, tvec; field frame, metres)\n"
            "  --config FILE           field config (default config/field-ssl2008.cfg): the ball is searched\n"
            "                          inside the field and its boundary strip\n"
            "  --classes LIST          classes to segment, comma separated (default white,green,orange,yellow,blue)\n"
            "  --frame-channel CH      FRAME channel: input, or in capture mode output for viewers (default FRAME)\n"
            "  --segments-channel CH / --detections-channel CH   outputs (default SEGMENTS / DETECTIONS)\n"
            "  --no-segments           do not publish SEGMENTS\n"
            "  --camera-id N           only frames of this camera (one vision per calibrated camera; default all);\n"
            "                          in capture mode the camera id of the frames (default 0)\n"
            "Online refinement (the colours follow the light; docs/vision.md):\n"
            "  --refine                collect the marker pixels of confidently recognised robots, rebuild the LUT\n"
            "  --stats FILE            class statistics from teach-colors --stats (needed by --refine)\n"
            "  --refine-period S       seconds of frame time between rebuilds (default 2)\n"
            "  --refine-half-life S    older samples count half after S seconds (default 300; 0 = never fade)\n"
            "  --refine-out PREFIX     write PREFIX.lut and PREFIX.yaml at every rebuild\n"
            "Capture in this process (large cameras; instead of subscribing to FRAME):\n"
            "  --device N|PATH | --video FILE | --images DIR   as vision-capture\n"
            "  --fps F                 frame rate of files and directories (default the source's; images 50)\n"
            "  --loop                  start a file or directory again at its end\n"
            "  --preload K             images: decode them all at start, K copies each in memory (benchmarks)\n"
            "  --count N               stop after N frames\n"
            "  --capture-queue N       N frame buffers, taken in order: N-2 frames may wait, so a late moment\n"
            "                          catches up instead of dropping (default 8; 0 = a ring of 3, the newest wins)\n"
            "  --frame-rate HZ         publish FRAME for viewers at most HZ times a second (default 0: never)\n"
            "  --lcm-url URL           LCM provider (default $LCM_DEFAULT_URL; frames need recv_buf_size)\n"
            XB_PROC_TIME_USAGE
            "  --help\n");
}

bool number(const char *s, double lo, double hi, double *out)
{
    char *end;
    *out = strtod(s, &end);
    return *s && !*end && *out >= lo && *out <= hi;
}

int parse(int argc, char **argv, Options &o)
{
    enum { FRAME_CH = 256, SEG_CH, DET_CH, NO_SEG, CAMERA, STATS, REFINE, PERIOD, HALF, ROUT, DEVICE, VIDEO, IMAGES,
           FPS, LOOP, PRELOAD, COUNT, FRATE, QUEUE };
    static const struct option longopts[] = {
        {"lut", required_argument, 0, 'l'},         {"calibration", required_argument, 0, 'c'},
        {"config", required_argument, 0, 'f'},      {"classes", required_argument, 0, 'k'},
        {"frame-channel", required_argument, 0, FRAME_CH}, {"segments-channel", required_argument, 0, SEG_CH},
        {"detections-channel", required_argument, 0, DET_CH}, {"no-segments", no_argument, 0, NO_SEG},
        {"camera-id", required_argument, 0, CAMERA}, {"stats", required_argument, 0, STATS},
        {"refine", no_argument, 0, REFINE},         {"refine-period", required_argument, 0, PERIOD},
        {"refine-half-life", required_argument, 0, HALF}, {"refine-out", required_argument, 0, ROUT},
        {"device", required_argument, 0, DEVICE},   {"video", required_argument, 0, VIDEO},
        {"images", required_argument, 0, IMAGES},   {"fps", required_argument, 0, FPS},
        {"loop", no_argument, 0, LOOP},             {"preload", required_argument, 0, PRELOAD},
        {"count", required_argument, 0, COUNT},     {"frame-rate", required_argument, 0, FRATE},
        {"capture-queue", required_argument, 0, QUEUE},
        {"lcm-url", required_argument, 0, 'u'},     {"help", no_argument, 0, 'h'},
        XB_PROC_TIME_LONGOPTS, {0, 0, 0, 0}};
    int sources = 0;
    double v;
    int idx = 0;
    for (int c; (c = getopt_long(argc, argv, "", longopts, &idx)) != -1;) {
        bool ok = true;
        switch (c) {
        case 'l': o.lut = optarg; break;
        case 'c': o.calibration = optarg; break;
        case 'f': o.config = optarg; break;
        case 'k': o.classes = optarg; break;
        case FRAME_CH: o.frame_ch = o.out.frame_ch = optarg; break;
        case SEG_CH: o.out.seg_ch = optarg; break;
        case DET_CH: o.out.det_ch = optarg; break;
        case NO_SEG: o.out.segments = false; break;
        case CAMERA: ok = number(optarg, 0, 32767, &v) && v == (int)v, o.camera_id = (int)v; break;
        case STATS: o.stats = optarg; break;
        case REFINE: o.refine = true; break;
        case PERIOD: ok = number(optarg, 0.05, 86400, &o.ref.period); break;
        case HALF: ok = number(optarg, 0, 1e9, &o.ref.half_life); break;
        case ROUT: o.ref.out_prefix = optarg; break;
        case DEVICE: o.cap.kind = xbv::CaptureSource::DEVICE, o.cap.source = optarg, sources++; break;
        case VIDEO: o.cap.kind = xbv::CaptureSource::VIDEO, o.cap.source = optarg, sources++; break;
        case IMAGES: o.cap.kind = xbv::CaptureSource::IMAGES, o.cap.source = optarg, sources++; break;
        case FPS: ok = number(optarg, 0, 10000, &o.cap.fps); break;
        case LOOP: o.cap.loop = true; break;
        case PRELOAD: ok = number(optarg, 1, 1000, &v) && v == (int)v, o.cap.preload = (int)v; break;
        case COUNT: ok = number(optarg, 1, 1e15, &v) && v == (long)v, o.count = (long)v; break;
        case FRATE: ok = number(optarg, 0, 1000, &o.out.frame_rate); break;
        case QUEUE: ok = number(optarg, 0, 64, &v) && v == (int)v && (v == 0 || v >= 3), o.cap.queue = (int)v; break;
        case 'u': o.url = optarg; break;
        case 'h': usage(stdout); exit(0);
        default: {
            int t = xb_proc_time_option(c, optarg);
            if (t > 0)
                break;
            if (t == 0)
                usage(stderr);
            return t < 0 ? 1 : 2;
        }
        }
        if (!ok) {
            fprintf(stderr, "vision: bad value '%s' for --%s\n", optarg, longopts[idx].name);
            return 1;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "vision: unexpected argument '%s'\n", argv[optind]);
        return 1;
    }
    o.capture = sources > 0;
    if (o.lut.empty() || o.calibration.empty() || sources > 1) {
        usage(stderr);
        return 2;
    }
    if (o.refine && o.stats.empty()) {
        fprintf(stderr, "vision: --refine needs --stats (the class statistics of teach-colors --stats)\n");
        return 1;
    }
    if (!o.capture && (o.cap.preload || o.count || o.out.frame_rate > 0 || o.cap.loop)) {
        fprintf(stderr, "vision: --preload, --count, --frame-rate and --loop need a capture source\n");
        return 1;
    }
    if (o.cap.preload && o.cap.kind != xbv::CaptureSource::IMAGES) {
        fprintf(stderr, "vision: --preload needs --images\n");
        return 1;
    }
    return 0;
}

/* "white,green" -> class bit mask; 0 with a message on an unknown name. */
uint32_t class_mask(const std::string &list)
{
    uint32_t m = 0;
    std::stringstream ss(list);
    for (std::string name; std::getline(ss, name, ',');) {
        int c = xbv::class_from_name(name);
        if (c < 0) {
            fprintf(stderr, "vision: unknown class '%s' in --classes\n", name.c_str());
            return 0;
        }
        m |= 1u << c;
    }
    return m;
}

/* The field and its boundary strip as a pixel polygon (ball search area). */
std::vector<cv::Point2d> field_polygon(const xb_camera_model_t &cam, const xb_field_params_t &f)
{
    std::vector<cv::Point2d> poly;
    double hx = f.length / 2 + f.boundary, hy = f.width / 2 + f.boundary;
    const double corners[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
    for (int side = 0; side < 4; side++)
        for (int k = 0; k < 8; k++) { /* points along each edge follow the lens distortion */
            const double *a = corners[side], *b = corners[(side + 1) % 4];
            double u, v;
            xb_camera_project(&cam, a[0] + (b[0] - a[0]) * k / 8, a[1] + (b[1] - a[1]) * k / 8, 0.0, &u, &v);
            poly.emplace_back(u, v);
        }
    return poly;
}

struct Vision {
    xb_proc_t proc;
    Options opt;
    std::unique_ptr<xbv::VisionLoop> loop;
    xbv::CaptureThread cap;
    xb_seq_t capture_seq{};
    long frames = 0;
};

int64_t mono_us() { return xbv::capture_mono_us(); }

double thread_cpu_ms()
{
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

/* The harness has checked the bytes (and counted seq gaps per camera); the
 * frame is read in place, its pixels never copied. */
void on_frame(void *user, const char *channel, const void *data, int len, int64_t)
{
    Vision *v = static_cast<Vision *>(user);
    xb_frame_t f;
    const char *why;
    if (xbv_frame_view(data, len, &f, &why)) { /* the harness checked it: this does not happen */
        xb_proc_bad_input(&v->proc, "%s: %s", channel, why);
        return;
    }
    if (v->opt.camera_id >= 0 && f.camera_id != v->opt.camera_id) {
        xb_proc_answered(&v->proc, f.utime); /* another camera's frame: nothing for us to do */
        return;
    }
    int64_t t0 = mono_us();
    double c0 = thread_cpu_ms();
    std::string err;
    if (!v->loop->frame(f, err))
        xb_proc_bad_input(&v->proc, "%s", err.c_str());
    xb_proc_answered(&v->proc, f.utime);
    v->loop->add_handler_time((mono_us() - t0) * 1e-3, thread_cpu_ms() - c0);
}


/* Capture mode: one captured frame through the loop; its handling time
 * goes into PROC_STATUS's loop time like an LCM handler's, and frames the
 * capture thread had to drop show up as sequence gaps. */
void handle_captured(Vision *v, const xbv::CapturedFrame &c)
{
    int64_t t0 = mono_us();
    double c0 = thread_cpu_ms();
    xb_frame_t f = xbv::frame_message(c, std::max(v->opt.camera_id, 0), xb_now_utime());
    f.seq = c.index;
    xb_proc_seq(&v->proc, &v->capture_seq, c.index);
    std::string err;
    if (!v->loop->frame(f, err))
        xb_proc_bad_input(&v->proc, "%s", err.c_str());
    v->loop->maybe_publish_frame(f);
    v->frames++;
    /* xb_proc times only LCM handlers: account this one the same way. */
    double busy = (mono_us() - t0) * 1e-6;
    v->proc.busy_sum += busy;
    v->proc.busy_max = std::max(v->proc.busy_max, busy);
    v->loop->add_handler_time(busy * 1e3, thread_cpu_ms() - c0);
}

/* The capture thread signalled: every frame waiting (one with the ring, any in the queue). */
void on_capture(void *ctx, int)
{
    Vision *v = static_cast<Vision *>(ctx);
    std::string err;
    for (const xbv::CapturedFrame *c; (c = v->cap.take(err)) && (!v->opt.count || v->frames < v->opt.count);) {
        if (!err.empty())
            xb_proc_bad_input(&v->proc, "%s", err.c_str());
        err.clear();
        handle_captured(v, *c);
    }
    if (!err.empty())
        xb_proc_bad_input(&v->proc, "%s", err.c_str());
    if (v->cap.done() || (v->opt.count && v->frames >= v->opt.count))
        xb_proc_stop();
}

std::unique_ptr<xbv::Pipeline> make_pipeline(const Options &o)
{
    char err[256];
    xbv_lut_t lut;
    if (xbv_lut_load(&lut, o.lut.c_str(), err, sizeof err)) {
        fprintf(stderr, "vision: %s\n", err);
        return nullptr;
    }
    xb_camera_model_t cam;
    if (xb_camera_read_yaml(o.calibration.c_str(), &cam, err, sizeof err)) {
        fprintf(stderr, "vision: %s\n", err);
        xbv_lut_free(&lut);
        return nullptr;
    }
    std::string cfg = o.config.empty() ? std::string(xb_config_dir()) + "/field-ssl2008.cfg" : o.config;
    xb_field_params_t field;
    xb_camera_params_t cp;
    xbv::PipelineOptions po;
    bool ok = xb_load_field_params(cfg.c_str(), &field, &cp, err, sizeof err) == 0;
    if (!ok)
        fprintf(stderr, "vision: %s\n", err);
    if (!ok || (!o.classes.empty() && !(po.class_mask = class_mask(o.classes)))) {
        xbv_lut_free(&lut);
        return nullptr;
    }
    po.boundary = field_polygon(cam, field);
    return std::make_unique<xbv::Pipeline>(cam, lut, po);
}
} // namespace

int main(int argc, char **argv)
{
    Vision v;
    if (int bad = parse(argc, argv, v.opt))
        return bad;
    /* Frames are megabytes: keep freed buffers (LCM's reassembly, OpenCV's conversions) in the
     * heap instead of mapping and faulting in fresh pages for every frame. */
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    std::unique_ptr<xbv::Pipeline> pipe = make_pipeline(v.opt);
    if (!pipe)
        return 1;
    xbv::ColourModel taught;
    std::string err;
    if (v.opt.refine && !taught.load(v.opt.stats, err)) {
        fprintf(stderr, "vision: %s\n", err.c_str());
        return 1;
    }
    if (v.opt.capture && !v.cap.start(v.opt.cap, err)) {
        fprintf(stderr, "vision: %s\n", err.c_str());
        return 1;
    }
    if (xb_proc_init(&v.proc, "vision", v.opt.url.empty() ? nullptr : v.opt.url.c_str()))
        return 1;
    v.loop = std::make_unique<xbv::VisionLoop>(&v.proc, std::move(pipe), v.opt.out);
    if (v.opt.refine)
        v.loop->enable_refine(taught, v.opt.ref);
    if (v.opt.capture) {
        xb_proc_watch_fd(&v.proc, v.cap.fd(), on_capture, &v);
    } else {
        /* Raw: the frame is decoded in place (xbv_frame_view.h), not copied. */
        if (xb_proc_subscribe_raw(&v.proc, v.opt.frame_ch.c_str(), XB_MSG(frame_t), on_frame, &v)) {
            xb_proc_destroy(&v.proc);
            return 1;
        }
        /* The newest frame wins: a slow moment drops old frames instead of queueing them. */
        xb_proc_queue_capacity(&v.proc, 2);
        std::string outs = v.opt.out.det_ch + (v.opt.out.segments ? "," + v.opt.out.seg_ch : "");
        xb_proc_lockstep_join(&v.proc, v.opt.frame_ch.c_str(), outs.c_str());
    }
    int rc = xb_proc_run(&v.proc);
    v.cap.stop();
    v.loop->report(stderr);
    if (v.opt.capture)
        fprintf(stderr, "vision: %lld captured frames dropped (processing was behind)\n", (long long)v.cap.dropped());
    xb_proc_publish_status(&v.proc, xb_now_utime());
    v.loop.reset(); /* its viewer thread publishes on the LCM handle: gone before the handle */
    xb_proc_destroy(&v.proc);
    return rc ? 1 : 0;
}
