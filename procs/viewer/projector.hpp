/* Where a field point appears on the screen, for the two views of the field
 * window: the field view (a ViewTransform of the field plane) and the pixel
 * view (the camera image fitted into the window, field points projected
 * through the camera model, lens distortion included).  Painters and the
 * mouse go through this one interface, so every layer and every gesture
 * works in both views.  z is the height above the floor (robot tops are at
 * 0.15 m: in the pixel view they appear displaced from their floor point). */
#ifndef VIEWER_PROJECTOR_HPP
#define VIEWER_PROJECTOR_HPP
#include "../sim/render/render.h"
#include "transform.hpp"

namespace viewer {

class Projector {
  public:
    virtual ~Projector() = default;
    /* Screen point of a field point; false where it cannot be shown. */
    virtual bool map(double x, double y, double z, Vec2 *s) const = 0;
    /* Field point on the plane at height z under a screen point; false if none. */
    virtual bool unmap(Vec2 s, double z, double *x, double *y) const = 0;
    Vec2 map(double x, double y, double z = 0) const;
    /* Screen pixels per metre near a field point. */
    double px_per_m(double x, double y, double z = 0) const;
    /* Screen angle (counter-clockwise on screen, 0 = +u) of field heading phi at a point. */
    double screen_angle(double x, double y, double z, double phi) const;
    /* Straight field lines stay straight (no lens model). */
    virtual bool affine() const { return false; }
};

class FieldProjector : public Projector {
  public:
    explicit FieldProjector(const ViewTransform &t) : t_(t) {}
    bool map(double x, double y, double z, Vec2 *s) const override;
    bool unmap(Vec2 s, double z, double *x, double *y) const override;
    bool affine() const override { return true; }
    using Projector::map;

  private:
    const ViewTransform &t_;
};

/* image_view maps image pixels (u, v) given as the plane point (u, -v) to the screen.
 * The projection is OpenCV's camera model (cv::projectPoints: pinhole, k1 k2 p1 p2
 * k3), evaluated here with the rotation computed once: painters project thousands
 * of points per frame, and projectPoints costs microseconds per call.  The unit
 * test holds it to xb_camera_project within 1e-9 px. */
class CameraProjector : public Projector {
  public:
    CameraProjector(const xb_camera_model_t &cam, const ViewTransform &image_view);
    /* Field point -> image pixel (distortion applied); false behind the camera. */
    bool project(double x, double y, double z, double *u, double *v) const;
    bool map(double x, double y, double z, Vec2 *s) const override;
    bool unmap(Vec2 s, double z, double *x, double *y) const override;
    using Projector::map;
    /* Screen point of an image pixel. */
    Vec2 pixel(double u, double v) const { return t_.to_screen(Vec2{u, -v}); }

  private:
    const xb_camera_model_t &cam_;
    const ViewTransform &t_;
    double R_[9];
};

} // namespace viewer
#endif
