/* Scenes, rendering and truth labels of scenes.hpp. */
#include "scenes.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

#include "../../sim/render/jersey_layout.h"

namespace xbv_test {

World::World(int width, int height, double k1, double tilt, double light_ramp, double light_tint)
{
    char err[256];
    std::string path = std::string(xb_config_dir()) + "/field-ssl2008.cfg";
    if (xb_load_field_params(path.c_str(), &field, &cp, err, sizeof err))
        throw std::runtime_error(err);
    xb_camera_overhead(&cam, width ? width : cp.width, height ? height : cp.height, cp.height_above_field, &field);
    cam.dist[0] = k1;
    cam.rvec[1] = tilt; /* a small extra rotation of the overhead camera */
    xb_render_options_t opt;
    xb_render_options_default(&opt);
    opt.shutter = cp.shutter;
    opt.light_ramp = light_ramp;
    opt.light_tint = light_tint;
    renderer = xb_renderer_create(&cam, &field, &opt, err, sizeof err);
    if (!renderer)
        throw std::runtime_error(err);
}

World::~World() { xb_renderer_destroy(renderer); }

std::vector<uint8_t> World::render(const xb_render_scene_t &s) const
{
    std::vector<uint8_t> img((size_t)cam.width * cam.height * 3);
    xb_renderer_render(renderer, &s, img.data(), (size_t)cam.width * 3);
    return img;
}

static const double kHalfX = 2.85, kHalfY = 1.85; /* robot centres stay inside the lines */

xb_render_scene_t random_scene(std::mt19937 &rng, int n_per_team, double vmin, double vmax, bool ball)
{
    std::uniform_real_distribution<double> ux(-kHalfX, kHalfX), uy(-kHalfY, kHalfY), ua(-M_PI, M_PI),
        uv(vmin, vmax), uw(-3.0, 3.0);
    xb_render_scene_t s{};
    s.seed = rng();
    for (int team = 0; team < 2; team++) {
        std::vector<int> ids(16);
        for (int i = 0; i < 16; i++)
            ids[i] = i;
        std::shuffle(ids.begin(), ids.end(), rng);
        for (int k = 0; k < n_per_team; k++) {
            xb_render_robot_t r{};
            for (bool ok = false; !ok;) {
                r.x = ux(rng);
                r.y = uy(rng);
                ok = true;
                for (int j = 0; j < s.num_robots; j++)
                    ok = ok && std::hypot(r.x - s.robots[j].x, r.y - s.robots[j].y) >= 0.22;
            }
            r.team = team;
            r.id = ids[k];
            r.phi = ua(rng);
            double v = uv(rng), dir = ua(rng);
            r.vx = v * std::cos(dir);
            r.vy = v * std::sin(dir);
            r.omega = uw(rng);
            s.robots[s.num_robots++] = r;
        }
    }
    if (ball) {
        for (bool ok = false; !ok;) {
            s.ball = {1, ux(rng), uy(rng), XB_BALL_RADIUS, uv(rng), uv(rng)};
            ok = true;
            for (int j = 0; j < s.num_robots; j++)
                ok = ok && std::hypot(s.ball.x - s.robots[j].x, s.ball.y - s.robots[j].y) >= 0.15;
        }
    }
    return s;
}

static void bounce(double &p, double &v, double lim)
{
    if (p > lim) {
        p = 2 * lim - p;
        v = -v;
    } else if (p < -lim) {
        p = -2 * lim - p;
        v = -v;
    }
}

void advance(xb_render_scene_t &s, double dt, const xb_field_params_t &)
{
    for (int k = 0; k < s.num_robots; k++) {
        xb_render_robot_t &r = s.robots[k];
        r.x += r.vx * dt;
        r.y += r.vy * dt;
        r.phi = std::remainder(r.phi + r.omega * dt, 2 * M_PI);
        bounce(r.x, r.vx, kHalfX);
        bounce(r.y, r.vy, kHalfY);
    }
    /* Robots pass through each other here; a frame with overlapping robots is not a valid scene. */
    s.seed = s.seed * 6364136223846793005ull + 1442695040888963407ull;
}

static xbv::Region disc(const World &w, double x, double y, double z, double r_m, int cls)
{
    double u, v, u2, v2;
    xb_camera_project(&w.cam, x, y, z, &u, &v);
    xb_camera_project(&w.cam, x + r_m, y, z, &u2, &v2);
    xbv::Region g;
    g.cls = cls;
    int rad = std::max(1, (int)std::floor(std::hypot(u2 - u, v2 - v)));
    cv::ellipse2Poly(cv::Point((int)std::lround(u), (int)std::lround(v)), cv::Size(rad, rad), 0, 0, 360, 20, g.poly);
    return g;
}

std::vector<xbv::Region> truth_regions(const World &w, const xb_render_scene_t &s)
{
    std::vector<xbv::Region> out;
    for (int k = 0; k < s.num_robots; k++) {
        const xb_render_robot_t &r = s.robots[k];
        double c = std::cos(r.phi), sn = std::sin(r.phi);
        auto at = [&](double lx, double ly, double rad, int cls) {
            out.push_back(disc(w, r.x + c * lx - sn * ly, r.y + sn * lx + c * ly, XB_ROBOT_TOP, rad, cls));
        };
        at(0, 0, 0.6 * XB_TEAM_MARKER_RADIUS, r.team ? XB_CLASS_BLUE : XB_CLASS_YELLOW);
        for (int b = 0; b < 4; b++)
            at(XB_BIT_MARKER_POS[b][0], XB_BIT_MARKER_POS[b][1], 0.6 * XB_BIT_MARKER_RADIUS,
               (r.id >> b) & 1 ? XB_CLASS_GREEN : XB_CLASS_WHITE);
        at(0.072, 0, 0.012, XB_CLASS_BLACK);
        at(-0.076, 0, 0.010, XB_CLASS_BLACK);
    }
    if (s.ball.visible)
        out.push_back(disc(w, s.ball.x, s.ball.y, s.ball.z, 0.6 * XB_BALL_RADIUS, XB_CLASS_ORANGE));
    /* Carpet: spots on a grid away from the robots, the ball and the lines. */
    for (double x = -3.2; x <= 3.2; x += 0.37)
        for (double y = -2.2; y <= 2.2; y += 0.41) {
            bool ok = std::fabs(std::fabs(x) - w.field.length / 2) > 0.06 && std::fabs(std::fabs(y) - w.field.width / 2) > 0.06 &&
                      std::fabs(x) > 0.06 && std::fabs(std::hypot(x, y) - w.field.center_circle_radius) > 0.06 &&
                      std::fabs(x) < w.field.length / 2 - 0.6;
            for (int k = 0; k < s.num_robots && ok; k++)
                ok = std::hypot(x - s.robots[k].x, y - s.robots[k].y) > 0.3;
            if (ok && s.ball.visible)
                ok = std::hypot(x - s.ball.x, y - s.ball.y) > 0.1;
            if (ok)
                out.push_back(disc(w, x, y, 0, 0.03, XB_CLASS_CARPET));
        }
    return out;
}

xbv_lut_t teach_rendered(const World &w, int frames, unsigned seed, const xbv::ModelParams &mp, int bits,
                         const Convert &convert)
{
    std::mt19937 rng(seed);
    xbv::Teacher t;
    for (int f = 0; f < frames; f++) {
        xb_render_scene_t s = random_scene(rng, 8, 0.0, 0.5, true);
        std::vector<uint8_t> img = w.render(s);
        cv::Mat m = convert ? convert(img) : cv::Mat(w.cam.height, w.cam.width, CV_8UC3, img.data());
        t.add(m, truth_regions(w, s));
    }
    xbv_lut_t lut;
    if (xbv_lut_init(&lut, bits))
        throw std::runtime_error("lut");
    t.model(mp).build_lut(&lut);
    return lut;
}

/* Two robots and the ball near the centre, at rest: what a user puts down to teach. */
xb_render_scene_t teaching_scene()
{
    xb_render_scene_t s{};
    s.num_robots = 2;
    s.robots[0] = {0, 9, -0.22, 0.12, 0.3, 0, 0, 0};  /* yellow 9: bits 0, 3 green, 1, 2 white */
    s.robots[1] = {1, 6, 0.22, -0.10, -1.0, 0, 0, 0}; /* blue 6 */
    s.ball = {1, 0.02, -0.32, XB_BALL_RADIUS, 0, 0};
    s.seed = 99;
    return s;
}

xb_frame_t rgb_frame(const World &w, std::vector<uint8_t> &img, int64_t utime)
{
    xb_frame_t f{};
    f.utime = utime;
    f.width = w.cam.width;
    f.height = w.cam.height;
    f.stride = w.cam.width * 3;
    f.pixel_format = XB_FRAME_T_PIXEL_RGB8;
    f.size = (int32_t)img.size();
    f.data = img.data();
    return f;
}

static xbv::Region clicked(const World &w, int cls, double x, double y, double z, int radius = xbv::kPointRadius)
{
    double u, v;
    xb_camera_project(&w.cam, x, y, z, &u, &v);
    xbv::Region r;
    r.cls = cls;
    cv::ellipse2Poly(cv::Point((int)std::lround(u), (int)std::lround(v)), cv::Size(radius, radius), 0, 0, 360, 10,
                     r.poly);
    return r;
}

/* One click per class on the teaching scene: marker centres, the ball, a black spot, a carpet spot. */
std::vector<xbv::Region> clicks(const World &w, const xb_render_scene_t &s)
{
    auto on_robot = [&](const xb_render_robot_t &r, double lx, double ly, int cls) {
        double c = std::cos(r.phi), sn = std::sin(r.phi);
        return clicked(w, cls, r.x + c * lx - sn * ly, r.y + sn * lx + c * ly, XB_ROBOT_TOP);
    };
    const xb_render_robot_t &y = s.robots[0], &b = s.robots[1];
    return {on_robot(y, 0, 0, XB_CLASS_YELLOW),
            on_robot(b, 0, 0, XB_CLASS_BLUE),
            on_robot(y, XB_BIT_MARKER_POS[0][0], XB_BIT_MARKER_POS[0][1], XB_CLASS_GREEN),
            on_robot(y, XB_BIT_MARKER_POS[1][0], XB_BIT_MARKER_POS[1][1], XB_CLASS_WHITE),
            on_robot(y, 0.06, 0, XB_CLASS_BLACK),
            clicked(w, XB_CLASS_ORANGE, s.ball.x, s.ball.y, s.ball.z),
            clicked(w, XB_CLASS_CARPET, 0.0, 0.40, 0.0, 2 * xbv::kPointRadius)};
}

} // namespace xbv_test
