/* Grid of undistorted coordinates and ray-plane intersection of pixel_to_field.hpp. */
#include "pixel_to_field.hpp"

#include <opencv2/calib3d.hpp>

#include <cmath>

namespace xbv {

PixelToField::PixelToField(const xb_camera_model_t &cam) : cam_(cam)
{
    gw_ = (cam.width + kStep - 1) / kStep + 2;
    gh_ = (cam.height + kStep - 1) / kStep + 2;
    std::vector<cv::Point2d> px, norm;
    for (int j = 0; j < gh_; j++)
        for (int i = 0; i < gw_; i++)
            px.emplace_back(i * kStep, j * kStep);
    cv::Mat K = (cv::Mat_<double>(3, 3) << cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1);
    cv::undistortPoints(px, norm, K, cv::Mat(1, 5, CV_64F, (void *)cam.dist));
    nx_.resize(norm.size());
    ny_.resize(norm.size());
    for (size_t k = 0; k < norm.size(); k++) {
        nx_[k] = (float)norm[k].x;
        ny_[k] = (float)norm[k].y;
    }
    cv::Matx33d R;
    cv::Rodrigues(cv::Vec3d(cam.rvec), R);
    cv::Vec3d C = -(R.t() * cv::Vec3d(cam.tvec));
    for (int k = 0; k < 9; k++)
        R_[k] = R.val[k];
    for (int k = 0; k < 3; k++)
        C_[k] = C[k];
}

int PixelToField::operator()(double u, double v, double z, double *x, double *y) const
{
    if (!(u >= 0 && v >= 0 && u <= cam_.width - 1 && v <= cam_.height - 1))
        return -1;
    double gu = u / kStep, gv = v / kStep;
    int i = (int)gu, j = (int)gv;
    double a = gu - i, b = gv - j;
    size_t k = (size_t)j * gw_ + i;
    double xn = (1 - b) * ((1 - a) * nx_[k] + a * nx_[k + 1]) + b * ((1 - a) * nx_[k + gw_] + a * nx_[k + gw_ + 1]);
    double yn = (1 - b) * ((1 - a) * ny_[k] + a * ny_[k + 1]) + b * ((1 - a) * ny_[k + gw_] + a * ny_[k + gw_ + 1]);
    const double *R = R_; /* ray direction R^T (xn, yn, 1) */
    double dx = R[0] * xn + R[3] * yn + R[6], dy = R[1] * xn + R[4] * yn + R[7], dz = R[2] * xn + R[5] * yn + R[8];
    if (std::fabs(dz) < 1e-12)
        return -1;
    double s = (z - C_[2]) / dz;
    if (s <= 0)
        return -1;
    *x = C_[0] + s * dx;
    *y = C_[1] + s * dy;
    return 0;
}

double PixelToField::scale_at_centre(double z) const
{
    double x0, y0, x1, y1;
    if ((*this)(cam_.cx, cam_.cy, z, &x0, &y0) || (*this)(cam_.cx + 10, cam_.cy, z, &x1, &y1))
        return 0;
    return 10.0 / std::hypot(x1 - x0, y1 - y0);
}

int PixelToField::callback(void *ctx, double u, double v, double z, double *x, double *y)
{
    return (*static_cast<const PixelToField *>(ctx))(u, v, z, x, y);
}

} // namespace xbv
