/* make bench: simulated seconds per wall second of the simulator alone
 * (Runner: physics, firmware, detections, SIM_TRUTH; no LCM), every robot
 * running the RoboCon firmware.  Robots stand in two teams on the Division A
 * field (11 v 11 at most) and are driven as in a match: a body-velocity
 * command per robot every 20 ms (1.5 m/s along a direction turning at
 * 0.8 rad/s, spinning at 2 rad/s), so they drive, meet each other and the
 * walls.  Lines: 1, 10 and 22 driven robots, 22 standing, and 12 robots of
 * the default scenario rendering frames.  Baselines in the same run: one
 * robot, and 22 robots with the brute-force contact loops (every robot pair
 * and robot-wall pair through the full narrow phase, as before the broad
 * phase; WorldParams::broad_phase = false gives the same trajectory).
 * `bench_sim --only-22 SECONDS` runs the 22-robot line alone (for perf). */
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "radio_util.h"
#include "runner.h"

using namespace sim;

namespace {

constexpr int64_t kCommandUs = 20000;  // the radio's command period

// n robots (at most 11 a side) on a 0.9 m grid in their own halves.
Scenario match_scenario(const Scenario &base, const xb_field_params_t &field, const xb_camera_params_t &cam, int n)
{
    Scenario sc = base;
    sc.field = field;
    sc.camera = cam;
    sc.robots.clear();
    for (int i = 0; i < n; i++) {
        const int team = i % 2, k = i / 2;
        const double x = (0.7 + 0.9 * (k / 4)) * (team ? 1 : -1), y = 0.9 * (k % 4) - 1.35;
        sc.robots.push_back({team, k, x, y, team ? M_PI : 0.0, Drive::FIRMWARE});
    }
    return sc;
}

void command_all(Runner &r, const Scenario &sc, double t)
{
    for (size_t i = 0; i < sc.robots.size(); i++) {
        const double a = 0.8 * t + 0.7 * (double)i;
        send_body_velocity(r.world(), sc.robots[i].team, sc.robots[i].id, 1.5 * std::cos(a), 1.5 * std::sin(a), 2.0);
    }
}

double cpu_seconds()
{
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct Speed {
    double wall, cpu;  // simulated s per wall s, per CPU s of this process
};

Speed sim_speed(const Scenario &sc, bool render, bool drive, double sim_s)
{
    RunnerOptions ro;
    ro.render = render;
    xb_camera_model_t cam;
    xb_camera_overhead(&cam, sc.camera.width, sc.camera.height, sc.camera.height_above_field, &sc.field);
    Runner r(sc, ro, cam);
    if (!r.render_error().empty()) {
        fprintf(stderr, "bench_sim: renderer: %s\n", r.render_error().c_str());
        return {0, 0};
    }
    Sink null_sink;
    const int64_t end = (int64_t)(sim_s * 1e6);
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    while (r.time_us() < end) {
        if (drive)
            command_all(r, sc, r.time_us() * 1e-6);
        r.advance(r.time_us() + kCommandUs, null_sink);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return {sim_s / wall, sim_s / (cpu_seconds() - c0)};
}

}  // namespace

int main(int argc, char **argv)
{
    Scenario sc;
    std::string err;
    const std::string dir = xb_config_dir();
    if (load_scenario(dir + "/scenarios/default.cfg", &sc, &err)) {
        fprintf(stderr, "bench_sim: %s\n", err.c_str());
        return 1;
    }
    xb_field_params_t diva;
    xb_camera_params_t cam;
    char ferr[256];
    if (xb_load_field_params((dir + "/field-diva.cfg").c_str(), &diva, &cam, ferr, sizeof ferr)) {
        fprintf(stderr, "bench_sim: %s\n", ferr);
        return 1;
    }
    const double secs = 10;
    if (argc == 3 && std::string(argv[1]) == "--only-22") {
        // for profilers: the 22-robot line alone, for the given simulated seconds
        const Speed v = sim_speed(match_scenario(sc, diva, cam, 22), false, true, std::atof(argv[2]));
        printf("22 robots (11 v 11): %.1f per wall s, %.1f per CPU s\n", v.wall, v.cpu);
        return 0;
    }
    auto line = [](const char *what, Speed v) {
        printf("%-46s %7.1f  %7.1f\n", what, v.wall, v.cpu);
        return v;
    };
    printf("bench_sim: simulated s per wall s / per CPU s (the machine is shared: CPU s is the steadier);\n"
           "robots driven by a body-velocity command each 20 ms, no rendering unless said\n");
    line("baseline, 1 robot", sim_speed(match_scenario(sc, diva, cam, 1), false, true, secs));
    line("10 robots (5 v 5)", sim_speed(match_scenario(sc, diva, cam, 10), false, true, secs));
    const Scenario m22 = match_scenario(sc, diva, cam, 22);
    const Speed v22 = line("22 robots (11 v 11)", sim_speed(m22, false, true, secs));
    Scenario brute = m22;
    brute.world.broad_phase = false;
    line("baseline, 22 robots, brute-force contacts", sim_speed(brute, false, true, secs));
    line("22 robots standing (no commands)", sim_speed(m22, false, false, secs));
    char what[96];
    snprintf(what, sizeof what, "12 robots standing, rendering %dx%d @ %.0f fps", sc.camera.width, sc.camera.height,
             sc.noise.fps);
    line(what, sim_speed(sc, true, false, 1));
    printf("goal 22 robots >= 50x real time: %s (wall), %s (CPU)\n", v22.wall >= 50 ? "met" : "NOT met",
           v22.cpu >= 50 ? "met" : "NOT met");
    return 0;
}
