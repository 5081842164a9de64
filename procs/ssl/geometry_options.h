/* The geometry options shared by ssl-bridge and lcm-to-ssllog: --field,
 * --robot, --camera (repeatable) -> field, robot size and camera models. */
#ifndef SSL_GEOMETRY_OPTIONS_H
#define SSL_GEOMETRY_OPTIONS_H
#include <string>
#include <vector>

#include "ssl_geometry.h"

namespace sslb {

struct GeometrySources {
    std::string field, robot;          // "" = the shipped defaults
    std::vector<std::string> cameras;  // OpenCV YAML files; none = the field config's overhead camera
};

struct Geometry {
    xb_field_params_t field{};
    double robot_radius = 0, robot_height = 0;
    std::vector<CameraGeometry> cameras;
};

/* 0, or -1 with a one-line reason naming the file in err. */
int load_geometry(const GeometrySources &src, Geometry *g, std::string *err);

} // namespace sslb
#endif
