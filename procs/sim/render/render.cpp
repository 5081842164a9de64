/* The renderer of render.h.  Per pixel it keeps the undistorted normalised
 * image coordinates (computed once with cv::undistortPoints), so any plane
 * or ray test is a few multiplies.  The static carpet and lines are drawn
 * once at create (2x2 supersampled, lit); a frame is that background copied,
 * the ball and robots composited in their own small patches from N
 * sub-frame samples spread over the shutter and the pixel area (motion blur
 * and anti-aliasing in one), then noise from a precomputed Gaussian table. */
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "field_lines.hpp"
#include "jersey_layout.h"
#include "render.h"

namespace {
struct Rgb {
    float r, g, b;
};
const Rgb kCarpet{50, 105, 55}, kLine{225, 228, 225}, kWhite{235, 235, 235}, kGreen{60, 200, 70},
    kOrange{250, 120, 20}, kYellow{240, 220, 40}, kBlue{30, 70, 220}, kBlack{25, 25, 25}, kSide{35, 35, 35};
constexpr int kNoiseSlack = 8192;

struct Vec3 {
    double x, y, z;
};
} // namespace

struct xb_renderer {
    xb_camera_model_t cam;
    xb_field_params_t field;
    xb_render_options_t opt;
    int w, h;
    double R[9];                 /* world -> camera */
    Vec3 C;                      /* camera centre, field frame */
    std::vector<float> nx, ny;   /* undistorted normalised coordinates per pixel */
    std::vector<float> light;    /* light factor per pixel and channel (R, G, B) */
    std::vector<uint8_t> bg;     /* lit static field, RGB */
    std::vector<uint8_t> scene;  /* current frame before noise */
    std::vector<int8_t> noise;   /* Gaussian table, w*h*3 + kNoiseSlack */
    std::vector<double> st, sx, sy; /* per sample: time offset, pixel offset */
};

static Vec3 ray_dir(const xb_renderer *r, int u, int v, double ox, double oy)
{
    int i = v * r->w + u;
    int ur = u + 1 < r->w ? 1 : -1, vr = v + 1 < r->h ? r->w : -r->w;
    double du = ur > 0 ? 1 : -1, dv = vr > 0 ? 1 : -1;
    double xn = r->nx[i] + ox * (r->nx[i + ur] - r->nx[i]) / du + oy * (r->nx[i + vr] - r->nx[i]) / dv;
    double yn = r->ny[i] + ox * (r->ny[i + ur] - r->ny[i]) / du + oy * (r->ny[i + vr] - r->ny[i]) / dv;
    const double *R = r->R; /* R^T * (xn, yn, 1) */
    return {R[0] * xn + R[3] * yn + R[6], R[1] * xn + R[4] * yn + R[7], R[2] * xn + R[5] * yn + R[8]};
}

/* Point of the ray on the plane at height z (the camera is above every plane we draw). */
static bool on_plane(const xb_renderer *r, const Vec3 &d, double z, double *x, double *y)
{
    if (std::fabs(d.z) < 1e-12)
        return false;
    double s = (z - r->C.z) / d.z;
    if (s <= 0)
        return false;
    *x = r->C.x + s * d.x;
    *y = r->C.y + s * d.y;
    return true;
}

void xb_render_options_default(xb_render_options_t *opt)
{
    opt->shutter = 1.0 / 120.0;
    opt->subframes = 8;
    opt->noise_sigma = 2.5;
    opt->light_gradient = 0.15;
    opt->light_ramp = 0;
    opt->light_tint = 0;
}

static double halton(int i, int base)
{
    double f = 1, x = 0;
    for (; i > 0; i /= base) {
        f /= base;
        x += f * (i % base);
    }
    return x;
}

static void setup_geometry(xb_renderer *r)
{
    const xb_camera_model_t &c = r->cam;
    cv::Matx33d R;
    cv::Rodrigues(cv::Vec3d(c.rvec), R);
    for (int i = 0; i < 9; i++)
        r->R[i] = R.val[i];
    cv::Vec3d Cw = -(R.t() * cv::Vec3d(c.tvec));
    r->C = {Cw[0], Cw[1], Cw[2]};
    std::vector<cv::Point2f> px((size_t)r->w * r->h), norm;
    for (int v = 0; v < r->h; v++)
        for (int u = 0; u < r->w; u++)
            px[(size_t)v * r->w + u] = cv::Point2f((float)u, (float)v);
    cv::Mat K = (cv::Mat_<double>(3, 3) << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
    cv::undistortPoints(px, norm, K, cv::Mat(1, 5, CV_64F, (void *)c.dist));
    r->nx.resize(px.size());
    r->ny.resize(px.size());
    for (size_t i = 0; i < px.size(); i++) {
        r->nx[i] = norm[i].x;
        r->ny[i] = norm[i].y;
    }
}

/* Light factors (R, G, B) at pixel (u, v): radial fall-off, a linear ramp
 * along the diagonal (or the built-in slight slope) and the colour tint. */
static void light_at(const xb_renderer *r, int u, int v, float out[3])
{
    const xb_render_options_t &o = r->opt;
    double du = u - r->cam.cx, dv = v - r->cam.cy, rmax2 = r->cam.cx * r->cam.cx + r->cam.cy * r->cam.cy;
    double radial = o.light_gradient * (du * du + dv * dv) / rmax2;
    /* diag: +1 in the upper left corner, -1 in the lower right */
    double diag = 1.0 - (double)u / (r->w - 1) - (double)v / (r->h - 1);
    double L = o.light_ramp != 0 ? (1.0 - radial) * (1.0 + o.light_ramp * diag)
                                 : 1.0 - radial - 0.04 * (du + dv) / (r->w + r->h); /* the frames of before */
    double warm = 1.0 - 2.0 * u / (r->w - 1); /* +1 left edge (warm), -1 right edge (cool) */
    double t = o.light_tint * warm;
    out[0] = (float)(L * (1 + t));
    out[1] = (float)(L * (1 + t / 3));
    out[2] = (float)(L * (1 - t));
}

static void setup_background(xb_renderer *r)
{
    xb_field_lines lines(r->field);
    r->light.resize((size_t)r->w * r->h * 3);
    r->bg.resize((size_t)r->w * r->h * 3);
    for (int v = 0; v < r->h; v++)
        for (int u = 0; u < r->w; u++) {
            size_t i = (size_t)v * r->w + u;
            float *L = &r->light[3 * i];
            light_at(r, u, v, L);
            double cover = 0;
            for (int s = 0; s < 4; s++) {
                double x, y;
                Vec3 d = ray_dir(r, u, v, (s & 1) ? 0.25 : -0.25, (s & 2) ? 0.25 : -0.25);
                if (on_plane(r, d, 0.0, &x, &y) && lines.distance(x, y) <= r->field.line_width * 0.5)
                    cover += 0.25;
            }
            Rgb c{(float)(kCarpet.r + cover * (kLine.r - kCarpet.r)), (float)(kCarpet.g + cover * (kLine.g - kCarpet.g)),
                  (float)(kCarpet.b + cover * (kLine.b - kCarpet.b))};
            r->bg[3 * i + 0] = (uint8_t)std::clamp(c.r * L[0] + 0.5, 0.0, 255.0);
            r->bg[3 * i + 1] = (uint8_t)std::clamp(c.g * L[1] + 0.5, 0.0, 255.0);
            r->bg[3 * i + 2] = (uint8_t)std::clamp(c.b * L[2] + 0.5, 0.0, 255.0);
        }
}

xb_renderer_t *xb_renderer_create(const xb_camera_model_t *cam, const xb_field_params_t *field,
                                  const xb_render_options_t *opt, char *err, size_t errlen)
{
    if (!cam || !field || cam->width < 8 || cam->height < 8 || cam->width > 8192 || cam->height > 8192 || cam->fx <= 0 ||
        cam->fy <= 0) {
        snprintf(err, errlen, "renderer: bad camera model (size %dx%d)", cam ? cam->width : 0, cam ? cam->height : 0);
        return nullptr;
    }
    xb_render_options_t o;
    xb_render_options_default(&o);
    if (opt)
        o = *opt;
    if (o.subframes < 1 || o.subframes > 64 || !(o.shutter >= 0) || !(o.noise_sigma >= 0) || o.noise_sigma > 40 ||
        !(std::fabs(o.light_gradient) <= 0.9) || !(std::fabs(o.light_ramp) <= 0.9) || !(std::fabs(o.light_tint) <= 0.9)) {
        snprintf(err, errlen,
                 "renderer: bad options (subframes %d, shutter %g, noise %g, light gradient %g, ramp %g, tint %g)",
                 o.subframes, o.shutter, o.noise_sigma, o.light_gradient, o.light_ramp, o.light_tint);
        return nullptr;
    }
    auto *r = new xb_renderer{};
    r->cam = *cam;
    r->field = *field;
    r->opt = o;
    r->w = cam->width;
    r->h = cam->height;
    setup_geometry(r);
    setup_background(r);
    r->scene.resize(r->bg.size());
    r->noise.resize(r->bg.size() + kNoiseSlack);
    std::mt19937_64 rng(0x5eed);
    std::normal_distribution<double> g(0.0, o.noise_sigma);
    for (auto &n : r->noise)
        n = (int8_t)std::clamp(std::lround(g(rng)), -127L, 127L);
    for (int k = 0; k < o.subframes; k++) {
        r->st.push_back(((k + 0.5) / o.subframes - 0.5) * o.shutter);
        r->sx.push_back(halton(k + 1, 2) - 0.5);
        r->sy.push_back(halton(k + 1, 3) - 0.5);
    }
    return r;
}

void xb_renderer_destroy(xb_renderer_t *r) { delete r; }
const xb_camera_model_t *xb_renderer_camera(const xb_renderer_t *r) { return &r->cam; }

namespace {
struct Box {
    int u0, v0, u1, v1;
};

/* Pixel box covering the discs of radius rad around the given field points. */
Box patch_of(const xb_renderer *r, const double (*pts)[3], int n, double rad)
{
    std::vector<cv::Point3d> obj;
    for (int i = 0; i < n; i++)
        for (int k = 0; k < 4; k++)
            obj.emplace_back(pts[i][0] + ((k & 1) ? rad : -rad), pts[i][1] + ((k & 2) ? rad : -rad), pts[i][2]);
    std::vector<cv::Point2d> img;
    const xb_camera_model_t &c = r->cam;
    cv::Mat K = (cv::Mat_<double>(3, 3) << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
    cv::projectPoints(obj, cv::Mat(3, 1, CV_64F, (void *)c.rvec), cv::Mat(3, 1, CV_64F, (void *)c.tvec), K,
                      cv::Mat(1, 5, CV_64F, (void *)c.dist), img);
    Box b{r->w, r->h, -1, -1};
    for (const cv::Point2d &p : img) {
        b.u0 = std::min(b.u0, (int)std::floor(p.x) - 2);
        b.v0 = std::min(b.v0, (int)std::floor(p.y) - 2);
        b.u1 = std::max(b.u1, (int)std::ceil(p.x) + 2);
        b.v1 = std::max(b.v1, (int)std::ceil(p.y) + 2);
    }
    b.u0 = std::max(b.u0, 0);
    b.v0 = std::max(b.v0, 0);
    b.u1 = std::min(b.u1, r->w - 1);
    b.v1 = std::min(b.v1, r->h - 1);
    return b;
}

/* Colour of the robot top at robot-frame point (lx, ly) inside the disc. */
Rgb jersey_colour(const xb_render_robot_t &rb, double lx, double ly)
{
    if (lx * lx + ly * ly <= XB_TEAM_MARKER_RADIUS * XB_TEAM_MARKER_RADIUS)
        return rb.team == 0 ? kYellow : kBlue;
    for (int b = 0; b < 4; b++) {
        double dx = lx - XB_BIT_MARKER_POS[b][0], dy = ly - XB_BIT_MARKER_POS[b][1];
        if (dx * dx + dy * dy <= XB_BIT_MARKER_RADIUS * XB_BIT_MARKER_RADIUS)
            return (rb.id >> b) & 1 ? kGreen : kWhite;
    }
    return kBlack;
}

/* The robot seen along ray d at time t: top colour, black side, or nothing. */
bool robot_sample(const xb_renderer *r, const xb_render_robot_t &rb, const Vec3 &d, double t, Rgb *out)
{
    double xt, yt, xb, yb;
    if (!on_plane(r, d, XB_ROBOT_TOP, &xt, &yt) || !on_plane(r, d, 0.0, &xb, &yb))
        return false;
    double px = rb.x + rb.vx * t, py = rb.y + rb.vy * t, phi = rb.phi + rb.omega * t;
    double dx = xt - px, dy = yt - py;
    const double R2 = XB_ROBOT_RADIUS * XB_ROBOT_RADIUS;
    if (dx * dx + dy * dy <= R2) {
        double c = std::cos(phi), s = std::sin(phi);
        *out = jersey_colour(rb, c * dx + s * dy, -s * dx + c * dy);
        return true;
    }
    /* Side wall: the ray between the top and floor planes passes within the radius. */
    double sx = xb - xt, sy = yb - yt, len2 = sx * sx + sy * sy;
    double f = len2 > 0 ? std::clamp(-(dx * sx + dy * sy) / len2, 0.0, 1.0) : 0.0;
    double ex = dx + f * sx, ey = dy + f * sy;
    if (ex * ex + ey * ey <= R2) {
        *out = kSide;
        return true;
    }
    return false;
}

bool ball_sample(const xb_renderer *r, const xb_render_ball_t &b, const Vec3 &d, double t, Rgb *out)
{
    Vec3 c{b.x + b.vx * t - r->C.x, b.y + b.vy * t - r->C.y, b.z - r->C.z};
    double dd = d.x * d.x + d.y * d.y + d.z * d.z, cd = c.x * d.x + c.y * d.y + c.z * d.z;
    double cc = c.x * c.x + c.y * c.y + c.z * c.z;
    if (cd <= 0 || cc - cd * cd / dd > XB_BALL_RADIUS * XB_BALL_RADIUS)
        return false;
    *out = kOrange;
    return true;
}

template <class Sampler> void composite(xb_renderer *r, Box b, Sampler sample)
{
    int n = (int)r->st.size();
    for (int v = b.v0; v <= b.v1; v++)
        for (int u = b.u0; u <= b.u1; u++) {
            size_t i = (size_t)v * r->w + u;
            uint8_t *px = &r->scene[3 * i];
            const float *L = &r->light[3 * i];
            double acc[3] = {0, 0, 0};
            int hits = 0;
            for (int k = 0; k < n; k++) {
                Rgb c;
                if (!sample(ray_dir(r, u, v, r->sx[k], r->sy[k]), r->st[k], &c))
                    continue;
                hits++;
                acc[0] += c.r * L[0];
                acc[1] += c.g * L[1];
                acc[2] += c.b * L[2];
            }
            if (!hits)
                continue;
            for (int ch = 0; ch < 3; ch++)
                px[ch] = (uint8_t)std::clamp((acc[ch] + (n - hits) * px[ch]) / n + 0.5, 0.0, 255.0);
        }
}
} // namespace

int xb_renderer_render(xb_renderer_t *r, const xb_render_scene_t *scene, uint8_t *rgb, size_t stride)
{
    if (!r || !scene || !rgb || stride < (size_t)r->w * 3 || scene->num_robots < 0 ||
        scene->num_robots > XB_RENDER_MAX_ROBOTS)
        return -1;
    std::memcpy(r->scene.data(), r->bg.data(), r->bg.size());
    double half = 0.5 * r->opt.shutter;
    const xb_render_ball_t &ball = scene->ball;
    if (ball.visible) {
        double pts[2][3] = {{ball.x - ball.vx * half, ball.y - ball.vy * half, ball.z},
                            {ball.x + ball.vx * half, ball.y + ball.vy * half, ball.z}};
        composite(r, patch_of(r, pts, 2, XB_BALL_RADIUS),
                  [&](const Vec3 &d, double t, Rgb *c) { return ball_sample(r, ball, d, t, c); });
    }
    /* Farthest from the point below the camera first: a nearer robot's top
     * then covers the side wall a farther one shows toward it, as it does
     * in a camera (robots do not intersect, so this order is the depth order). */
    int order[XB_RENDER_MAX_ROBOTS];
    for (int k = 0; k < scene->num_robots; k++)
        order[k] = k;
    auto off_nadir = [&](int k) { return std::hypot(scene->robots[k].x - r->C.x, scene->robots[k].y - r->C.y); };
    std::sort(order, order + scene->num_robots, [&](int a, int b) { return off_nadir(a) > off_nadir(b); });
    for (int j = 0; j < scene->num_robots; j++) {
        const xb_render_robot_t &rb = scene->robots[order[j]];
        double x0 = rb.x - rb.vx * half, y0 = rb.y - rb.vy * half, x1 = rb.x + rb.vx * half, y1 = rb.y + rb.vy * half;
        double pts[4][3] = {{x0, y0, XB_ROBOT_TOP}, {x1, y1, XB_ROBOT_TOP}, {x0, y0, 0.0}, {x1, y1, 0.0}};
        composite(r, patch_of(r, pts, 4, XB_ROBOT_RADIUS),
                  [&](const Vec3 &d, double t, Rgb *c) { return robot_sample(r, rb, d, t, c); });
    }
    /* Noise: a seed-chosen window of the Gaussian table. */
    uint64_t z = scene->seed + 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    const int8_t *nz = r->noise.data() + (size_t)((z ^ (z >> 31)) % kNoiseSlack);
    const uint8_t *src = r->scene.data();
    size_t row = (size_t)r->w * 3;
    for (int v = 0; v < r->h; v++) {
        uint8_t *dst = rgb + (size_t)v * stride;
        const uint8_t *s = src + v * row;
        const int8_t *n = nz + v * row;
        for (size_t i = 0; i < row; i++) {
            int x = s[i] + n[i];
            dst[i] = (uint8_t)(x < 0 ? 0 : x > 255 ? 255 : x);
        }
    }
    return 0;
}
