/* tracker-scene-log: writes an LCM log of a test scene (scene.h): DETECTIONS
 * of every frame, optionally the COMMANDS of both teams, stamped with their
 * utime.  The input for replay tests of the tracker without a simulator. */
#include <getopt.h>
#include <lcm/eventlog.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../tracker_io.h"
#include "scene.h"

namespace {

void usage(FILE *f)
{
    fprintf(f, "usage: tracker-scene-log --out FILE [--robots N] [--frames N] [--seed S] [--commands]\n"
               "  Writes DETECTIONS (and with --commands COMMANDS_YELLOW/BLUE) of the test scene\n"
               "  scene::crowd(N) (default 8 robots + ball kicked at 1 s) for N frames (default 200).\n");
}

} // namespace

int main(int argc, char **argv)
{
    static const struct option opts[] = {{"out", required_argument, nullptr, 'o'},
                                         {"robots", required_argument, nullptr, 'r'},
                                         {"frames", required_argument, nullptr, 'f'},
                                         {"seed", required_argument, nullptr, 's'},
                                         {"commands", no_argument, nullptr, 'c'},
                                         {"help", no_argument, nullptr, 'h'},
                                         {nullptr, 0, nullptr, 0}};
    const char *out = nullptr;
    int robots = 8, frames = 200;
    unsigned long seed = 1;
    bool cmds = false;
    for (int c; (c = getopt_long(argc, argv, "", opts, nullptr)) != -1;) {
        switch (c) {
        case 'o': out = optarg; break;
        case 'r': robots = atoi(optarg); break;
        case 'f': frames = atoi(optarg); break;
        case 's': seed = strtoul(optarg, nullptr, 10); break;
        case 'c': cmds = true; break;
        case 'h': usage(stdout); return 0;
        default: usage(stderr); return 2;
        }
    }
    if (!out || robots < 1 || robots > 32 || frames < 1) {
        usage(stderr);
        return 2;
    }
    lcm_eventlog_t *log = lcm_eventlog_create(out, "w");
    if (!log) {
        fprintf(stderr, "tracker-scene-log: cannot create log file %s\n", out);
        return 1;
    }
    scene::Scene s = scene::crowd(robots);
    std::mt19937_64 rng(seed);
    int64_t n = 0;
    bool ok = true;
    for (int f = 0; f < frames && ok; f++) {
        ok = ok && xbt::log_write(log, &n, "DETECTIONS", scene::detections(s, f, rng));
        if (cmds) {
            ok = ok && xbt::log_write(log, &n, "COMMANDS_YELLOW", scene::commands(s, 0, f));
            ok = ok && xbt::log_write(log, &n, "COMMANDS_BLUE", scene::commands(s, 1, f));
        }
    }
    lcm_eventlog_destroy(log);
    if (!ok) {
        fprintf(stderr, "tracker-scene-log: writing %s failed\n", out);
        return 1;
    }
    return 0;
}
