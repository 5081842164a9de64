/* bench_viewer: the viewer's own costs.
 *   draw LOG      painting one frame of the field window (1280x800) with every
 *                 layer of a 50 Hz log with 22 robots and camera frames, each frame
 *                 new (so the image is converted and warped every time), in the
 *                 field and the pixel view; per layer, and against the baseline of
 *                 filling the same picture (what any frame costs at least).
 *   seek LOG      random seeks into a (30-minute) log; baseline: reaching the
 *                 middle without the index, by replaying from the start. */
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "../layers.hpp"
#include "../log_player.hpp"
#include "../scene.hpp"
#include "xb_params.h"

using namespace viewer;
using Clock = std::chrono::steady_clock;

static double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
/* CPU time of the whole process (OpenCV's worker threads included), ms: on a shared
 * machine wall time also counts the time other people's jobs had the cores. */
static double cpu_ms()
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Stats {
    std::vector<double> v, cpu;
    double mean() const
    {
        double s = 0;
        for (double x : v)
            s += x;
        return v.empty() ? 0 : s / v.size();
    }
    double pct(double p)
    {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0 : v[std::min(v.size() - 1, (size_t)(p * v.size()))];
    }
    double cpu_mean() const
    {
        double s = 0;
        for (double x : cpu)
            s += x;
        return cpu.empty() ? 0 : s / cpu.size();
    }
};

static SceneConfig config()
{
    SceneConfig cfg;
    char err[256];
    xb_camera_params_t cam;
    std::string path = std::string(xb_config_dir()) + "/field-ssl2008.cfg";
    if (xb_load_field_params(path.c_str(), &cfg.field, &cam, err, sizeof err) != 0) {
        fprintf(stderr, "bench_viewer: %s\n", err);
        exit(1);
    }
    xb_camera_overhead(&cfg.camera, cam.width, cam.height, cam.height_above_field, &cfg.field);
    cfg.has_camera = true;
    return cfg;
}

/* Paints n frames, each after stepping the log one OBJECTS frame, and returns the times. */
static Stats run(Scene &scene, LogPlayer &player, World &world, QImage &img, int n, bool fill_only)
{
    Stats s;
    for (int k = 0; k < n; k++) {
        player.step(+1);
        if (player.at_end())
            player.seek(player.start());
        auto t = Clock::now();
        double c0 = cpu_ms();
        QPainter p(&img);
        if (fill_only)
            p.fillRect(img.rect(), QColor(15, 25, 15));
        else
            scene.paint(p, world, nullptr);
        p.end();
        s.cpu.push_back(cpu_ms() - c0);
        s.v.push_back(ms_since(t));
    }
    return s;
}

static int draw(const char *path)
{
    LogIndex log;
    std::string err;
    if (log.open(path, &err) != 0) {
        fprintf(stderr, "bench_viewer: %s\n", err.c_str());
        return 1;
    }
    World world;
    LogPlayer player(log, world);
    Scene scene(config());
    scene.resize(1280, 800);
    scene.fit();
    QImage img(1280, 800, QImage::Format_RGB32);
    player.seek(player.start() + 1000000);
    int robots = world.has_objects ? world.objects.msg.num_robots : 0;
    printf("log %s: %d robots, camera frames %s\n", path, robots, world.frames.empty() ? "none" : "every OBJECTS frame");
    const int n = 300;
    run(scene, player, world, img, 20, false); /* warm-up: fonts, warp map */
    Stats base = run(scene, player, world, img, n, true);
    printf("baseline: filling the 1280x800 picture: wall mean %.3f ms, cpu %.3f ms\n", base.mean(), base.cpu_mean());
    for (int view = 0; view < 2; view++) {
        scene.set_mode(view ? ViewMode::PIXEL : ViewMode::FIELD);
        scene.fit();
        run(scene, player, world, img, 10, false);
        Stats all = run(scene, player, world, img, n, false);
        double cpu = all.cpu_mean(), mean = all.mean();
        printf("%s view, every layer on: cpu mean %.3f ms (limit 5 ms: %s); wall mean %.3f ms, p95 %.3f ms, max %.3f ms\n",
               view ? "pixel" : "field", cpu, cpu <= 5 ? "met" : "NOT met", mean, all.pct(0.95), all.pct(1.0));
        /* each layer alone */
        std::vector<bool> was;
        for (const auto &l : scene.layers())
            was.push_back(l->on);
        for (size_t i = 0; i < scene.layers().size(); i++) {
            if (!was[i])
                continue;
            for (size_t j = 0; j < scene.layers().size(); j++)
                scene.layers()[j]->on = i == j;
            Stats one = run(scene, player, world, img, 60, false);
            printf("    %-10s alone: cpu %.3f ms, wall %.3f ms\n", scene.layers()[i]->name, one.cpu_mean(), one.mean());
        }
        for (size_t j = 0; j < scene.layers().size(); j++)
            scene.layers()[j]->on = was[j];
    }
    return 0;
}

static int seek(const char *path)
{
    auto t0 = Clock::now();
    LogIndex log;
    std::string err;
    if (log.open(path, &err) != 0) {
        fprintf(stderr, "bench_viewer: %s\n", err.c_str());
        return 1;
    }
    double index_ms = ms_since(t0);
    double minutes = (log.end_utime() - log.start_utime()) / 60e6;
    printf("log %s: %.1f minutes, %.0f MB, %zu events, index built in %.0f ms\n", path, minutes, log.file_size() / 1e6,
           log.size(), index_ms);
    World world;
    LogPlayer player(log, world);
    std::mt19937_64 rng(17);
    std::uniform_int_distribution<int64_t> at(log.start_utime(), log.end_utime());
    Stats s;
    for (int k = 0; k < 200; k++) {
        int64_t t = at(rng);
        auto ts = Clock::now();
        player.seek(t);
        s.v.push_back(ms_since(ts));
        if (!world.has_objects) {
            fprintf(stderr, "bench_viewer: no OBJECTS after a seek\n");
            return 1;
        }
    }
    double mean = s.mean(), mx = s.pct(1.0);
    printf("seek to a random time (200 seeks): mean %.1f ms  p95 %.1f ms  max %.1f ms  (limit 100 ms: %s)\n", mean,
           s.pct(0.95), mx, mx < 100 ? "met" : "NOT met");
    /* baseline: without an index, the middle is reached by applying everything before it */
    World naive;
    std::vector<uint8_t> buf;
    size_t mid = log.lower_bound((log.start_utime() + log.end_utime()) / 2);
    auto tb = Clock::now();
    for (size_t i = 0; i < mid; i++)
        if (log.read(i, &buf))
            naive.apply(log.channel_name(i), buf.data(), buf.size(), log.event(i).utime);
    printf("baseline: reaching the middle by replay from the start: %.0f ms\n", ms_since(tb));
    return 0;
}

int main(int argc, char **argv)
{
    if (argc != 3 || (strcmp(argv[1], "draw") && strcmp(argv[1], "seek"))) {
        fprintf(stderr, "usage: bench_viewer draw|seek LOG\n");
        return 2;
    }
    if (!getenv("QT_QPA_PLATFORM"))
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    int qargc = 1;
    QGuiApplication app(qargc, argv);
    return strcmp(argv[1], "draw") == 0 ? draw(argv[2]) : seek(argv[2]);
}
