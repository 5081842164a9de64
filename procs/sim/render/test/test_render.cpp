/* Renderer: calibration YAML round trip, projection, determinism, and every
 * jersey marker where the projection of the true pose puts it (centroid of
 * the pixels nearest to the marker colour within 1 px), with and without
 * motion blur. */
#include "check_main.hpp"

#include <cmath>
#include <cstring>
#include <unistd.h>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "../jersey_layout.h"
#include "../render.h"

namespace {
struct Fixture {
    xb_field_params_t field;
    xb_camera_params_t cp;
    xb_camera_model_t cam;
};

Fixture load()
{
    Fixture f;
    char err[256];
    std::string path = std::string(xb_config_dir()) + "/field-ssl2008.cfg";
    ck_assert_msg(xb_load_field_params(path.c_str(), &f.field, &f.cp, err, sizeof err) == 0, "%s", err);
    xb_camera_overhead(&f.cam, f.cp.width, f.cp.height, f.cp.height_above_field, &f.field);
    return f;
}

/* Nominal colours as the renderer uses them (before lighting). */
const double kNominal[4][3] = {{235, 235, 235}, {60, 200, 70}, {240, 220, 40}, {30, 70, 220}};
const double kBlackish[3] = {25, 25, 25};

double dist2(const uint8_t *p, const double *c, double L)
{
    double s = 0;
    for (int i = 0; i < 3; i++)
        s += (p[i] - c[i] * L) * (p[i] - c[i] * L);
    return s;
}

/* Centroid of pixels within rad px of (u, v) closer to colour c than to black and the other nominal colours. */
bool colour_centroid(const std::vector<uint8_t> &img, int w, int h, double u, double v, double rad, int ci,
                     double *cu, double *cv_)
{
    double su = 0, sv = 0, n = 0;
    for (int y = (int)(v - rad); y <= (int)(v + rad) + 1; y++)
        for (int x = (int)(u - rad); x <= (int)(u + rad) + 1; x++) {
            if (x < 0 || y < 0 || x >= w || y >= h || std::hypot(x - u, y - v) > rad)
                continue;
            const uint8_t *p = &img[3 * ((size_t)y * w + x)];
            double L = 0.9, best = dist2(p, kBlackish, L);
            int arg = -1;
            for (int k = 0; k < 4; k++)
                if (dist2(p, kNominal[k], L) < best) {
                    best = dist2(p, kNominal[k], L);
                    arg = k;
                }
            if (arg == ci) {
                su += x;
                sv += y;
                n++;
            }
        }
    if (n < 3)
        return false;
    *cu = su / n;
    *cv_ = sv / n;
    return true;
}

void check_markers(double speed, double *worst, double k1 = 0.0)
{
    Fixture f = load();
    f.cam.dist[0] = k1;
    char err[256];
    xb_render_options_t opt;
    xb_render_options_default(&opt);
    xb_renderer_t *r = xb_renderer_create(&f.cam, &f.field, &opt, err, sizeof err);
    ck_assert_msg(r != nullptr, "%s", err);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(-2.8, 2.8), uy(-1.8, 1.8), ua(-M_PI, M_PI);
    xb_render_scene_t sc{};
    sc.seed = 3;
    for (int k = 0; k < 12; k++) {
        xb_render_robot_t &rb = sc.robots[sc.num_robots++];
        rb.team = k % 2;
        rb.id = k;
        /* a grid keeps the robots apart */
        rb.x = -2.5 + (k % 6) * 1.0 + 0.2 * ux(rng) / 2.8;
        rb.y = -1.2 + (k / 6) * 2.4 + 0.2 * uy(rng) / 1.8;
        rb.phi = ua(rng);
        double dir = ua(rng);
        rb.vx = speed * std::cos(dir);
        rb.vy = speed * std::sin(dir);
    }
    std::vector<uint8_t> img((size_t)f.cam.width * f.cam.height * 3);
    ck_assert_int_eq(xb_renderer_render(r, &sc, img.data(), (size_t)f.cam.width * 3), 0);
    for (int k = 0; k < sc.num_robots; k++) {
        const xb_render_robot_t &rb = sc.robots[k];
        for (int m = -1; m < 4; m++) {
            double lx = m < 0 ? 0 : XB_BIT_MARKER_POS[m][0], ly = m < 0 ? 0 : XB_BIT_MARKER_POS[m][1];
            double c = std::cos(rb.phi), s = std::sin(rb.phi), u, v, cu, cv_;
            xb_camera_project(&f.cam, rb.x + c * lx - s * ly, rb.y + s * lx + c * ly, XB_ROBOT_TOP, &u, &v);
            int ci = m < 0 ? 2 + rb.team : ((rb.id >> m) & 1);
            double rad = (m < 0 ? XB_TEAM_MARKER_RADIUS : XB_BIT_MARKER_RADIUS) * f.cam.fx / 3.85 + 1.0;
            ck_assert_msg(colour_centroid(img, f.cam.width, f.cam.height, u, v, rad, ci, &cu, &cv_),
                          "robot %d marker %d: colour %d not found at (%.1f, %.1f)", k, m, ci, u, v);
            const uint8_t *p = &img[3 * ((size_t)std::lround(v) * f.cam.width + std::lround(u))];
            ck_assert_msg(dist2(p, kNominal[ci], 0.9) < dist2(p, kBlackish, 0.9),
                          "robot %d marker %d: centre pixel (%d,%d,%d) is not colour %d", k, m, p[0], p[1], p[2], ci);
            double e = std::hypot(cu - u, cv_ - v);
            *worst = std::max(*worst, e);
            ck_assert_msg(e <= 1.0, "robot %d marker %d: centroid (%.2f, %.2f) vs projection (%.2f, %.2f)", k, m, cu,
                          cv_, u, v);
        }
    }
    xb_renderer_destroy(r);
}
} // namespace

START_TEST(yaml_round_trip)
{
    Fixture f = load();
    f.cam.dist[0] = -0.12;
    f.cam.dist[1] = 0.03;
    char err[256], path[] = "/tmp/xb-cam-XXXXXX";
    int fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    close(fd);
    ck_assert_msg(xb_camera_write_yaml(&f.cam, path, err, sizeof err) == 0, "%s", err);
    xb_camera_model_t back;
    ck_assert_msg(xb_camera_read_yaml(path, &back, err, sizeof err) == 0, "%s", err);
    ck_assert_int_eq(back.width, f.cam.width);
    ck_assert_double_eq_tol(back.fx, f.cam.fx, 1e-9);
    ck_assert_double_eq_tol(back.dist[0], -0.12, 1e-12);
    ck_assert_double_eq_tol(back.rvec[0], M_PI, 1e-12);
    ck_assert_double_eq_tol(back.tvec[2], f.cp.height_above_field, 1e-12);
    /* project then back-project on the same plane returns the point */
    double u, v, x, y;
    xb_camera_project(&back, 1.3, -0.7, 0.15, &u, &v);
    ck_assert_int_eq(xb_camera_backproject(&back, u, v, 0.15, &x, &y), 0);
    ck_assert_double_eq_tol(x, 1.3, 1e-6);
    ck_assert_double_eq_tol(y, -0.7, 1e-6);
    /* field +x is image right, +y image up, centre spot at the principal point */
    xb_camera_project(&back, 0, 0, 0, &u, &v);
    ck_assert_double_eq_tol(u, back.cx, 1e-6);
    double u2, v2;
    xb_camera_project(&back, 1, 1, 0, &u2, &v2);
    ck_assert(u2 > u && v2 < v);
    /* a file that is not a calibration */
    FILE *fp = fopen(path, "w");
    fputs("%YAML:1.0\n---\ncamera_matrix: 3\n", fp);
    fclose(fp);
    ck_assert_int_eq(xb_camera_read_yaml(path, &back, err, sizeof err), -1);
    ck_assert(strstr(err, "camera_matrix") != nullptr);
    unlink(path);
    ck_assert_int_eq(xb_camera_read_yaml("/nonexistent/cam.yaml", &back, err, sizeof err), -1);
    ck_assert(strstr(err, "/nonexistent/cam.yaml") != nullptr);
}
END_TEST

START_TEST(markers_static)
{
    double worst = 0;
    check_markers(0.0, &worst);
    printf("static: worst marker centroid error %.3f px\n", worst);
}
END_TEST

START_TEST(markers_blurred)
{
    double worst = 0;
    check_markers(3.0, &worst);
    printf("3 m/s, 1/120 s: worst marker centroid error %.3f px\n", worst);
}
END_TEST

START_TEST(markers_distorted)
{
    double worst = 0;
    check_markers(1.0, &worst, -0.12);
    printf("k1 -0.12, 1 m/s: worst marker centroid error %.3f px\n", worst);
}
END_TEST

START_TEST(deterministic)
{
    Fixture f = load();
    char err[256];
    xb_renderer_t *r = xb_renderer_create(&f.cam, &f.field, nullptr, err, sizeof err);
    ck_assert(r);
    xb_render_scene_t sc{};
    sc.num_robots = 1;
    sc.robots[0] = {1, 5, 0.5, 0.3, 1.0, 1.0, 0.5, 2.0};
    sc.ball = {1, -0.4, 0.2, 0.0215, 2.0, 0.0};
    sc.seed = 11;
    size_t n = (size_t)f.cam.width * f.cam.height * 3;
    std::vector<uint8_t> a(n), b(n), c(n);
    xb_renderer_render(r, &sc, a.data(), f.cam.width * 3);
    xb_renderer_render(r, &sc, b.data(), f.cam.width * 3);
    sc.seed = 12;
    xb_renderer_render(r, &sc, c.data(), f.cam.width * 3);
    ck_assert(a == b);
    ck_assert(a != c);
    /* the ball is orange where it is projected */
    double u, v;
    xb_camera_project(&f.cam, -0.4, 0.2, 0.0215, &u, &v);
    const uint8_t *p = &a[3 * ((size_t)std::lround(v) * f.cam.width + std::lround(u))];
    ck_assert_msg(p[0] > 180 && p[1] > 60 && p[1] < 140 && p[2] < 60, "ball pixel (%d,%d,%d)", p[0], p[1], p[2]);
    /* bad arguments */
    sc.num_robots = XB_RENDER_MAX_ROBOTS + 1;
    ck_assert_int_eq(xb_renderer_render(r, &sc, a.data(), f.cam.width * 3), -1);
    sc.num_robots = 1;
    ck_assert_int_eq(xb_renderer_render(r, &sc, a.data(), 10), -1);
    xb_renderer_destroy(r);
    xb_camera_model_t bad = f.cam;
    bad.width = 0;
    ck_assert(xb_renderer_create(&bad, &f.field, nullptr, err, sizeof err) == nullptr);
}
END_TEST

/* The uneven light: off by default (the frames of before, byte for byte);
 * with a ramp the carpet is 1+F in the upper left and 1-F in the lower
 * right corner against the centre (times the radial fall-off), with a tint
 * red/blue rises on the left and falls on the right; out-of-range options
 * are refused. */
START_TEST(uneven_light)
{
    Fixture f = load();
    char err[256];
    xb_render_options_t opt;
    xb_render_options_default(&opt);
    ck_assert(opt.light_ramp == 0 && opt.light_tint == 0);
    opt.noise_sigma = 0;
    xb_render_scene_t sc{};
    size_t n = (size_t)f.cam.width * f.cam.height * 3;
    std::vector<uint8_t> flat(n), lit(n);
    xb_renderer_t *r0 = xb_renderer_create(&f.cam, &f.field, &opt, err, sizeof err);
    opt.light_ramp = 0.3;
    opt.light_tint = 0.15;
    xb_renderer_t *r1 = xb_renderer_create(&f.cam, &f.field, &opt, err, sizeof err);
    ck_assert(r0 && r1);
    xb_renderer_render(r0, &sc, flat.data(), f.cam.width * 3);
    xb_renderer_render(r1, &sc, lit.data(), f.cam.width * 3);
    auto px = [&](const std::vector<uint8_t> &img, int u, int v) { return &img[3 * ((size_t)v * f.cam.width + u)]; };
    int w = f.cam.width - 1, h = f.cam.height - 1, cu = w / 2 + 20, cv_ = h / 2 + 20; /* carpet inside the centre circle */
    double g_ul = px(lit, 2, 2)[1], g_lr = px(lit, w - 2, h - 2)[1], g_c = px(lit, cu, cv_)[1];
    /* the light of render.h at pixel (u, v): radial fall-off, ramp along the diagonal, a third of the tint in green */
    auto green_light = [&](int u, int v) {
        double du = u - f.cam.cx, dv = v - f.cam.cy, r2 = (du * du + dv * dv) / (f.cam.cx * f.cam.cx + f.cam.cy * f.cam.cy);
        double diag = 1.0 - (double)u / w - (double)v / h, warm = 1.0 - 2.0 * u / w;
        return (1 - 0.15 * r2) * (1 + 0.3 * diag) * (1 + 0.15 * warm / 3);
    };
    double want_ul = green_light(2, 2) / green_light(cu, cv_), want_lr = green_light(w - 2, h - 2) / green_light(cu, cv_);
    printf("green of the carpet: upper left %.0f, centre %.0f, lower right %.0f; ratios %.3f %.3f, of the light %.3f %.3f\n",
           g_ul, g_c, g_lr, g_ul / g_c, g_lr / g_c, want_ul, want_lr);
    ck_assert(std::fabs(g_ul / g_c - want_ul) < 0.02 && std::fabs(g_lr / g_c - want_lr) < 0.02);
    ck_assert(want_ul > 1.1 && want_lr < 0.6);
    const uint8_t *l = px(lit, 2, cv_), *rr = px(lit, w - 2, cv_);
    double warm = (double)l[0] / l[2], cool = (double)rr[0] / rr[2], neutral = (double)px(flat, 2, cv_)[0] / px(flat, 2, cv_)[2];
    printf("red/blue of the carpet: left %.2f, right %.2f, without tint %.2f\n", warm, cool, neutral);
    ck_assert(warm > 1.25 * neutral && cool < 0.8 * neutral);
    xb_renderer_destroy(r0);
    xb_renderer_destroy(r1);
    for (double bad : {1.5, -1.0, (double)NAN}) {
        opt.light_ramp = bad;
        ck_assert(xb_renderer_create(&f.cam, &f.field, &opt, err, sizeof err) == nullptr);
        ck_assert(strstr(err, "ramp") != nullptr);
    }
}
END_TEST

int main(void)
{
    return xb_check_main("render",
                         {yaml_round_trip, markers_static, markers_blurred, markers_distorted, deterministic, uneven_light});
}
