/* The OpenCV camera model of render.h: overhead default, FileStorage YAML
 * I/O, projection and back-projection onto a horizontal plane. */
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

#include "render.h"

static cv::Mat camera_matrix(const xb_camera_model_t *c)
{
    return (cv::Mat_<double>(3, 3) << c->fx, 0, c->cx, 0, c->fy, c->cy, 0, 0, 1);
}

static cv::Mat dist_coeffs(const xb_camera_model_t *c) { return cv::Mat(1, 5, CV_64F, (void *)c->dist).clone(); }

void xb_camera_overhead(xb_camera_model_t *cam, int width, int height, double h, const xb_field_params_t *field)
{
    const double margin = 0.30; /* carpet beyond the lines kept in view */
    double fx = width * h / (field->length + 2 * margin);
    double fy = height * h / (field->width + 2 * margin);
    double f = fx < fy ? fx : fy;
    *cam = xb_camera_model_t{};
    cam->width = width;
    cam->height = height;
    cam->fx = cam->fy = f;
    cam->cx = (width - 1) * 0.5;
    cam->cy = (height - 1) * 0.5;
    /* Rotation by pi about x: camera x = field x, camera y (image down) = field -y. */
    cam->rvec[0] = M_PI;
    cam->tvec[2] = h;
}

int xb_camera_write_yaml(const xb_camera_model_t *cam, const char *path, char *err, size_t errlen)
{
    try {
        cv::FileStorage fs(path, cv::FileStorage::WRITE);
        if (!fs.isOpened()) {
            snprintf(err, errlen, "cannot write camera calibration '%s'", path);
            return -1;
        }
        fs << "image_width" << cam->width << "image_height" << cam->height;
        fs << "camera_matrix" << camera_matrix(cam);
        fs << "distortion_coefficients" << dist_coeffs(cam);
        fs << "rvec" << cv::Mat(3, 1, CV_64F, (void *)cam->rvec);
        fs << "tvec" << cv::Mat(3, 1, CV_64F, (void *)cam->tvec);
    } catch (const cv::Exception &e) {
        snprintf(err, errlen, "cannot write camera calibration '%s': %s", path, e.what());
        return -1;
    }
    return 0;
}

static int read_vec(const cv::FileStorage &fs, const char *key, double *out, int n)
{
    cv::FileNode node = fs[key];
    if (!node.isMap())
        return -1;
    cv::Mat m;
    node >> m;
    if (m.empty() || (int)m.total() != n)
        return -1;
    m.convertTo(m, CV_64F);
    for (int i = 0; i < n; i++)
        out[i] = m.ptr<double>()[i];
    return 0;
}

int xb_camera_read_yaml(const char *path, xb_camera_model_t *cam, char *err, size_t errlen)
{
    try {
        cv::FileStorage fs(path, cv::FileStorage::READ);
        if (!fs.isOpened()) {
            snprintf(err, errlen, "cannot read camera calibration '%s'", path);
            return -1;
        }
        *cam = xb_camera_model_t{};
        double k[9];
        fs["image_width"] >> cam->width;
        fs["image_height"] >> cam->height;
        const char *bad = nullptr;
        if (read_vec(fs, "camera_matrix", k, 9))
            bad = "camera_matrix (3x3)";
        else if (read_vec(fs, "distortion_coefficients", cam->dist, 5) &&
                 read_vec(fs, "distortion_coefficients", cam->dist, 4))
            bad = "distortion_coefficients (4 or 5)";
        else if (read_vec(fs, "rvec", cam->rvec, 3))
            bad = "rvec (3)";
        else if (read_vec(fs, "tvec", cam->tvec, 3))
            bad = "tvec (3)";
        else if (cam->width <= 0 || cam->height <= 0)
            bad = "image_width/image_height";
        if (bad) {
            snprintf(err, errlen, "camera calibration '%s': missing or malformed %s", path, bad);
            return -1;
        }
        cam->fx = k[0];
        cam->cx = k[2];
        cam->fy = k[4];
        cam->cy = k[5];
    } catch (const cv::Exception &e) {
        snprintf(err, errlen, "camera calibration '%s': %s", path, e.what());
        return -1;
    }
    return 0;
}

void xb_camera_project_n(const xb_camera_model_t *cam, const double *xyz, size_t n, double *uv)
{
    if (n == 0)
        return;
    const cv::Mat obj((int)n, 1, CV_64FC3, (void *)xyz);
    cv::Mat img((int)n, 1, CV_64FC2, uv);
    cv::projectPoints(obj, cv::Mat(3, 1, CV_64F, (void *)cam->rvec), cv::Mat(3, 1, CV_64F, (void *)cam->tvec),
                      camera_matrix(cam), dist_coeffs(cam), img);
}

void xb_camera_project(const xb_camera_model_t *cam, double x, double y, double z, double *u, double *v)
{
    const double xyz[3] = {x, y, z};
    double uv[2];
    xb_camera_project_n(cam, xyz, 1, uv);
    *u = uv[0];
    *v = uv[1];
}

int xb_camera_backproject(const xb_camera_model_t *cam, double u, double v, double z, double *x, double *y)
{
    std::vector<cv::Point2d> px{{u, v}}, norm;
    cv::undistortPoints(px, norm, camera_matrix(cam), dist_coeffs(cam));
    cv::Matx33d R;
    cv::Rodrigues(cv::Vec3d(cam->rvec), R);
    cv::Vec3d t(cam->tvec), C = -(R.t() * t), d = R.t() * cv::Vec3d(norm[0].x, norm[0].y, 1.0);
    if (std::fabs(d[2]) < 1e-12)
        return -1;
    double s = (z - C[2]) / d[2];
    if (s <= 0)
        return -1;
    *x = C[0] + s * d[0];
    *y = C[1] + s * d[1];
    return 0;
}
