/* DETECTIONS <-> SSL_DetectionFrame: see ssl_vision_map.h. */
#include "ssl_vision_map.h"

namespace sslb {

static bool robot_finite(const xb::robot_detection_t &r)
{
    return finite_coord(r.x) && finite_coord(r.y) && std::isfinite(r.phi) && std::isfinite(r.confidence) &&
           std::isfinite(r.pixel_x) && std::isfinite(r.pixel_y);
}

void detections_to_ssl(const xb::detections_t &d, const VisionParams &p, ssl::SSL_DetectionFrame *f, Problems *pr)
{
    f->Clear();
    f->set_frame_number((uint32_t)d.seq);
    f->set_t_capture(utime_to_s(d.frame_utime));
    f->set_t_sent(utime_to_s(d.utime));
    f->set_camera_id(d.camera_id < 0 ? 0 : (uint32_t)d.camera_id);
    for (const xb::robot_detection_t &r : d.robots) {
        if (!valid_team(r.team) || !valid_id(r.id) || !robot_finite(r)) {
            pr->add("DETECTIONS robot with a bad team, id or non-finite pose left out");
            continue;
        }
        ssl::SSL_DetectionRobot *o = r.team == kBlue ? f->add_robots_blue() : f->add_robots_yellow();
        o->set_confidence((float)r.confidence);
        o->set_robot_id((uint32_t)r.id);
        o->set_x((float)(r.x * 1000.0));
        o->set_y((float)(r.y * 1000.0));
        o->set_orientation((float)r.phi);
        o->set_pixel_x((float)r.pixel_x);
        o->set_pixel_y((float)r.pixel_y);
        o->set_height((float)(p.robot_height * 1000.0));
    }
    for (const xb::ball_detection_t &b : d.balls) {
        if (!finite_coord(b.x) || !finite_coord(b.y) || !finite_coord(b.z) || !std::isfinite(b.confidence) ||
            !std::isfinite(b.pixel_x) || !std::isfinite(b.pixel_y)) {
            pr->add("DETECTIONS ball with a non-finite position left out");
            continue;
        }
        ssl::SSL_DetectionBall *o = f->add_balls();
        o->set_confidence((float)b.confidence);
        o->set_area(b.area < 0 ? 0 : (uint32_t)b.area);
        o->set_x((float)(b.x * 1000.0));
        o->set_y((float)(b.y * 1000.0));
        o->set_z((float)(b.z * 1000.0));
        o->set_pixel_x((float)b.pixel_x);
        o->set_pixel_y((float)b.pixel_y);
    }
}

static bool in_range_mm(float v) { return std::isfinite(v) && std::fabs(v) <= kMaxCoord * 1000.0; }

static double confidence(float c) { return c < 0 ? 0.0 : c > 1 ? 1.0 : (double)c; }

static void add_robots(const google::protobuf::RepeatedPtrField<ssl::SSL_DetectionRobot> &in, int team,
                       const VisionParams &p, xb::detections_t *d, Problems *pr)
{
    int n = 0;
    for (const ssl::SSL_DetectionRobot &r : in) {
        if (!r.has_robot_id() || !valid_id(r.robot_id())) {
            pr->add(r.has_robot_id() ? "SSL robot id " + std::to_string(r.robot_id()) + " outside 0..15 dropped"
                                     : "SSL robot without an id dropped");
            continue;
        }
        if (!in_range_mm(r.x()) || !in_range_mm(r.y()) || !std::isfinite(r.confidence()) ||
            !std::isfinite(r.pixel_x()) || !std::isfinite(r.pixel_y()) ||
            (r.has_orientation() && !std::isfinite(r.orientation()))) {
            pr->add("SSL robot with a non-finite or far-off pose dropped");
            continue;
        }
        if (++n > p.max_robots) {
            pr->add("SSL frame with more than " + std::to_string(p.max_robots) + " robots of one team");
            break;
        }
        xb::robot_detection_t o{};
        o.team = (int8_t)team;
        o.id = (int8_t)r.robot_id();
        o.x = r.x() * 1e-3;
        o.y = r.y() * 1e-3;
        o.phi = r.has_orientation() ? std::remainder((double)r.orientation(), 2 * M_PI) : 0.0;
        o.confidence = confidence(r.confidence());
        o.markers_seen = r.has_orientation() ? 0x1F : 0x10;
        o.reconstructed = 0;
        o.pixel_x = r.pixel_x();
        o.pixel_y = r.pixel_y();
        d->robots.push_back(o);
    }
}

bool ssl_to_detections(const ssl::SSL_DetectionFrame &f, const VisionParams &p, int64_t recv_utime, int64_t seq,
                       xb::detections_t *d, Problems *pr)
{
    int64_t capture = 0;
    if (!s_to_utime(f.t_capture(), &capture)) {
        pr->add("SSL frame with t_capture " + std::to_string(f.t_capture()) + " is not a time");
        return false;
    }
    if (f.camera_id() > INT16_MAX) {
        pr->add("SSL frame camera_id " + std::to_string(f.camera_id()) + " too large");
        return false;
    }
    *d = xb::detections_t{};
    d->utime = recv_utime;
    d->seq = seq;
    d->frame_utime = capture;
    d->camera_id = (int16_t)f.camera_id();
    add_robots(f.robots_yellow(), kYellow, p, d, pr);
    add_robots(f.robots_blue(), kBlue, p, d, pr);
    for (const ssl::SSL_DetectionBall &b : f.balls()) {
        if (!in_range_mm(b.x()) || !in_range_mm(b.y()) || (b.has_z() && !in_range_mm(b.z())) ||
            !std::isfinite(b.confidence()) || !std::isfinite(b.pixel_x()) || !std::isfinite(b.pixel_y())) {
            pr->add("SSL ball with a non-finite or far-off position dropped");
            continue;
        }
        if ((int)d->balls.size() >= p.max_balls) {
            pr->add("SSL frame with more than " + std::to_string(p.max_balls) + " balls");
            break;
        }
        xb::ball_detection_t o{};
        o.x = b.x() * 1e-3;
        o.y = b.y() * 1e-3;
        o.z = b.has_z() ? b.z() * 1e-3 : p.ball_radius;
        o.confidence = confidence(b.confidence());
        o.area = b.area() > (uint32_t)INT32_MAX ? INT32_MAX : (int32_t)b.area();
        o.pixel_x = b.pixel_x();
        o.pixel_y = b.pixel_y();
        d->balls.push_back(o);
    }
    d->num_robots = (int32_t)d->robots.size();
    d->num_balls = (int32_t)d->balls.size();
    return true;
}

} // namespace sslb
