/* sim: the physical simulator as a process (DESIGN.md §1, §8; docs/sim.md).
 * Subscribes PACKETS (radio bytes for the robots) and, in lockstep,
 * LOCKSTEP; publishes CLOCK (the set's time), SIM_TRUTH, PACKETS_REPLY, and
 * DETECTIONS or (--render) FRAME.  Every message time is the epoch plus
 * simulated time.  Simulated time runs at --speed times the wall clock
 * (0 = as fast as possible); after a stall it slips instead of racing to
 * catch up.  With --lockstep the world waits at every camera frame until
 * each process of the set has answered it (sim/lockstep.h). */
#include <getopt.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "lockstep.h"
#include "resume.h"
#include "runner.h"
#include "sim_control.h"

extern "C" {
#include "xb_clock_t.h"
#include "xb_msg_types.h"
#include "xb_opt.h"
#include "xb_proc.h"
#include "xb_radio_packet_t.h"
}

using namespace sim;

namespace {

// Message time of simulated t = 0 in lockstep unless --epoch says otherwise
// (2026-01-01 00:00 UTC): a lockstep run is then a function of scenario,
// seed and the processes alone, its message times included.
constexpr int64_t kLockstepEpoch = 1767225600000000LL;

struct Options {
    std::string scenario = std::string(xb_config_dir()) + "/scenarios/default.cfg";
    std::string lcm_url, camera_out, camera_in, resume;
    double speed = 1, duration = 0, truth_rate = 100, light_ramp = 0, light_tint = 0;
    uint64_t seed = 1;
    bool have_epoch = false, render = false, detections = false, lockstep = false;
    int64_t epoch = 0;
    LockstepOptions ls;
};

void usage(FILE *f)
{
    fprintf(f,
            "usage: sim [options]\n"
            "Physical simulator of LUKAS robots running the RoboCon firmware (docs/sim.md).\n"
            "  --config FILE       scenario file (default config/scenarios/default.cfg); --scenario is an alias\n"
            "  --speed X|max       simulated seconds per wall second; 0 or max = as fast as possible (default 1)\n"
            "  --duration S        stop after S simulated seconds (default: run until SIGINT/SIGTERM)\n"
            "  --seed N            seed of the detection noise and the sensor noise (default 1)\n"
            "  --epoch UTIME       message time of simulated t = 0, us (default: wall clock at start;\n"
            "                      in lockstep 1767225600000000, 2026-01-01)\n"
            "  --lockstep WHO      wait at every camera frame until the set has answered it; start once\n"
            "                      WHO has joined: NAME,NAME... (process names), a number N of processes,\n"
            "                      or 'join' (start at once)\n"
            "  --lockstep-timeout S        wall seconds a frame may take before its laggards are\n"
            "                              named MISSING and the run goes on (default 2)\n"
            "  --lockstep-start-timeout S  wall seconds to wait for WHO at the start (default 30)\n"
            "  --truth-rate HZ     SIM_TRUTH rate (default 100)\n"
            "  --render            publish rendered FRAMEs (768x576 RGB8 by default) instead of DETECTIONS\n"
            "  --detections        with --render, publish DETECTIONS as well\n"
            "  --camera FILE       camera calibration to render with (OpenCV YAML; default overhead)\n"
            "  --light-ramp F      rendered light: brightness 1+F in the upper left corner to 1-F in the lower\n"
            "                      right, on top of the radial fall-off (default 0; 0.3 = +-30 %%)\n"
            "  --light-tint F      rendered light: warm on the left (red x 1+F), cool on the right (blue x 1+F)\n"
            "                      (default 0)\n"
            "  --camera-out FILE   write the camera calibration in use (OpenCV YAML)\n"
            "  --resume LOG        start where the last SIM_TRUTH of LOG left the robots and the ball, the clock\n"
            "                      continuing from its time (a restart by launch); the scenario if LOG has none\n"
            "  --lcm-url URL       LCM provider (default LCM_DEFAULT_URL)\n"
            "  --help              this text\n"
            "Publishes CLOCK, SIM_TRUTH, PACKETS_REPLY, DETECTIONS or FRAME (--render), PROC_STATUS, and in\n"
            "lockstep MISSING on LOCKSTEP; subscribes PACKETS, SIM_CONTROL (and LOCKSTEP).\n");
}

int parse(int argc, char **argv, Options *o)
{
    enum {
        SPEED = 1, DURATION, SEED, EPOCH, TRUTH, RENDER, DETECTIONS, CAMERA, CAMERA_OUT, URL, HELP, CONFIG,
        LOCKSTEP, LS_TIMEOUT, LS_START, RESUME, RAMP, TINT
    };
    static const struct option opts[] = {
        {"config", required_argument, 0, CONFIG}, {"scenario", required_argument, 0, CONFIG},
        {"speed", required_argument, 0, SPEED},   {"duration", required_argument, 0, DURATION},
        {"seed", required_argument, 0, SEED},     {"epoch", required_argument, 0, EPOCH},
        {"truth-rate", required_argument, 0, TRUTH}, {"render", no_argument, 0, RENDER},
        {"detections", no_argument, 0, DETECTIONS},
        {"camera", required_argument, 0, CAMERA}, {"camera-out", required_argument, 0, CAMERA_OUT},
        {"lockstep", required_argument, 0, LOCKSTEP}, {"lockstep-timeout", required_argument, 0, LS_TIMEOUT},
        {"lockstep-start-timeout", required_argument, 0, LS_START},
        {"resume", required_argument, 0, RESUME},
        {"light-ramp", required_argument, 0, RAMP}, {"light-tint", required_argument, 0, TINT},
        {"lcm-url", required_argument, 0, URL},   {"help", no_argument, 0, HELP}, {0, 0, 0, 0}};
    int c;
    long seed = 1, epoch = 0;
    while ((c = getopt_long(argc, argv, "", opts, nullptr)) != -1) {
        /* every number whole and in range, or a one-line error naming the option (exit 1) */
        int bad = 0;
        switch (c) {
        case CONFIG: o->scenario = optarg; continue;
        case SPEED:
            if (std::string(optarg) == "max") {
                o->speed = 0;
                continue;
            }
            bad = xb_opt_double("sim", "--speed", optarg, 0, 1e6, &o->speed);
            break;
        case DURATION: bad = xb_opt_double("sim", "--duration", optarg, 0, 1e9, &o->duration); break;
        case SEED: bad = xb_opt_long("sim", "--seed", optarg, 0, LONG_MAX, &seed), o->seed = (uint64_t)seed; break;
        case EPOCH: bad = xb_opt_long("sim", "--epoch", optarg, 0, LONG_MAX, &epoch), o->epoch = epoch, o->have_epoch = true; break;
        case TRUTH: bad = xb_opt_double("sim", "--truth-rate", optarg, 0.001, 1e6, &o->truth_rate); break;
        case LS_TIMEOUT: bad = xb_opt_double("sim", "--lockstep-timeout", optarg, 0.001, 1e6, &o->ls.timeout); break;
        case LS_START: bad = xb_opt_double("sim", "--lockstep-start-timeout", optarg, 0, 1e6, &o->ls.start_timeout); break;
        case RESUME: o->resume = optarg; continue;
        case RAMP: bad = xb_opt_double("sim", "--light-ramp", optarg, -1, 1, &o->light_ramp); break;
        case TINT: bad = xb_opt_double("sim", "--light-tint", optarg, -1, 10, &o->light_tint); break;
        case LOCKSTEP:
            o->lockstep = true;
            if (!parse_lockstep_who(optarg, &o->ls)) {
                fprintf(stderr, "sim: --lockstep takes NAME,NAME..., a number 0..%d or 'join', not '%s'\n",
                        XB_LS_MAX_MEMBERS, optarg);
                return 1;
            }
            continue;
        case RENDER: o->render = true; continue;
        case DETECTIONS: o->detections = true; continue;
        case CAMERA: o->camera_in = optarg; continue;
        case CAMERA_OUT: o->camera_out = optarg; continue;
        case URL: o->lcm_url = optarg; continue;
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
    if (o->speed < 0 || o->duration < 0 || o->truth_rate <= 0 || o->ls.timeout <= 0 || o->ls.start_timeout < 0) {
        fprintf(stderr, "sim: --speed, --duration and --lockstep-start-timeout must be >= 0, --truth-rate and "
                        "--lockstep-timeout > 0\n");
        return 1;
    }
    return 0;
}

int64_t mono_us()
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

struct App;
void publish_clock(App *a, int64_t utime, bool paused);

// Publishes with the C harness handle and counts what goes out.
template <typename M>
void publish(xb_proc_t *p, const char *channel, const M &m)
{
    std::vector<uint8_t> buf(m.getEncodedSize());
    m.encode(buf.data(), 0, (int)buf.size());
    xb_proc_publish_raw(p, channel, buf.data(), (int)buf.size());
}

// DESIGN.md §1: the sim feeds either rendered FRAMEs (for vision) or its
// own DETECTIONS (for the tracker directly), so the two never both claim
// DETECTIONS.  CLOCK goes out just before every frame, so a process's
// timers due by the frame's time have run when the frame reaches it.
struct LcmSink : Sink {
    App *app;
    xb_proc_t *proc;
    bool detections_on;
    LcmSink(App *a, xb_proc_t *p, bool det) : app(a), proc(p), detections_on(det) {}
    void truth(const xb::sim_truth_t &m) override { publish(proc, "SIM_TRUTH", m); }
    void detections(const xb::detections_t &m) override
    {
        if (!detections_on)
            return;
        publish_clock(app, m.utime, false);
        publish(proc, "DETECTIONS", m);
    }
    void replies(const xb::radio_packet_t &m) override { publish(proc, "PACKETS_REPLY", m); }
    void frame(const xb::frame_t &m) override
    {
        publish_clock(app, m.utime, false);
        publish(proc, "FRAME", m);
    }
};

struct App {
    Options opt;
    xb_proc_t proc;
    std::unique_ptr<Runner> runner;
    std::unique_ptr<LcmSink> sink;
    std::unique_ptr<Lockstep> ls;
    uint64_t rx_dropped = 0;  // radio bytes the robots' receive rings had no room for
    int64_t clock_seq = 0, last_clock_utime = -1;
    bool last_clock_paused = false;
    // Pacing: simulated time sim0_us was due at wall time wall0_us.
    int64_t wall0_us = 0, sim0_us = 0, slipped_us = 0;
};

void publish_clock(App *a, int64_t utime, bool paused)
{
    // One CLOCK per instant; the first of a running clock after the paused
    // ones goes out even at the same time (a late joiner saw none before).
    if (!paused && utime == a->last_clock_utime && !a->last_clock_paused)
        return;
    xb_clock_t c = {.utime = utime, .seq = a->clock_seq++, .speed = a->opt.speed, .lockstep = a->opt.lockstep,
                    .paused = paused};
    xb_proc_publish(&a->proc, "CLOCK", XB_MSG(clock_t), &c);
    a->last_clock_utime = utime;
    a->last_clock_paused = paused;
    xb_proc_drive_clock(&a->proc, utime);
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

// SIM_CONTROL: robots and the ball placed (sim_control.h); bad entries counted.
void on_sim_control(void *ctx, const char *, const void *msg, int64_t)
{
    App *a = static_cast<App *>(ctx);
    std::vector<std::string> problems;
    apply_sim_control(a->runner->world(), *static_cast<const xb_sim_control_t *>(msg), &problems);
    for (const std::string &why : problems)
        xb_proc_bad_input(&a->proc, "%s", why.c_str());
}

void on_lockstep(void *ctx, const char *, const void *msg, int64_t)
{
    App *a = static_cast<App *>(ctx);
    a->ls->take(*static_cast<const xb_lockstep_t *>(msg));
}

// Real time: simulated time may trail the wall clock by one frame period
// and catch that up; a longer stall is slipped (the epoch stays: message
// times fall behind the wall clock, never run ahead of it, and CLOCK never
// leaps).
constexpr int64_t kMaxLagUs = 20000;
constexpr int64_t kFastChunkUs = 20000;

int64_t duration_us(const App *a) { return (int64_t)std::llround(a->opt.duration * 1e6); }
bool finished(const App *a) { return a->opt.duration > 0 && a->runner->time_us() >= duration_us(a); }

// The simulated time to reach now; <= time_us() when it is not yet due.
int64_t target_time(App *a)
{
    const int64_t t = a->runner->time_us();
    int64_t target;
    if (a->opt.speed > 0) {
        target = a->sim0_us + (int64_t)((double)(mono_us() - a->wall0_us) * a->opt.speed);
        if (target - t > kMaxLagUs) {
            const int64_t slip = target - t - kMaxLagUs;
            a->sim0_us -= slip;
            a->slipped_us += slip;
            target = t + kMaxLagUs;
        }
    } else {
        target = t + (a->opt.lockstep ? 1000000 : kFastChunkUs);
    }
    return a->opt.duration > 0 ? std::min(target, duration_us(a)) : target;
}

void count_rx_drops(App *a)
{
    uint64_t dropped = 0;
    World &w = a->runner->world();
    for (int i = 0; i < w.num_robots(); i++)
        if (w.robot(i).fw)
            dropped += w.robot(i).fw->rx_dropped();
    if (dropped > a->rx_dropped)
        xb_proc_bad_input(&a->proc, "PACKETS: %llu radio bytes dropped, a robot's receive buffer was full",
                          (unsigned long long)(dropped - a->rx_dropped));
    a->rx_dropped = dropped;
}

// Handles every message already waiting, without blocking.
int drain(App *a)
{
    int rc;
    while ((rc = xb_proc_poll(&a->proc, 0)) > 0)
        ;
    return rc;
}

// Lockstep start: CLOCK at t = 0, paused, until the expected processes joined.
int wait_for_members(App *a)
{
    int64_t next_clock = 0;
    std::string report;
    while (!xb_proc_stopping()) {
        int64_t now = mono_us();
        if (a->ls->ready(now, &report)) {
            fprintf(stderr, "sim: lockstep: %s\n", report.c_str());
            return 0;
        }
        if (now >= next_clock) {
            publish_clock(a, a->runner->epoch(), true);
            next_clock = now + 100000;
        }
        if (xb_proc_poll(&a->proc, 20000) < 0)
            return -1;
    }
    return 0;
}

void report_missing(App *a, const std::vector<std::string> &missing)
{
    std::string list;
    std::vector<char *> names;
    for (const std::string &m : missing) {
        list += (list.empty() ? "" : ", ") + m;
        names.push_back(const_cast<char *>(m.c_str()));
    }
    xb_proc_bad_input(&a->proc, "lockstep: %s %.3f s: no %s within %.1f s from %s; going on without them",
                      a->ls->ticking() ? "CLOCK" : "frame", (double)(a->ls->frame() - a->runner->epoch()) * 1e-6,
                      a->ls->ticking() ? "TICK" : "answer", a->opt.ls.timeout, list.c_str());
    xb_lockstep_t m{};
    m.utime = xb_proc_now(&a->proc);
    m.seq = 0;
    m.source = a->proc.name;
    m.pid = (int32_t)getpid();
    m.kind = XB_LOCKSTEP_T_KIND_MISSING;
    m.frame_utime = a->ls->frame();
    m.answers = (char *)"";
    m.publishes = (char *)"";
    m.num_members = (int16_t)names.size();
    m.members = names.data();
    xb_proc_publish(&a->proc, "LOCKSTEP", XB_MSG(lockstep_t), &m);
}

// Waits for the answers to the frame in hand.
int await_answers(App *a)
{
    std::vector<std::string> missing;
    for (;;) {
        Lockstep::Step s = a->ls->poll(mono_us(), &missing);
        if (s == Lockstep::Step::DONE || xb_proc_stopping())
            return 0;
        if (s == Lockstep::Step::MISSING)
            report_missing(a, missing);
        int64_t w = a->ls->wait_us(mono_us());
        if (xb_proc_poll(&a->proc, w < 0 || w > 100000 ? 100000 : w) < 0)
            return -1;
    }
}

int run(App *a)
{
    if (a->opt.lockstep) {
        if (wait_for_members(a))
            return -1;
        // The time starts at the epoch for everyone: a member that joined
        // after the last paused CLOCK would otherwise start its timers at the
        // first frame (30 ms later without rendering), not in step.
        publish_clock(a, a->runner->epoch(), false);
        a->ls->clock_published(a->runner->epoch(), mono_us());
        if (await_answers(a))
            return -1;
    }
    a->wall0_us = mono_us();
    a->sim0_us = a->runner->time_us();
    // The first frame falls at t = 0: CLOCK goes out with it.  The run ends
    // only after the last frame's waits: its answers belong in the log (else
    // whether they reach it depends on how fast the set is stopped).
    while (!xb_proc_stopping() && ((a->ls && a->ls->waiting()) || !finished(a))) {
        if (a->ls && a->ls->waiting()) {
            bool ticking = a->ls->ticking();
            if (await_answers(a))
                return -1;
            if (ticking) { // everyone has handled all before the frame's instant: it goes out
                a->runner->emit_frame(*a->sink);
                a->ls->frame_published(a->runner->last_frame_utime(), mono_us());
            }
            continue;
        }
        const int64_t t = a->runner->time_us(), step = a->runner->world().params().step_us;
        int64_t target = target_time(a);
        if (a->opt.speed > 0) {
            // Paced: a step only once it has wholly passed on the wall clock,
            // so message times never run ahead of it.
            if (target - t < step && !(a->opt.duration > 0 && target == duration_us(a) && target > t)) {
                int64_t wait = (int64_t)((double)(t + step - target) / a->opt.speed);
                if (xb_proc_poll(&a->proc, std::max<int64_t>(wait, 200)) < 0)
                    return -1;
                continue;
            }
            target = std::max(target - step + 1, t + 1);
        }
        if (a->runner->advance(target, *a->sink, a->opt.lockstep)) {
            // Lockstep, a frame is due: its CLOCK first, and every member's TICK.
            publish_clock(a, a->runner->pending_utime(), false);
            a->ls->clock_published(a->runner->pending_utime(), mono_us());
        }
        const int64_t now = a->runner->epoch() + a->runner->time_us();
        if (!a->opt.lockstep && now - a->last_clock_utime >= 10000)
            publish_clock(a, now, false);
        else if (!a->opt.lockstep)
            xb_proc_drive_clock(&a->proc, now);
        count_rx_drops(a);
        if (drain(a) < 0)
            return -1;
    }
    return 0;
}

/* --duration counts from the match's start, not from a restart: what is
 * left of it after the simulated time already run (at least 1 ms, so the
 * restarted simulator still ends the run by itself). */
void resume_duration(App *a, int64_t resume_utime, int64_t first_utime)
{
    int64_t start = a->opt.have_epoch ? a->opt.epoch : a->opt.lockstep ? kLockstepEpoch : first_utime;
    double ran = (double)(resume_utime + 1000 - start) * 1e-6;
    if (start <= 0 || ran <= 0)
        return;
    double left = std::max(a->opt.duration - ran, 1e-3);
    fprintf(stderr, "sim: %.3f of the %.3f simulated seconds already ran: %.3f left\n", ran, a->opt.duration, left);
    a->opt.duration = left;
}

int setup(App *a, Scenario *sc)
{
    std::string err;
    if (load_scenario(a->opt.scenario, sc, &err)) {
        fprintf(stderr, "sim: %s\n", err.c_str());
        return 1;
    }
    int64_t resume_utime = 0, first_utime = 0;
    if (!a->opt.resume.empty()) {
        if (resume_from_log(a->opt.resume, sc, &resume_utime, &first_utime, &err))
            fprintf(stderr, "sim: %s: starting from the scenario (reset)\n", err.c_str());
        else
            fprintf(stderr, "sim: resuming from %s at utime %lld\n", a->opt.resume.c_str(), (long long)resume_utime);
    }
    if (resume_utime && a->opt.duration > 0)
        resume_duration(a, resume_utime, first_utime);
    xb_camera_model_t cam;
    char cerr[512];
    if (!a->opt.camera_in.empty()) {
        if (xb_camera_read_yaml(a->opt.camera_in.c_str(), &cam, cerr, sizeof cerr)) {
            fprintf(stderr, "sim: %s\n", cerr);
            return 1;
        }
    } else {
        xb_camera_overhead(&cam, sc->camera.width, sc->camera.height, sc->camera.height_above_field, &sc->field);
    }
    if (!a->opt.camera_out.empty() && xb_camera_write_yaml(&cam, a->opt.camera_out.c_str(), cerr, sizeof cerr)) {
        fprintf(stderr, "sim: %s\n", cerr);
        return 1;
    }
    // The simulator is the set's clock: it never follows one.
    unsetenv("XB_CLOCK");
    if (xb_proc_init(&a->proc, "sim", a->opt.lcm_url.empty() ? nullptr : a->opt.lcm_url.c_str()))
        return 1;
    RunnerOptions ro;
    ro.seed = a->opt.seed;
    ro.epoch_us = a->opt.have_epoch ? a->opt.epoch : (a->opt.lockstep ? kLockstepEpoch : xb_now_utime());
    if (resume_utime) /* the set's clock goes on where the simulator that died left it */
        ro.epoch_us = resume_utime + 1000;
    ro.truth_rate = a->opt.truth_rate;
    ro.render = a->opt.render;
    ro.light_ramp = a->opt.light_ramp;
    ro.light_tint = a->opt.light_tint;
    a->runner = std::make_unique<Runner>(*sc, ro, cam);
    if (!a->runner->render_error().empty()) {
        fprintf(stderr, "sim: renderer: %s\n", a->runner->render_error().c_str());
        return 1;
    }
    xb_proc_drive_clock(&a->proc, a->runner->epoch());
    a->sink = std::make_unique<LcmSink>(a, &a->proc, !a->opt.render || a->opt.detections);
    if (xb_proc_subscribe(&a->proc, "PACKETS", XB_MSG(radio_packet_t), on_packets, a) ||
        xb_proc_subscribe(&a->proc, "SIM_CONTROL", XB_MSG(sim_control_t), on_sim_control, a))
        return 1;
    if (a->opt.lockstep) {
        a->ls = std::make_unique<Lockstep>(a->opt.ls);
        if (xb_proc_subscribe(&a->proc, "LOCKSTEP", XB_MSG(lockstep_t), on_lockstep, a))
            return 1;
    }
    // The clock starts with the loop, not before the renderer's set-up.
    if (!a->opt.have_epoch && !a->opt.lockstep && !resume_utime) {
        a->runner->set_epoch(xb_now_utime());
        xb_proc_drive_clock(&a->proc, a->runner->epoch());
    }
    return 0;
}

}  // namespace

int main(int argc, char **argv)
{
    static App a;
    if (int bad = parse(argc, argv, &a.opt))
        return bad;
    Scenario sc;
    int rc = setup(&a, &sc);
    if (rc == 0) {
        char speed[32] = "max";
        if (a.opt.speed > 0)
            snprintf(speed, sizeof speed, "%g", a.opt.speed);
        fprintf(stderr, "sim: %s, %d robots, speed %s%s%s\n", a.opt.scenario.c_str(), a.runner->world().num_robots(),
                speed, a.opt.render ? ", rendering" : "", a.opt.lockstep ? ", lockstep" : "");
        int64_t wall0 = mono_us();
        rc = run(&a) ? 1 : 0;
        // From the start of the run (the members joined) to its end.
        double wall = (double)(mono_us() - (a.wall0_us ? a.wall0_us : wall0)) * 1e-6,
               simulated = (double)a.runner->time_us() * 1e-6;
        fprintf(stderr, "sim: %.2f s simulated in %.2f s wall (x%.2f)\n", simulated, wall,
                wall > 0 ? simulated / wall : 0.0);
        if (a.slipped_us > 0)
            fprintf(stderr, "sim: fell behind the wall clock by %.3f s in all (slipped, not raced back)\n",
                    (double)a.slipped_us * 1e-6);
        if (a.ls && a.ls->timeouts() > 0)
            fprintf(stderr, "sim: lockstep: %lld frame(s) ran out of time\n", (long long)a.ls->timeouts());
    }
    if (a.proc.lcm)
        xb_proc_destroy(&a.proc);
    return rc;
}
