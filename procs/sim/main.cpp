/* sim: the physical simulator as a process (DESIGN.md §1, docs/sim.md).
 * Subscribes PACKETS (radio bytes for the robots); publishes SIM_TRUTH,
 * PACKETS_REPLY, and DETECTIONS or (--render) FRAME.  Simulated time runs
 * at --speed times the wall clock (0 = as fast as possible); message times
 * are the epoch (--epoch, default the wall clock at start) plus simulated
 * time. */
#include <getopt.h>

#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "resume.h"
#include "runner.h"

extern "C" {
#include "xb_msg_types.h"
#include "xb_opt.h"
#include "xb_proc.h"
#include "xb_radio_packet_t.h"
}

using namespace sim;

namespace {

struct Options {
    std::string scenario = std::string(xb_config_dir()) + "/scenarios/default.cfg";
    std::string lcm_url, camera_out, camera_in, resume;
    double speed = 1, duration = 0, truth_rate = 100;
    uint64_t seed = 1;
    bool have_epoch = false, render = false, detections = false;
    int64_t epoch = 0;
};

void usage(FILE *f)
{
    fprintf(f,
            "usage: sim [options]\n"
            "Physical simulator of LUKAS robots running the RoboCon firmware (docs/sim.md).\n"
            "  --config FILE       scenario file (default config/scenarios/default.cfg); --scenario is an alias\n"
            "  --speed X           simulated seconds per wall second; 0 = as fast as possible (default 1)\n"
            "  --duration S        stop after S simulated seconds (default: run until SIGINT/SIGTERM)\n"
            "  --seed N            seed of the detection noise and the sensor noise (default 1)\n"
            "  --epoch UTIME       message time of simulated t = 0, us (default: wall clock at start)\n"
            "  --truth-rate HZ     SIM_TRUTH rate (default 100)\n"
            "  --render            publish rendered FRAMEs (768x576 RGB8 by default) instead of DETECTIONS\n"
            "  --detections        with --render, publish DETECTIONS as well\n"
            "  --camera FILE       camera calibration to render with (OpenCV YAML; default overhead)\n"
            "  --camera-out FILE   write the camera calibration in use (OpenCV YAML)\n"
            "  --resume LOG        start where the last SIM_TRUTH of LOG left the robots and the ball, the clock\n"
            "                      continuing from its time (a restart by launch); the scenario if LOG has none\n"
            "  --lcm-url URL       LCM provider (default LCM_DEFAULT_URL)\n"
            "  --help              this text\n"
            "Publishes SIM_TRUTH, PACKETS_REPLY, DETECTIONS or FRAME (--render), PROC_STATUS; subscribes PACKETS.\n");
}

int parse(int argc, char **argv, Options *o)
{
    enum { SPEED = 1, DURATION, SEED, EPOCH, TRUTH, RENDER, DETECTIONS, CAMERA, CAMERA_OUT, URL, HELP, CONFIG, RESUME };
    static const struct option opts[] = {
        {"config", required_argument, 0, CONFIG}, {"scenario", required_argument, 0, CONFIG},
        {"speed", required_argument, 0, SPEED},   {"duration", required_argument, 0, DURATION},
        {"seed", required_argument, 0, SEED},     {"epoch", required_argument, 0, EPOCH},
        {"truth-rate", required_argument, 0, TRUTH}, {"render", no_argument, 0, RENDER},
        {"detections", no_argument, 0, DETECTIONS},
        {"camera", required_argument, 0, CAMERA}, {"camera-out", required_argument, 0, CAMERA_OUT},
        {"lcm-url", required_argument, 0, URL},   {"help", no_argument, 0, HELP},
        {"resume", required_argument, 0, RESUME}, {0, 0, 0, 0}};
    int c;
    long seed = 1, epoch = 0;
    while ((c = getopt_long(argc, argv, "", opts, nullptr)) != -1) {
        int bad = 0;
        switch (c) {
        case CONFIG: o->scenario = optarg; break;
        case SPEED: bad = xb_opt_double("sim", "--speed", optarg, 0, 1e6, &o->speed); break;
        case DURATION: bad = xb_opt_double("sim", "--duration", optarg, 0, 1e9, &o->duration); break;
        case SEED: bad = xb_opt_long("sim", "--seed", optarg, 0, LONG_MAX, &seed); o->seed = (uint64_t)seed; break;
        case EPOCH: bad = xb_opt_long("sim", "--epoch", optarg, 0, LONG_MAX, &epoch); o->epoch = epoch; o->have_epoch = true; break;
        case TRUTH: bad = xb_opt_double("sim", "--truth-rate", optarg, 0.001, 1e6, &o->truth_rate); break;
        case RENDER: o->render = true; break;
        case DETECTIONS: o->detections = true; break;
        case CAMERA: o->camera_in = optarg; break;
        case CAMERA_OUT: o->camera_out = optarg; break;
        case URL: o->lcm_url = optarg; break;
        case RESUME: o->resume = optarg; break;
        case HELP: usage(stdout); exit(0);
        default: usage(stderr); return 2;
        }
        if (bad)
            return 1;
    }
    if (optind < argc) {
        fprintf(stderr, "sim: unexpected argument '%s' (options are --name VALUE; see --help)\n", argv[optind]);
        return 1;
    }
    return 0;
}

// Publishes with the C harness handle and counts what goes out.
template <typename M>
void publish(xb_proc_t *p, const char *channel, const M &m)
{
    std::vector<uint8_t> buf(m.getEncodedSize());
    m.encode(buf.data(), 0, (int)buf.size());
    lcm_publish(p->lcm, channel, buf.data(), (unsigned)buf.size());
    p->messages_out++;
}

// DESIGN.md §1: the sim feeds either rendered FRAMEs (for vision) or its
// own DETECTIONS (for the tracker directly), so the two never both claim
// DETECTIONS.
struct LcmSink : Sink {
    xb_proc_t *proc;
    bool detections_on;
    LcmSink(xb_proc_t *p, bool det) : proc(p), detections_on(det) {}
    void truth(const xb::sim_truth_t &m) override { publish(proc, "SIM_TRUTH", m); }
    void detections(const xb::detections_t &m) override
    {
        if (detections_on)
            publish(proc, "DETECTIONS", m);
    }
    void replies(const xb::radio_packet_t &m) override { publish(proc, "PACKETS_REPLY", m); }
    void frame(const xb::frame_t &m) override { publish(proc, "FRAME", m); }
};

struct App {
    Options opt;
    xb_proc_t proc;
    std::unique_ptr<Runner> runner;
    std::unique_ptr<LcmSink> sink;
    uint64_t rx_dropped = 0;  // radio bytes the robots' receive rings had no room for
    std::chrono::steady_clock::time_point wall0;
    int64_t sim0_us = 0;
};

int64_t micros_since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0).count();
}

void on_packets(void *ctx, const char *channel, const void *msg, int64_t)
{
    App *a = static_cast<App *>(ctx);
    const xb_radio_packet_t *m = static_cast<const xb_radio_packet_t *>(msg);
    if (m->num_bytes % XB_FRAME_LEN != 0) {
        xb_proc_bad_input(&a->proc, "%s: %d bytes, not a multiple of %d (sync + 12-byte packet)", channel,
                          m->num_bytes, XB_FRAME_LEN);
        return;
    }
    a->runner->radio_input(m->bytes, (size_t)m->num_bytes);
}

// Catch-up beyond this is dropped: a stalled host must not make the
// simulation race to recover.
constexpr int64_t kMaxLagUs = 100000;
constexpr int64_t kFastChunkUs = 20000;

void on_tick(void *ctx, int64_t)
{
    App *a = static_cast<App *>(ctx);
    int64_t target;
    if (a->opt.speed > 0) {
        target = a->sim0_us + (int64_t)(micros_since(a->wall0) * a->opt.speed);
        if (target - a->runner->time_us() > kMaxLagUs) {
            a->sim0_us -= target - a->runner->time_us() - kMaxLagUs; /* target = time + kMaxLagUs from now on */
            target = a->runner->time_us() + kMaxLagUs;
        }
    } else {
        target = a->runner->time_us() + kFastChunkUs;
    }
    if (a->opt.duration > 0)
        target = std::min(target, (int64_t)std::llround(a->opt.duration * 1e6));
    a->runner->advance(target, *a->sink);
    uint64_t dropped = 0;
    World &w = a->runner->world();
    for (int i = 0; i < w.num_robots(); i++)
        if (w.robot(i).fw)
            dropped += w.robot(i).fw->rx_dropped();
    if (dropped > a->rx_dropped)
        xb_proc_bad_input(&a->proc, "PACKETS: %llu radio bytes dropped, a robot's receive buffer was full",
                          (unsigned long long)(dropped - a->rx_dropped));
    a->rx_dropped = dropped;
    if (a->opt.duration > 0 && a->runner->time_us() >= (int64_t)std::llround(a->opt.duration * 1e6))
        xb_proc_stop();
}

}  // namespace

int main(int argc, char **argv)
{
    App a;
    if (int bad = parse(argc, argv, &a.opt))
        return bad;
    Scenario sc;
    std::string err;
    if (load_scenario(a.opt.scenario, &sc, &err)) {
        fprintf(stderr, "sim: %s\n", err.c_str());
        return 1;
    }
    int64_t resume_utime = 0;
    if (!a.opt.resume.empty()) {
        if (resume_from_log(a.opt.resume, &sc, &resume_utime, &err))
            fprintf(stderr, "sim: %s: starting from the scenario\n", err.c_str());
        else
            fprintf(stderr, "sim: resuming from %s at utime %lld\n", a.opt.resume.c_str(), (long long)resume_utime);
    }
    xb_camera_model_t cam;
    char cerr[512];
    if (!a.opt.camera_in.empty()) {
        if (xb_camera_read_yaml(a.opt.camera_in.c_str(), &cam, cerr, sizeof cerr)) {
            fprintf(stderr, "sim: %s\n", cerr);
            return 1;
        }
    } else {
        xb_camera_overhead(&cam, sc.camera.width, sc.camera.height, sc.camera.height_above_field, &sc.field);
    }
    if (!a.opt.camera_out.empty() && xb_camera_write_yaml(&cam, a.opt.camera_out.c_str(), cerr, sizeof cerr)) {
        fprintf(stderr, "sim: %s\n", cerr);
        return 1;
    }
    if (xb_proc_init(&a.proc, "sim", a.opt.lcm_url.empty() ? nullptr : a.opt.lcm_url.c_str()))
        return 1;
    RunnerOptions ro;
    ro.seed = a.opt.seed;
    ro.epoch_us = a.opt.have_epoch ? a.opt.epoch : xb_now_utime();
    ro.truth_rate = a.opt.truth_rate;
    ro.render = a.opt.render;
    a.runner = std::make_unique<Runner>(sc, ro, cam);
    if (!a.runner->render_error().empty()) {
        fprintf(stderr, "sim: renderer: %s\n", a.runner->render_error().c_str());
        xb_proc_destroy(&a.proc);
        return 1;
    }
    a.sink = std::make_unique<LcmSink>(&a.proc, !a.opt.render || a.opt.detections);
    if (xb_proc_subscribe(&a.proc, "PACKETS", XB_MSG(radio_packet_t), on_packets, &a)) {
        xb_proc_destroy(&a.proc);
        return 1;
    }
    // The clock starts with the loop, not before the renderer's set-up; a
    // resumed simulation continues the clock of the one that died.
    if (resume_utime)
        a.runner->set_epoch(resume_utime + 1000);
    else if (!a.opt.have_epoch)
        a.runner->set_epoch(xb_now_utime());
    a.wall0 = std::chrono::steady_clock::now();
    xb_proc_add_timer(&a.proc, a.opt.speed > 0 ? 0.001 : 1e-6, on_tick, &a);
    fprintf(stderr, "sim: %s, %d robots, speed %g%s\n", a.opt.scenario.c_str(), a.runner->world().num_robots(),
            a.opt.speed, a.opt.render ? ", rendering" : "");
    const int rc = xb_proc_run(&a.proc);
    xb_proc_destroy(&a.proc);
    return rc ? 1 : 0;
}
