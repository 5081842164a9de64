/* tracker: DETECTIONS (+ COMMANDS_YELLOW/BLUE) in, OBJECTS and PATHS out.
 * The thin process around tracker_core: options, LCM wiring, reports.  By
 * default the publication time is the utime of the DETECTIONS message that
 * completes the frame (so a replayed log gives byte-identical OBJECTS);
 * --wall-clock stamps with the wall clock instead.  --replay IN --out OUT
 * runs a log file through the tracker offline, without LCM. */
#include <getopt.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <type_traits>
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
        std::vector<int64_t> answered;
        int64_t now = a->wall_clock ? xb_now_utime() : d.utime;
        a->tracker->set_clock(xb_proc_now(&a->proc));
        xbt::tracker_feed(a->tracker, d, now, &problems, [a, &answered](const char *channel, const auto &msg) {
            std::vector<uint8_t> buf(msg.getEncodedSize());
            msg.encode(buf.data(), 0, (int)buf.size());
            xb_proc_publish_raw(&a->proc, channel, buf.data(), (int)buf.size());
            if constexpr (std::is_same_v<std::decay_t<decltype(msg)>, xb::objects_t>)
                answered.push_back(msg.frame_utime);
        });
        for (const std::string &p : problems)
            xb_proc_bad_input(&a->proc, "DETECTIONS %s", p.c_str());
        /* What went into these OBJECTS, for an exact replay; then the lockstep answers. */
        if (!answered.empty())
            xb_proc_inputs_flush(&a->proc);
        for (int64_t f : answered)
            xb_proc_answered(&a->proc, f);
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
            "                   the tracker, OBJECTS and PATHS into log file OUT; no LCM.  Where the log\n"
            "                   holds the live tracker's INPUTS, exactly the messages it consumed, in its order.\n"
            "                   A damaged log is read to its end; exit status 3 when events were lost\n"
            "  --log-order      with --replay: ignore INPUTS, take the log's order\n"
            "  --max-skew S     reject messages whose utime is more than S seconds from the clock\n"
            "                   (live: the set's clock, default $XB_MAX_SKEW; replay in log order: the log's\n"
            "                   CLOCK or event times, default 2 s on a CLOCK, else off); 0 = off\n"
            XB_PROC_TIME_USAGE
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
                                         {"log-order", no_argument, nullptr, 'L'},
                                         {"help", no_argument, nullptr, 'h'},
                                         XB_PROC_TIME_LONGOPTS,
                                         {nullptr, 0, nullptr, 0}};
    const char *config_path = nullptr, *url = nullptr, *replay_in = nullptr, *replay_out = nullptr;
    bool wall = false;
    double max_skew = -1;
    xbt::ReplayOptions ropt;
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
        case 'L': ropt.use_inputs = false; break;
        case 'h': usage(stdout); return 0;
        default:
            if (xb_proc_time_option(c, optarg) > 0)
                break;
            usage(stderr);
            return 2;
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
        if (max_skew >= 0)
            ropt.max_skew_us = (int64_t)(max_skew * 1e6);
        if (xbt::replay_log(replay_in, replay_out, cfg, &n, &err, ropt) != 0) {
            fprintf(stderr, "tracker: %s\n", err.c_str());
            return 1;
        }
        printf("tracker: %ld DETECTIONS, %ld COMMANDS -> %ld OBJECTS, %ld PATHS; %ld bad (%ld off the clock); ",
               n.detections, n.commands, n.objects, n.paths, n.bad, n.skewed);
        if (n.instances)
            printf("as consumed by %ld live tracker(s) (INPUTS): %ld input(s) not in the log, %ld INPUTS lost\n",
                   n.instances, n.missing, n.inputs_lost);
        else
            printf("in log order\n");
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
        xb_proc_record_inputs(&app.proc) ||
        xb_proc_subscribe_raw(&app.proc, "COMMANDS_(YELLOW|BLUE)", XB_MSG(robot_cmd_t), App::on_commands, &app) ||
        xb_proc_record_inputs(&app.proc)) {
        xb_proc_destroy(&app.proc);
        return 1;
    }
    xb_proc_lockstep_join(&app.proc, "DETECTIONS", "OBJECTS,PATHS,INPUTS");
    int rc = xb_proc_run(&app.proc);
    xb_proc_destroy(&app.proc);
    return rc == 0 ? 0 : 1;
}
