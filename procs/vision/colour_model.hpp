/* The colour classes as statistics (§4.6.2) and the LUT built from them.
 * Each class keeps sufficient statistics (weight, sum, sum of outer
 * products) of its sample colours in one of two spaces, so teaching,
 * refinement and forgetting are additions and scalings:
 *   rgb     the thesis's space: R, G, B grey levels; distance eq. 4.1.
 *   chroma  log brightness and two log-chromaticities of (R+k, G+k, B+k),
 *           k = 10: Y = mean of the three logs, u = ln(R/G), v = ln(B/G).
 *           A brighter or dimmer light moves a colour along Y only, a
 *           tinted light shifts u and v, so hue and brightness get spreads
 *           of their own.
 * Regularisation: a floor on each class's spread: every direction of its
 * covariance is raised to at least the floor (rgb: floor grey levels;
 * chroma: brightness_floor on Y, floor on u and v), so a class taught from
 * a dozen pixels still covers the colours the same marker shows under
 * other light, while a class with many samples keeps the spread they show.  A LUT cell gets the
 * class of minimum Mahalanobis distance, or none beyond the threshold. */
#ifndef XBV_COLOUR_MODEL_HPP
#define XBV_COLOUR_MODEL_HPP
#include <opencv2/core.hpp>

#include <array>
#include <string>

#include "xbv_lut.h"

namespace xbv {

enum class Space { RGB = 0, CHROMA = 1 };
const char *space_name(Space s);
bool space_from_name(const std::string &name, Space *s);

struct ModelParams {
    Space space = Space::CHROMA;
    double threshold = 3.5;        /* Mahalanobis distance beyond which a colour is none */
    double floor = 0.06;           /* rgb: grey levels; chroma: log-chromaticity units */
    double brightness_floor = 0.2; /* chroma only: log brightness units (0.2 = a factor 1.22 per sigma) */
};
/* The defaults of a space: chroma as above; rgb threshold 6, floor 2 grey levels (as the thesis's
 * teaching here did before: 4 grey levels^2 on the diagonal). */
ModelParams default_params(Space s);

/* A colour (R, G, B grey levels) in the space. */
cv::Vec3d to_space(Space s, double r, double g, double b);

struct ClassAccum {
    double n = 0;
    cv::Vec3d sum{0, 0, 0};
    cv::Matx33d sxx = cv::Matx33d::zeros();
    void add(const cv::Vec3d &x, double w = 1.0);
    void merge(const ClassAccum &o, double scale = 1.0);
    void scale(double f);
};

struct ClassModel {
    double n = 0;                          /* sample weight; 0 = class not taught */
    cv::Vec3d mean{0, 0, 0};
    cv::Matx33d cov = cv::Matx33d::zeros(); /* of the samples, before the floor */
    cv::Matx33d inv = cv::Matx33d::zeros(); /* inverse of cov + floor */
};

class ColourModel {
  public:
    explicit ColourModel(const ModelParams &p = ModelParams()) : params_(p) {}
    const ModelParams &params() const { return params_; }
    void set_params(const ModelParams &p);

    /* Adds one sample colour (RGB) of class c. */
    void add_rgb(int c, double r, double g, double b, double w = 1.0);
    std::array<ClassAccum, 7> &accum() { return acc_; }
    const std::array<ClassAccum, 7> &accum() const { return acc_; }
    /* Recomputes the class models from the statistics (after adds). */
    void update();
    const ClassModel &cls(int c) const { return cls_[c]; }

    /* Class of minimum distance (eq. 4.1 in this space), or -1 beyond the threshold. */
    int classify(double r, double g, double b, double *dist = nullptr) const;
    double distance(int c, double r, double g, double b) const;
    void build_lut(xbv_lut_t *lut) const;

    /* YAML (cv::FileStorage): space, threshold, floors, per class name,
     * weight, mean, covariance, sums; false with a reason naming the file. */
    bool save(const std::string &path, std::string &err) const;
    bool load(const std::string &path, std::string &err);

  private:
    ModelParams params_;
    std::array<ClassAccum, 7> acc_;
    std::array<ClassModel, 7> cls_;
};

} // namespace xbv
#endif
