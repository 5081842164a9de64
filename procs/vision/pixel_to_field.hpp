/* Pixel -> field point on a horizontal plane through the OpenCV camera
 * model: the undistorted normalised coordinates come from a grid (every
 * kStep pixels, cv::undistortPoints once at construction) interpolated
 * bilinearly, then the ray from the camera centre meets the plane z. */
#ifndef XBV_PIXEL_TO_FIELD_HPP
#define XBV_PIXEL_TO_FIELD_HPP
#include <vector>

#include "../sim/render/render.h"

namespace xbv {

class PixelToField {
  public:
    explicit PixelToField(const xb_camera_model_t &cam);
    /* 0, or -1 outside the image or when the ray misses the plane. */
    int operator()(double u, double v, double z, double *x, double *y) const;
    /* Pixels per metre on the plane z below the principal point. */
    double scale_at_centre(double z) const;
    /* The C callback of xbv_jersey.h; ctx is a PixelToField. */
    static int callback(void *ctx, double u, double v, double z, double *x, double *y);

  private:
    static constexpr int kStep = 4;
    int gw_, gh_;
    xb_camera_model_t cam_;
    double R_[9], C_[3];
    std::vector<float> nx_, ny_;
};

} // namespace xbv
#endif
