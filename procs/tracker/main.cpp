/* tracker: DETECTIONS (+ COMMANDS_YELLOW/BLUE) in, OBJECTS and PATHS out.
 * The thin process around tracker_core: options, LCM wiring, reports.  By
 * default the publication time is the utime of the DETECTIONS message that
 * completes the frame (so a replayed log gives byte-identical OBJECTS);
 * --wall-clock stamps with the wall clock instead. */
#include <getopt.h>

#include <cstdio>
#include <cstdlib>
#include <lcm/lcm-cpp.hpp>
#include <string>

#include "tracker_core.h"
#include "xb_proc.h"

namespace {

struct App {
    xb_proc_t proc;
    lcm::LCM *lcm;
    xbt::Tracker *tracker;
    bool wall_clock;
    xb_seq_t seq_det, seq_cmd[2];

    void publish(int64_t message_utime)
    {
        int64_t now = wall_clock ? xb_now_utime() : message_utime;
        xb::objects_t obj;
        tracker->objects(now, &obj);
        lcm->publish("OBJECTS", &obj);
        proc.messages_out++;
        if (tracker->paths_due()) {
            xb::paths_t paths;
            tracker->paths(now, &paths);
            lcm->publish("PATHS", &paths);
            proc.messages_out++;
        }
    }

    void on_detections(const lcm::ReceiveBuffer *, const std::string &, const xb::detections_t *d)
    {
        xb_proc_seq(&proc, &seq_det, d->seq);
        if (tracker->pending_before(*d))
            publish(d->utime);
        std::vector<std::string> problems;
        tracker->add_detections(*d, &problems);
        for (const std::string &p : problems)
            xb_proc_bad_input(&proc, "DETECTIONS %s", p.c_str());
        if (tracker->frame_complete())
            publish(d->utime);
    }

    void on_commands(const lcm::ReceiveBuffer *, const std::string &chan, const xb::robot_cmd_t *c)
    {
        xb_proc_seq(&proc, &seq_cmd[chan == "COMMANDS_BLUE"], c->seq);
        std::string problem;
        if (!tracker->add_commands(*c, &problem))
            xb_proc_bad_input(&proc, "%s: %s", chan.c_str(), problem.c_str());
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
            "  --help           this text\n");
}

} // namespace

int main(int argc, char **argv)
{
    static const struct option opts[] = {{"config", required_argument, nullptr, 'c'},
                                         {"lcm-url", required_argument, nullptr, 'l'},
                                         {"wall-clock", no_argument, nullptr, 'w'},
                                         {"help", no_argument, nullptr, 'h'},
                                         {nullptr, 0, nullptr, 0}};
    const char *config_path = nullptr, *url = nullptr;
    bool wall = false;
    for (int c; (c = getopt_long(argc, argv, "", opts, nullptr)) != -1;) {
        switch (c) {
        case 'c': config_path = optarg; break;
        case 'l': url = optarg; break;
        case 'w': wall = true; break;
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
    App app{};
    if (xb_proc_init(&app.proc, "tracker", url) != 0)
        return 1;
    lcm::LCM lcm(app.proc.lcm);
    xbt::Tracker tracker(cfg);
    app.lcm = &lcm;
    app.tracker = &tracker;
    app.wall_clock = wall;
    lcm.subscribe("DETECTIONS", &App::on_detections, &app);
    lcm.subscribe("COMMANDS_YELLOW", &App::on_commands, &app);
    lcm.subscribe("COMMANDS_BLUE", &App::on_commands, &app);
    int rc = xb_proc_run(&app.proc);
    xb_proc_destroy(&app.proc);
    return rc == 0 ? 0 : 1;
}
