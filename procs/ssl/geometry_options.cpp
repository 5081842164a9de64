/* Geometry options: see geometry_options.h. */
#include "geometry_options.h"

namespace sslb {

int load_geometry(const GeometrySources &src, Geometry *g, std::string *err)
{
    char e[512];
    std::string dir = xb_config_dir();
    std::string field = src.field.empty() ? dir + "/field-ssl2008.cfg" : src.field;
    std::string robot = src.robot.empty() ? dir + "/robot-lukas.cfg" : src.robot;
    xb_camera_params_t cam;
    xb_robot_params_t rp;
    if (xb_load_field_params(field.c_str(), &g->field, &cam, e, sizeof e) != 0 ||
        xb_load_robot_params(robot.c_str(), &rp, e, sizeof e) != 0) {
        *err = e;
        return -1;
    }
    g->robot_radius = rp.radius;
    g->robot_height = rp.height;
    g->cameras.clear();
    if (src.cameras.empty()) {
        CameraGeometry c{0, {}};
        xb_camera_overhead(&c.model, cam.width, cam.height, cam.height_above_field, &g->field);
        g->cameras.push_back(c);
    }
    for (size_t i = 0; i < src.cameras.size(); i++) {
        CameraGeometry c{(int)i, {}};
        if (xb_camera_read_yaml(src.cameras[i].c_str(), &c.model, e, sizeof e) != 0) {
            *err = e;
            return -1;
        }
        g->cameras.push_back(c);
    }
    return 0;
}

} // namespace sslb
