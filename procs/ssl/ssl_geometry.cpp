/* Field and camera geometry <-> SSL_GeometryData: see ssl_geometry.h. */
#include "ssl_geometry.h"

#include <cstring>

namespace sslb {

namespace {

int mm(double m) { return (int)std::lround(m * 1000.0); }

void set_vec(ssl::Vector2f *v, double x, double y)
{
    v->set_x((float)(x * 1000.0));
    v->set_y((float)(y * 1000.0));
}

void line(ssl::SSL_GeometryFieldSize *f, const char *name, ssl::SSL_FieldShapeType type, double x1, double y1,
          double x2, double y2, double thickness)
{
    ssl::SSL_FieldLineSegment *s = f->add_field_lines();
    s->set_name(name);
    set_vec(s->mutable_p1(), x1, y1);
    set_vec(s->mutable_p2(), x2, y2);
    s->set_thickness((float)(thickness * 1000.0));
    s->set_type(type);
}

void arc(ssl::SSL_GeometryFieldSize *f, const char *name, ssl::SSL_FieldShapeType type, double cx, double cy,
         double r, double a1, double a2, double thickness)
{
    ssl::SSL_FieldCircularArc *a = f->add_field_arcs();
    a->set_name(name);
    set_vec(a->mutable_center(), cx, cy);
    a->set_radius((float)(r * 1000.0));
    a->set_a1((float)a1);
    a->set_a2((float)a2);
    a->set_thickness((float)(thickness * 1000.0));
    a->set_type(type);
}

void field_markings(const xb_field_params_t &fp, ssl::SSL_GeometryFieldSize *f)
{
    const double L = fp.length / 2, W = fp.width / 2, s = fp.defense_stretch / 2, rd = fp.defense_radius,
                 t = fp.line_width;
    line(f, "TopTouchLine", ssl::TopTouchLine, -L, W, L, W, t);
    line(f, "BottomTouchLine", ssl::BottomTouchLine, -L, -W, L, -W, t);
    line(f, "LeftGoalLine", ssl::LeftGoalLine, -L, -W, -L, W, t);
    line(f, "RightGoalLine", ssl::RightGoalLine, L, -W, L, W, t);
    line(f, "HalfwayLine", ssl::HalfwayLine, 0, -W, 0, W, t);
    line(f, "CenterLine", ssl::CenterLine, -L, 0, L, 0, t);
    line(f, "LeftPenaltyStretch", ssl::LeftPenaltyStretch, -L + rd, -s, -L + rd, s, t);
    line(f, "RightPenaltyStretch", ssl::RightPenaltyStretch, L - rd, -s, L - rd, s, t);
    arc(f, "CenterCircle", ssl::CenterCircle, 0, 0, fp.center_circle_radius, 0, 2 * M_PI, t);
    /* 2008 defense areas: quarter circles about the goal line at +-s. */
    arc(f, "LeftFieldLeftPenaltyArc", ssl::Undefined, -L, s, rd, 0, M_PI / 2, t);
    arc(f, "LeftFieldRightPenaltyArc", ssl::Undefined, -L, -s, rd, 3 * M_PI / 2, 2 * M_PI, t);
    arc(f, "RightFieldLeftPenaltyArc", ssl::Undefined, L, -s, rd, M_PI, 3 * M_PI / 2, t);
    arc(f, "RightFieldRightPenaltyArc", ssl::Undefined, L, s, rd, M_PI / 2, M_PI, t);
}

/* Rodrigues vector -> unit quaternion (x, y, z, w). */
void rvec_quaternion(const double r[3], double q[4])
{
    double th = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    if (th < 1e-12) {
        q[0] = q[1] = q[2] = 0;
        q[3] = 1;
        return;
    }
    double s = std::sin(th / 2) / th;
    q[0] = r[0] * s;
    q[1] = r[1] * s;
    q[2] = r[2] * s;
    q[3] = std::cos(th / 2);
}

/* v' = q^-1 v q for a unit quaternion (x, y, z, w): the inverse rotation. */
void rotate_inverse(const double q[4], const double v[3], double out[3])
{
    const double x = -q[0], y = -q[1], z = -q[2], w = q[3];
    /* t = 2 (u x v); v' = v + w t + u x t, with u = (x, y, z). */
    double t[3] = {2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])};
    out[0] = v[0] + w * t[0] + (y * t[2] - z * t[1]);
    out[1] = v[1] + w * t[1] + (z * t[0] - x * t[2]);
    out[2] = v[2] + w * t[2] + (x * t[1] - y * t[0]);
}

void calibration(const CameraGeometry &c, ssl::SSL_GeometryCameraCalibration *o)
{
    const xb_camera_model_t &m = c.model;
    double q[4], t[3] = {m.tvec[0], m.tvec[1], m.tvec[2]}, neg[3] = {-t[0], -t[1], -t[2]}, world[3];
    rvec_quaternion(m.rvec, q);
    rotate_inverse(q, neg, world);
    o->set_camera_id((uint32_t)c.camera_id);
    o->set_focal_length((float)((m.fx + m.fy) / 2));
    o->set_principal_point_x((float)m.cx);
    o->set_principal_point_y((float)m.cy);
    o->set_distortion((float)m.dist[0]);
    o->set_q0((float)q[0]);
    o->set_q1((float)q[1]);
    o->set_q2((float)q[2]);
    o->set_q3((float)q[3]);
    o->set_tx((float)(t[0] * 1000.0));
    o->set_ty((float)(t[1] * 1000.0));
    o->set_tz((float)(t[2] * 1000.0));
    o->set_derived_camera_world_tx((float)(world[0] * 1000.0));
    o->set_derived_camera_world_ty((float)(world[1] * 1000.0));
    o->set_derived_camera_world_tz((float)(world[2] * 1000.0));
    o->set_pixel_image_width((uint32_t)m.width);
    o->set_pixel_image_height((uint32_t)m.height);
}

} // namespace

void geometry_to_ssl(const xb_field_params_t &fp, double robot_radius, const std::vector<CameraGeometry> &cams,
                     ssl::SSL_GeometryData *g)
{
    g->Clear();
    ssl::SSL_GeometryFieldSize *f = g->mutable_field();
    f->set_field_length(mm(fp.length));
    f->set_field_width(mm(fp.width));
    f->set_goal_width(mm(fp.goal_width));
    f->set_goal_depth(mm(fp.goal_depth));
    f->set_boundary_width(mm(fp.boundary));
    f->set_penalty_area_depth(mm(fp.defense_radius));
    f->set_penalty_area_width(mm(2 * fp.defense_radius + fp.defense_stretch));
    f->set_center_circle_radius(mm(fp.center_circle_radius));
    f->set_line_thickness(mm(fp.line_width));
    f->set_ball_radius((float)(fp.ball_radius * 1000.0));
    f->set_max_robot_radius((float)(robot_radius * 1000.0));
    field_markings(fp, f);
    for (const CameraGeometry &c : cams)
        calibration(c, g->add_calib());
}

bool ssl_to_field(const ssl::SSL_GeometryFieldSize &f, xb_field_params_t *out, Problems *pr)
{
    const int max_mm = (int)(kMaxCoord * 1000);
    auto ok = [max_mm](int32_t v, bool zero_ok) { return (zero_ok ? v >= 0 : v > 0) && v <= max_mm; };
    if (!ok(f.field_length(), false) || !ok(f.field_width(), false) || !ok(f.goal_width(), false) ||
        !ok(f.goal_depth(), true) || !ok(f.boundary_width(), true)) {
        pr->add("SSL geometry with a field size outside 0..100 m");
        return false;
    }
    xb_field_params_t p;
    memset(&p, 0, sizeof p);
    snprintf(p.name, sizeof p.name, "ssl-geometry");
    p.length = f.field_length() * 1e-3;
    p.width = f.field_width() * 1e-3;
    p.goal_width = f.goal_width() * 1e-3;
    p.goal_depth = f.goal_depth() * 1e-3;
    p.boundary = f.boundary_width() * 1e-3;
    if (f.has_line_thickness() && ok(f.line_thickness(), true))
        p.line_width = f.line_thickness() * 1e-3;
    if (f.has_center_circle_radius() && ok(f.center_circle_radius(), true))
        p.center_circle_radius = f.center_circle_radius() * 1e-3;
    if (f.has_penalty_area_depth() && ok(f.penalty_area_depth(), true))
        p.defense_radius = f.penalty_area_depth() * 1e-3;
    if (f.has_penalty_area_width() && ok(f.penalty_area_width(), true))
        p.defense_stretch = std::max(0.0, f.penalty_area_width() * 1e-3 - 2 * p.defense_radius);
    if (f.has_ball_radius() && std::isfinite(f.ball_radius()) && f.ball_radius() > 0 && f.ball_radius() < 1000)
        p.ball_radius = f.ball_radius() * 1e-3;
    *out = p;
    return true;
}

void ssl_camera_position(const ssl::SSL_GeometryCameraCalibration &c, double pos[3])
{
    double q[4] = {c.q0(), c.q1(), c.q2(), c.q3()};
    double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double &v : q)
        v = n > 0 ? v / n : 0;
    double neg[3] = {-c.tx() * 1e-3, -c.ty() * 1e-3, -c.tz() * 1e-3};
    rotate_inverse(q, neg, pos);
}

} // namespace sslb
