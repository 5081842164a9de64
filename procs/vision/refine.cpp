/* Sample collection and the refined model of refine.hpp. */
#include "refine.hpp"

#include <algorithm>
#include <cmath>

#include "../sim/render/jersey_layout.h"

namespace xbv {

/* Black spots on the robot top, robot frame (m): clear of every marker by more than a sample disc. */
static const double kBlackSpots[2][2] = {{0.060, 0.0}, {-0.066, 0.0}};
static const double kBlackSpotRadius = 0.006;

Refiner::Refiner(const xb_camera_model_t &cam, const ColourModel &taught, const RefineParams &p)
    : cam_(cam), taught_(taught), current_(taught), p_(p)
{
    if (p_.background_step <= 0)
        p_.background_step = std::max(4, cam.width / 48);
}

void Refiner::decay(double f)
{
    for (ClassAccum &a : acc_)
        a.scale(f);
}

ColourModel Refiner::model() const
{
    ColourModel m = taught_;
    for (int c = 0; c < 7; c++)
        m.accum()[c].merge(acc_[c]);
    m.update();
    return m;
}

static void pixel(const uint8_t *img, size_t stride, xbv_order_t order, int u, int v, double rgb[3])
{
    const uint8_t *p = img + (size_t)v * stride + 3 * (size_t)u;
    rgb[0] = p[order == XBV_BGR ? 2 : 0];
    rgb[1] = p[1];
    rgb[2] = p[order == XBV_BGR ? 0 : 2];
}

void Refiner::sample_disc(int cls, const uint8_t *img, size_t stride, xbv_order_t order, double u, double v, double r)
{
    int u0 = (int)std::ceil(u - r), u1 = (int)std::floor(u + r), v0 = (int)std::ceil(v - r), v1 = (int)std::floor(v + r);
    if (u0 < 0 || v0 < 0 || u1 >= cam_.width || v1 >= cam_.height)
        return; /* at the image edge: not worth the checks */
    if (u1 < u0 || v1 < v0) { /* a disc smaller than a pixel: its nearest pixel */
        u0 = u1 = (int)std::lround(u);
        v0 = v1 = (int)std::lround(v);
    }
    for (int y = v0; y <= v1; y++)
        for (int x = u0; x <= u1; x++) {
            if ((x - u) * (x - u) + (y - v) * (y - v) > r * r && !(u0 == u1 && v0 == v1))
                continue;
            double c[3];
            pixel(img, stride, order, x, y, c);
            acc_[cls].add(to_space(taught_.params().space, c[0], c[1], c[2]));
        }
}

bool Refiner::consistent(const xbv_robot_t &r, int64_t utime, double *speed) const
{
    if (r.markers_seen != 0x1f || r.reconstructed || !(r.rms <= p_.max_rms))
        return false;
    double dt = (utime - prev_utime_) * 1e-6;
    for (const xbv_robot_t &q : prev_) {
        double d = std::hypot(q.x - r.x, q.y - r.y);
        if (q.team == r.team && q.id == r.id && d <= p_.consistent_dist) {
            *speed = dt > 0 ? d / dt : 0;
            return true;
        }
    }
    return false;
}

void Refiner::collect_robot(const xbv_robot_t &r, double speed, const uint8_t *img, size_t stride, xbv_order_t order)
{
    double c = std::cos(r.phi), s = std::sin(r.phi);
    auto at = [&](double lx, double ly, double radius, int cls) {
        double x = r.x + c * lx - s * ly, y = r.y + s * lx + c * ly, u, v, u2, v2;
        xb_camera_project(&cam_, x, y, XB_ROBOT_TOP, &u, &v);
        xb_camera_project(&cam_, x + radius, y, XB_ROBOT_TOP, &u2, &v2);
        sample_disc(cls, img, stride, order, u, v, std::hypot(u2 - u, v2 - v));
    };
    at(0, 0, p_.marker_fraction * XB_TEAM_MARKER_RADIUS, r.team ? XB_CLASS_BLUE : XB_CLASS_YELLOW);
    for (int b = 0; b < 4; b++)
        at(XB_BIT_MARKER_POS[b][0], XB_BIT_MARKER_POS[b][1], p_.marker_fraction * XB_BIT_MARKER_RADIUS,
           (r.id >> b) & 1 ? XB_CLASS_GREEN : XB_CLASS_WHITE);
    if (speed <= p_.black_max_speed)
        for (const auto &spot : kBlackSpots)
            at(spot[0], spot[1], kBlackSpotRadius, XB_CLASS_BLACK);
}

void Refiner::collect_background(const uint8_t *img, size_t stride, xbv_order_t order, const Result &res)
{
    std::vector<cv::Point2d> keep_out;
    for (const xbv_robot_t &r : res.robots)
        keep_out.emplace_back(r.px, r.py);
    if (res.has_ball)
        keep_out.emplace_back(res.ball.px, res.ball.py);
    double u0, v0, u1, v1;
    xb_camera_project(&cam_, 0, 0, 0, &u0, &v0);
    xb_camera_project(&cam_, p_.background_clearance, 0, 0, &u1, &v1);
    double clear2 = (u1 - u0) * (u1 - u0) + (v1 - v0) * (v1 - v0);
    const int step = p_.background_step;
    const double accept = p_.background_accept * current_.params().threshold;
    for (int v = step / 2; v < cam_.height; v += step)
        for (int u = step / 2; u < cam_.width; u += step) {
            bool clear = true;
            for (const cv::Point2d &k : keep_out)
                clear = clear && (k.x - u) * (k.x - u) + (k.y - v) * (k.y - v) > clear2;
            if (!clear)
                continue;
            double c[3], d;
            pixel(img, stride, order, u, v, c);
            /* Carpet must already be the nearest class: lines, robots nobody found and the ball stay out. */
            current_.classify(c[0], c[1], c[2], &d);
            double dc = current_.distance(XB_CLASS_CARPET, c[0], c[1], c[2]);
            if (dc <= d + 1e-12 && dc <= accept)
                acc_[XB_CLASS_CARPET].add(to_space(taught_.params().space, c[0], c[1], c[2]));
        }
}

void Refiner::collect(const uint8_t *img, size_t stride, xbv_order_t order, const Result &res, int64_t utime)
{
    for (size_t i = 0; i < res.robots.size(); i++) {
        const xbv_robot_t &r = res.robots[i];
        bool unique = true; /* two robots of one team+ID: at least one is misread */
        for (size_t j = 0; j < res.robots.size(); j++)
            unique = unique && (j == i || res.robots[j].team != r.team || res.robots[j].id != r.id);
        double speed;
        if (unique && consistent(r, utime, &speed)) {
            collect_robot(r, speed, img, stride, order);
            confident_++;
        }
    }
    if (res.has_ball && res.ball.confidence >= p_.ball_min_confidence) {
        double u2, v2;
        double x, y;
        if (xb_camera_backproject(&cam_, res.ball.px, res.ball.py, XB_BALL_RADIUS, &x, &y) == 0) {
            xb_camera_project(&cam_, x + XB_BALL_RADIUS, y, XB_BALL_RADIUS, &u2, &v2);
            double radius = std::hypot(u2 - res.ball.px, v2 - res.ball.py);
            if (radius >= p_.ball_min_radius_px)
                sample_disc(XB_CLASS_ORANGE, img, stride, order, res.ball.px, res.ball.py, p_.marker_fraction * radius);
        }
    }
    collect_background(img, stride, order, res);
    prev_ = res.robots;
    prev_utime_ = utime;
}

} // namespace xbv
