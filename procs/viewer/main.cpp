/* viewer: the field window (§4.4, §4.5).  Live on LCM, on a log (--log), or
 * headless into a video or images (--render).  A thin main: options, config,
 * and the choice of mode; everything else is in the libraries. */
#include <QApplication>
#include <QGuiApplication>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <getopt.h>
#include <string>

#include "log_index.hpp"
#include "main_window.hpp"
#include "render.hpp"
#include "xb_params.h"
#include "xb_proc.h"

using namespace viewer;

namespace {

struct Options {
    std::string url, log, render, out, config, calibration, lut, steer = "none", plays, layers, view = "field",
                                                                  image = "camera";
    bool referee = false, bare = false, paused = false;
    double fps = 25, from = -1, to = -1, at = 0, seek = -1, speed = 1;
    bool one = false;
    int width = 1280, height = 800, slow_draw_ms = 0;
};

void usage(FILE *f)
{
    fprintf(f,
            "usage: viewer [options]                  live: the field window on LCM\n"
            "       viewer --log FILE [options]       a recorded log, with a timeline\n"
            "       viewer --render LOG --out OUT     headless: OUT.mp4 / OUT.avi video, a directory of PNGs,\n"
            "                                         or OUT.png with --at (QT_QPA_PLATFORM=offscreen is the default)\n"
            "options:\n"
            "  --lcm-url URL        LCM provider (default LCM_DEFAULT_URL)\n"
            "  --config FILE        field config (default config/field-ssl2008.cfg)\n"
            "  --calibration FILE   camera model, OpenCV YAML (default: the field config's overhead camera)\n"
            "  --lut FILE           colour LUT for the colour-class view (teach-colors output)\n"
            "  --steer TEAMS        teams this viewer may steer: YELLOW, BLUE, YELLOW,BLUE, both, none (default none)\n"
            "  --referee            may give referee commands (USER_REFEREE)\n"
            "  --plays DIR          regie plays offered in the menu (default config/plays)\n"
            "  --layers SPEC        layers on: 'field,robots' exactly those, '+truth,-labels' changes\n"
            "                       (image field segments truth paths formations targets robots detections labels referee)\n"
            "  --view field|pixel   field plane or camera pixels (default field)\n"
            "  --image off|camera|classes   what the image layer shows (default camera)\n"
            "  --size WxH           window or picture size (default 1280x800)\n"
            "  --bare               only the field: no menus, panels or timeline\n"
            "  --seek S, --paused, --speed X   log: start at S seconds, paused, at X times real time\n"
            "  --fps N              render: pictures per second of log time (default 25)\n"
            "  --from S, --to S     render: the span, seconds from the log's start\n"
            "  --at S               render: one picture at S seconds into OUT.png (negative: S before the end)\n"
            "  --slow-draw MS       testing: sleep MS after each drawing (a viewer on a slow machine)\n"
            "  --help               this text\n");
}

bool number(const char *s, double *v)
{
    char *end;
    *v = strtod(s, &end);
    return end != s && *end == 0 && std::isfinite(*v);
}

int parse(int argc, char **argv, Options *o)
{
    enum { URL = 256, LOG, RENDER, OUT, CALIB, LUT, STEER, REFEREE, PLAYS, LAYERS, VIEW, IMAGE, SIZE, BARE, SEEK,
           PAUSED, SPEED, FPS, FROM, TO, AT, SLOW };
    static const struct option opts[] = {
        {"help", no_argument, 0, 'h'},          {"lcm-url", required_argument, 0, URL},
        {"config", required_argument, 0, 'c'},  {"log", required_argument, 0, LOG},
        {"render", required_argument, 0, RENDER}, {"out", required_argument, 0, OUT},
        {"calibration", required_argument, 0, CALIB}, {"lut", required_argument, 0, LUT},
        {"steer", required_argument, 0, STEER}, {"referee", no_argument, 0, REFEREE},
        {"plays", required_argument, 0, PLAYS}, {"layers", required_argument, 0, LAYERS},
        {"view", required_argument, 0, VIEW},   {"image", required_argument, 0, IMAGE},
        {"size", required_argument, 0, SIZE},   {"bare", no_argument, 0, BARE},
        {"seek", required_argument, 0, SEEK},   {"paused", no_argument, 0, PAUSED},
        {"speed", required_argument, 0, SPEED}, {"fps", required_argument, 0, FPS},
        {"from", required_argument, 0, FROM},   {"to", required_argument, 0, TO},
        {"at", required_argument, 0, AT},       {"slow-draw", required_argument, 0, SLOW},
        {0, 0, 0, 0}};
    int c;
    double v;
    while ((c = getopt_long(argc, argv, "hc:", opts, nullptr)) != -1) {
        bool bad_number = false;
        switch (c) {
        case 'h': usage(stdout); exit(0);
        case URL: o->url = optarg; break;
        case 'c': o->config = optarg; break;
        case LOG: o->log = optarg; break;
        case RENDER: o->render = optarg; break;
        case OUT: o->out = optarg; break;
        case CALIB: o->calibration = optarg; break;
        case LUT: o->lut = optarg; break;
        case STEER: o->steer = optarg; break;
        case REFEREE: o->referee = true; break;
        case PLAYS: o->plays = optarg; break;
        case LAYERS: o->layers = optarg; break;
        case VIEW: o->view = optarg; break;
        case IMAGE: o->image = optarg; break;
        case SIZE:
            if (sscanf(optarg, "%dx%d", &o->width, &o->height) != 2 || o->width < 64 || o->height < 64 ||
                o->width > 8192 || o->height > 8192) {
                fprintf(stderr, "viewer: --size wants WxH between 64 and 8192, not '%s'\n", optarg);
                return -1;
            }
            break;
        case BARE: o->bare = true; break;
        case PAUSED: o->paused = true; break;
        case SEEK: bad_number = !number(optarg, &o->seek) || o->seek < 0; break;
        case SPEED: bad_number = !number(optarg, &o->speed) || o->speed <= 0; break;
        case FPS: bad_number = !number(optarg, &o->fps) || o->fps <= 0 || o->fps > 1000; break;
        case FROM: bad_number = !number(optarg, &o->from) || o->from < 0; break;
        case TO: bad_number = !number(optarg, &o->to) || o->to < 0; break;
        case AT: bad_number = !number(optarg, &o->at), o->one = true; break;
        case SLOW: bad_number = !number(optarg, &v) || v < 0 || v > 10000, o->slow_draw_ms = (int)v; break;
        default: usage(stderr); return -1;
        }
        if (bad_number) {
            const char *name = "?";
            for (const struct option *op = opts; op->name; op++)
                if (op->val == c)
                    name = op->name;
            fprintf(stderr, "viewer: --%s wants a number in range, not '%s'\n", name, optarg);
            return -1;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "viewer: unexpected argument '%s'\n", argv[optind]);
        return -1;
    }
    if (!o->render.empty() && o->out.empty()) {
        fprintf(stderr, "viewer: --render needs --out FILE.mp4|DIR|FILE.png\n");
        return -1;
    }
    if (o->view != "field" && o->view != "pixel") {
        fprintf(stderr, "viewer: --view is field or pixel, not '%s'\n", o->view.c_str());
        return -1;
    }
    if (o->image != "off" && o->image != "camera" && o->image != "classes") {
        fprintf(stderr, "viewer: --image is off, camera or classes, not '%s'\n", o->image.c_str());
        return -1;
    }
    return 0;
}

int scene_config(const Options &o, SceneConfig *cfg)
{
    char err[512];
    std::string path = o.config.empty() ? std::string(xb_config_dir()) + "/field-ssl2008.cfg" : o.config;
    xb_camera_params_t cam;
    if (xb_load_field_params(path.c_str(), &cfg->field, &cam, err, sizeof err) != 0) {
        fprintf(stderr, "viewer: %s\n", err);
        return -1;
    }
    if (!o.calibration.empty()) {
        if (xb_camera_read_yaml(o.calibration.c_str(), &cfg->camera, err, sizeof err) != 0) {
            fprintf(stderr, "viewer: %s\n", err);
            return -1;
        }
    } else {
        /* the simulator's default camera (sim-chain renders through it) */
        xb_camera_overhead(&cfg->camera, cam.width, cam.height, cam.height_above_field, &cfg->field);
    }
    cfg->has_camera = true;
    if (!o.lut.empty()) {
        FILE *f = fopen(o.lut.c_str(), "rb");
        if (!f) {
            fprintf(stderr, "viewer: %s: cannot open the LUT\n", o.lut.c_str());
            return -1;
        }
        fclose(f);
        cfg->lut_path = o.lut;
    }
    return 0;
}

/* The play names offered in the menu: the files of the plays directory, without extension. */
std::vector<std::string> list_plays(const Options &o)
{
    std::string dir = o.plays.empty() ? std::string(xb_config_dir()) + "/plays" : o.plays;
    std::vector<std::string> out;
    if (DIR *d = opendir(dir.c_str())) {
        while (struct dirent *e = readdir(d)) {
            std::string n = e->d_name;
            if (n.empty() || n[0] == '.')
                continue;
            out.push_back(n.substr(0, n.rfind('.')));
        }
        closedir(d);
    } else if (!o.plays.empty()) {
        fprintf(stderr, "viewer: %s: cannot read the plays directory\n", dir.c_str());
    }
    std::sort(out.begin(), out.end());
    return out;
}

int run_render(const Options &o, Scene &scene)
{
    RenderOptions r;
    r.log = o.render;
    r.out = o.out;
    r.fps = o.fps;
    r.width = o.width;
    r.height = o.height;
    r.from = o.from;
    r.to = o.to;
    r.at = o.at;
    r.one = o.one;
    RenderStats st;
    std::string err;
    if (render_log(r, scene, &st, &err) != 0) {
        fprintf(stderr, "viewer: %s\n", err.c_str());
        return 1;
    }
    if (r.one) {
        printf("viewer: %s: the log at %.2f s, painted in %.1f ms\n", r.out.c_str(), r.at, st.paint_seconds * 1e3);
        return 0;
    }
    printf("viewer: rendered %d frames at %.0f fps (%.2f s of log) in %.2f s wall, %.2f s cpu: %.1fx real time "
           "(%.1fx by cpu time); painting %.2f ms/frame, index %.3f s, lost events %lld, bad input %lld\n",
           st.frames, r.fps, st.log_seconds, st.wall_seconds, st.cpu_seconds,
           st.wall_seconds > 0 ? st.log_seconds / st.wall_seconds : 0.0,
           st.cpu_seconds > 0 ? st.log_seconds / st.cpu_seconds : 0.0, st.frames ? st.paint_seconds / st.frames * 1e3 : 0,
           st.index_seconds, (long long)st.lost_events, (long long)st.bad_input);
    return 0;
}

} // namespace

int main(int argc, char **argv)
{
    Options o;
    if (parse(argc, argv, &o) != 0)
        return 2;
    SceneConfig cfg;
    if (scene_config(o, &cfg) != 0)
        return 1;
    bool headless = !o.render.empty();
    if (headless && !getenv("QT_QPA_PLATFORM"))
        setenv("QT_QPA_PLATFORM", "offscreen", 1);

    Steering steering;
    if (!steering.parse(o.steer)) {
        fprintf(stderr, "viewer: --steer is YELLOW, BLUE, YELLOW,BLUE, both or none, not '%s'\n", o.steer.c_str());
        return 2;
    }
    steering.referee = o.referee;
    std::string err;
    LogIndex log;
    if (!o.log.empty()) {
        auto t0 = std::chrono::steady_clock::now();
        if (log.open(o.log, &err) != 0) {
            fprintf(stderr, "viewer: %s\n", err.c_str());
            return 1;
        }
        printf("viewer: %s: %zu events, %.1f s, indexed in %.3f s, %lld lost, %zu marks\n", o.log.c_str(), log.size(),
               (log.end_utime() - log.start_utime()) * 1e-6,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
               (long long)log.lost_events(), log.marks().size());
    }

    if (!headless && !getenv("QT_QPA_PLATFORM") && !getenv("DISPLAY") && !getenv("WAYLAND_DISPLAY")) {
        fprintf(stderr, "viewer: no display (DISPLAY is not set); pictures without one: --render LOG --out FILE\n");
        return 1;
    }

    /* Live, the LCM thread gets the signals through the harness; a log or a
     * render has no network, but takes the same harness for its clean stop. */
    LcmIo io;
    xb_proc_t quiet{};
    bool live = !headless && o.log.empty();
    if (live) {
        if (io.start(o.url, &err) != 0) {
            fprintf(stderr, "viewer: %s\n", err.c_str());
            return 1;
        }
    } else if (xb_proc_init(&quiet, "viewer", "memq://") != 0) {
        return 1;
    }

    std::unique_ptr<QGuiApplication> app;
    if (headless)
        app = std::make_unique<QGuiApplication>(argc, argv);
    else
        app = std::make_unique<QApplication>(argc, argv);

    Scene scene(cfg);
    if (!o.layers.empty() && !scene.set_layers(o.layers, &err)) {
        fprintf(stderr, "viewer: --layers: %s\n", err.c_str());
        return 2;
    }
    scene.set_mode(o.view == "pixel" ? ViewMode::PIXEL : ViewMode::FIELD);
    scene.set_image_mode(o.image == "off" ? 0 : o.image == "classes" ? 2 : 1);
    if (headless) {
        int rc = run_render(o, scene);
        xb_proc_destroy(&quiet);
        return rc;
    }

    WindowOptions wo;
    wo.bare = o.bare;
    wo.plays = list_plays(o);
    wo.seek = o.seek;
    wo.paused = o.paused;
    wo.speed = o.speed;
    wo.slow_draw_ms = o.slow_draw_ms;
    MainWindow win(wo, scene, steering, live ? &io : nullptr, o.log.empty() ? nullptr : &log);
    win.resize(o.width, o.height);
    win.show();
    QTimer stop_poll; /* SIGINT/SIGTERM set the harness's flag (the LCM thread stops on it too) */
    QObject::connect(&stop_poll, &QTimer::timeout, [] {
        if (xb_proc_stopping())
            QCoreApplication::quit();
    });
    stop_poll.start(100);
    printf("viewer: %s, steering %s%s\n", live ? "live" : "log", o.steer.c_str(), o.referee ? " + referee" : "");
    fflush(stdout);
    int rc = app->exec();
    io.stop();
    printf("viewer: received %lld messages, drew %lld frames, frames dropped %lld, queue dropped %lld, bad input %lld\n",
           (long long)io.received(), (long long)win.draws(), (long long)io.frames_dropped(), (long long)io.dropped(),
           (long long)win.world().bad_input());
    if (!live)
        xb_proc_destroy(&quiet);
    return rc;
}
