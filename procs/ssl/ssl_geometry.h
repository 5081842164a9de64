/* Field and camera geometry <-> SSL_GeometryData (ssl-vision's geometry
 * packet).  Out: the field of config/field-*.cfg (sizes in mm, the 2008
 * markings: boundary lines, halfway and centre line, centre circle, per goal
 * the defense stretch and two quarter circles) and one calibration per
 * camera from its OpenCV model (render.h): focal length (fx+fy)/2, the
 * principal point, k1 as the one radial coefficient, the rotation field ->
 * camera as a quaternion (q0..q2 vector part, q3 scalar) and the translation
 * in mm, as ssl-vision does for its OpenCV camera model.
 * In: the field sizes back (validated), so a vision-in bridge can say which
 * field the SSL source sees. */
#ifndef SSL_GEOMETRY_H
#define SSL_GEOMETRY_H
#include <vector>

#include "render.h"
#include "ssl_map.h"
#include "ssl_vision.pb.h"

namespace sslb {

struct CameraGeometry {
    int camera_id;
    xb_camera_model_t model;
};

void geometry_to_ssl(const xb_field_params_t &field, double robot_radius, const std::vector<CameraGeometry> &cams,
                     ssl::SSL_GeometryData *g);

/* false (reason in pr) when a size is missing, non-positive or absurd. */
bool ssl_to_field(const ssl::SSL_GeometryFieldSize &f, xb_field_params_t *out, Problems *pr);

/* The camera centre in the field frame (m) of a calibration packet. */
void ssl_camera_position(const ssl::SSL_GeometryCameraCalibration &c, double pos[3]);

} // namespace sslb
#endif
