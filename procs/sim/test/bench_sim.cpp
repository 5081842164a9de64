/* make bench: simulated seconds per wall second of the default scenario
 * (12 robots, each running the firmware), without and with rendering
 * (768 x 576, 50 fps); the baseline in the same run is one robot. */
#include <chrono>
#include <cstdio>
#include <string>

#include "runner.h"

using namespace sim;

namespace {

double sim_per_wall(const Scenario &sc, bool render, double sim_s)
{
    RunnerOptions ro;
    ro.render = render;
    xb_camera_model_t cam;
    xb_camera_overhead(&cam, sc.camera.width, sc.camera.height, sc.camera.height_above_field, &sc.field);
    Runner r(sc, ro, cam);
    if (!r.render_error().empty()) {
        fprintf(stderr, "bench_sim: renderer: %s\n", r.render_error().c_str());
        return 0;
    }
    Sink null_sink;
    const auto t0 = std::chrono::steady_clock::now();
    r.advance((int64_t)(sim_s * 1e6), null_sink);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return sim_s / wall;
}

}  // namespace

int main()
{
    Scenario sc;
    std::string err;
    const std::string path = std::string(xb_config_dir()) + "/scenarios/default.cfg";
    if (load_scenario(path, &sc, &err)) {
        fprintf(stderr, "bench_sim: %s\n", err.c_str());
        return 1;
    }
    Scenario one = sc;
    one.robots.resize(1);
    printf("baseline, 1 robot, no rendering:  %8.1f simulated s per wall s\n", sim_per_wall(one, false, 10));
    printf("12 robots, no rendering:          %8.1f simulated s per wall s\n", sim_per_wall(sc, false, 10));
    printf("12 robots, rendering %dx%d @ %.0f fps: %6.2f simulated s per wall s\n", sc.camera.width,
           sc.camera.height, sc.noise.fps, sim_per_wall(sc, true, 1));
    return 0;
}
