/* tracker: DETECTIONS (+ COMMANDS_YELLOW/BLUE) in, OBJECTS and PATHS out.
 * The thin process around tracker_core: options, LCM wiring, reports.  By
 * default the publication time is the utime of the DETECTIONS message that
 * completes the frame (so a replayed log gives byte-identical OBJECTS);
 * --wall-clock stamps with the wall clock instead.  --replay IN --out OUT
 * runs a log file through the tracker offline, without LCM. */
#include <getopt.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "log_replay.h"
#include "tracker_io.h"
#include "xb_msg.hpp"
#include "xb_msg_types.h"
#include "xb_opt.h"
#include "xb_proc.h"

namespace {

struct App {
    xb_proc_t proc;
    xbt::Tracker *tracker;
    bool wall_clock;

    /* The harness hands over checked bytes (xb_proc_subscribe_raw), so the
     * C++ decoders below cannot fail or allocate beyond the message. */
    template <typename T>
    bool decode(const void *data, int len, const char *chan, T *msg)
    {
        std::string why;
        if (xb::checked_decode(data, len, msg, &why))
            return true;
        xb_proc_bad_input(&proc, "%s: %s", chan, why.c_str());
        return false;
    }

    static void on_detections(void *ctx, const char *chan, const void *data, int len, int64_t)
    {
        App *a = static_cast<App *>(ctx);
        xb::detections_t d;
        if (!a->decode(data, len, chan, &d))
            return;
        std::vector<std::string> problems;
        int64_t now = a->wall_clock ? xb_now_utime() : d.utime;
        a->tracker->set_clock(xb_proc_now(&a->proc));
        xbt::tracker_feed(a->tracker, d, now, &problems, [a](const char *channel, const auto &msg) {
            std::vector<uint8_t> buf(msg.getEncodedSize());
            msg.encode(buf.data(), 0, (int)buf.size());
            lcm_publish(a->proc.lcm, channel, buf.data(), (unsigned)buf.size());
            a->proc.messages_out++;
        });
        for (const std::string &p : problems)
            xb_proc_bad_input(&a->proc, "DETECTIONS %s", p.c_str());
    }

    static void on_commands(void *ctx, const char *chan, const void *data, int len, int64_t)
    {
        App *a = static_cast<App *>(ctx);
        xb::robot_cmd_t c;
        std::string problem;
        if (!a->decode(data, len, chan, &c))
            return;
        if (!xbt::command_channel_ok(chan, c, &problem) || !a->tracker->add_commands(c, &problem))
            xb_proc_bad_input(&a->proc, "%s: %s", chan, problem.c_str());
    }
};

void usage(FILE *f)
{
    fprintf(f,
            "usage: tracker [options]\n"
            "  Tracks robots and the ball from DETECTIONS (one or more cameras), with the\n"
            "  commanded velocities of COMMANDS_YELLOW / COMMANDS_BLUE as control input;\n"
            "  publishes OBJECTS once per frame and PATHS (the path buffer).\n"
            "  --config FILE    tracker parameters (libconfig; see procs/tracker/tracker.cfg)\n"
            "  --lcm-url URL    LCM provider (default: LCM_DEFAULT_URL)\n"
            "  --wall-clock     stamp OBJECTS with the wall clock, not the DETECTIONS utime\n"
            "  --replay IN --out OUT  offline: DETECTIONS and COMMANDS_* of log file IN through\n"
            "                   the tracker, OBJECTS and PATHS into log file OUT; no LCM.  A damaged\n"
            "                   log is read to its end; exit status 3 when events were lost\n"
            "  --max-skew S     reject messages whose utime is more than S seconds from the clock\n"
            "                   (live: the set's clock, default $XB_MAX_SKEW; replay: the log's CLOCK\n"
            "                   or event times, default 2 s on a CLOCK, else off); 0 = off\n"
            "  --help           this text\n");
}

} // namespace

int main(int argc, char **argv)
{
    static const struct option opts[] = {{"config", required_argument, nullptr, 'c'},
                                         {"lcm-url", required_argument, nullptr, 'l'},
                                         {"wall-clock", no_argument, nullptr, 'w'},
                                         {"replay", required_argument, nullptr, 'r'},
                                         {"out", required_argument, nullptr, 'o'},
                                         {"max-skew", required_argument, nullptr, 's'},
                                         {"help", no_argument, nullptr, 'h'},
                                         {nullptr, 0, nullptr, 0}};
    const char *config_path = nullptr, *url = nullptr, *replay_in = nullptr, *replay_out = nullptr;
    bool wall = false;
    double max_skew = -1;
    for (int c; (c = getopt_long(argc, argv, "", opts, nullptr)) != -1;) {
        switch (c) {
        case 'c': config_path = optarg; break;
        case 'l': url = optarg; break;
        case 'w': wall = true; break;
        case 'r': replay_in = optarg; break;
        case 'o': replay_out = optarg; break;
        case 's':
            if (xb_opt_double("tracker", "--max-skew", optarg, 0, 1e9, &max_skew))
                return 1;
            break;
        case 'h': usage(stdout); return 0;
        default: usage(stderr); return 2;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "tracker: unexpected argument '%s'\n", argv[optind]);
        return 2;
    }
    xbt::Config cfg = xbt::tracker_config_defaults();
    std::string err;
    if (config_path && xbt::tracker_config_load(config_path, &cfg, &err) != 0) {
        fprintf(stderr, "tracker: %s\n", err.c_str());
        return 1;
    }
    if (replay_in || replay_out) {
        if (!replay_in || !replay_out) {
            fprintf(stderr, "tracker: --replay and --out go together\n");
            return 2;
        }
        xbt::ReplayCounts n;
        xbt::ReplayOptions ro;
        if (max_skew >= 0)
            ro.max_skew_us = (int64_t)(max_skew * 1e6);
        if (xbt::replay_log(replay_in, replay_out, cfg, &n, &err, ro) != 0) {
            fprintf(stderr, "tracker: %s\n", err.c_str());
            return 1;
        }
        printf("tracker: %ld DETECTIONS, %ld COMMANDS -> %ld OBJECTS, %ld PATHS; %ld bad (%ld off the clock)\n",
               n.detections, n.commands, n.objects, n.paths, n.bad, n.skewed);
        printf("tracker: log %s: %s\n", replay_in, n.log_summary.c_str());
        if (n.lost)
            fprintf(stderr, "tracker: %s: events lost to damage (%s)\n", replay_in, n.log_summary.c_str());
        return n.lost ? 3 : 0;
    }
    App app{};
    if (xb_proc_init(&app.proc, "tracker", url) != 0)
        return 1;
    if (max_skew >= 0)
        app.proc.max_skew_us = (int64_t)(max_skew * 1e6);
    xbt::Tracker tracker(cfg);
    app.tracker = &tracker;
    app.wall_clock = wall;
    if (xb_proc_subscribe_raw(&app.proc, "DETECTIONS", XB_MSG(detections_t), App::on_detections, &app) ||
        xb_proc_subscribe_raw(&app.proc, "COMMANDS_(YELLOW|BLUE)", XB_MSG(robot_cmd_t), App::on_commands, &app)) {
        xb_proc_destroy(&app.proc);
        return 1;
    }
    int rc = xb_proc_run(&app.proc);
    xb_proc_destroy(&app.proc);
    return rc == 0 ? 0 : 1;
}
