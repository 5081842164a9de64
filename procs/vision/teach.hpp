/* Colour learning of teach-colors (§4.6.2): labelled regions -> per-class
 * mean and inverse covariance in RGB -> LUT by minimum Mahalanobis distance
 * (eq. 4.1), with a rejection threshold for "none".
 *
 * Label file (one region per line, '#' comments):
 *   image PATH                     following regions are in this image (relative to the label file)
 *   frame LOG N [CHANNEL]          ... in the N-th (0-based) frame on CHANNEL (default FRAME) of an LCM log
 *   CLASS rect X0 Y0 X1 Y1         pixel rectangle, inclusive
 *   CLASS circle CX CY R           disc
 *   CLASS poly X1 Y1 X2 Y2 ...     polygon (>= 3 corners)
 * CLASS is one of carpet white green orange yellow blue black. */
#ifndef XBV_TEACH_HPP
#define XBV_TEACH_HPP
#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

#include "xbv_lut.h"

namespace xbv {

extern const char *const kClassNames[7];
int class_from_name(const std::string &name); /* -1 if unknown */

struct Region {
    int cls;
    std::vector<cv::Point> poly; /* rect and circle become polygons */
};

struct LabelledImage {
    std::string image_path;      /* an image file, or */
    std::string log_path;        /* an LCM log with ... */
    std::string channel = "FRAME";
    long frame_index = -1;       /* ... this frame on channel */
    std::vector<Region> regions;
};

/* false with a reason naming the file and line. */
bool parse_labels(const std::string &path, std::vector<LabelledImage> &out, std::string &err);

/* The labelled image as RGB8: the file (its name looked up in image_dir if
 * that is given), or the frame decoded from the log (any pixel format). */
bool load_labelled_image(const LabelledImage &li, const std::string &image_dir, cv::Mat &rgb, std::string &err);

struct ClassStats {
    long count = 0;
    cv::Vec3d mean;
    cv::Matx33d inv_cov;
};

class Teacher {
  public:
    /* Adds the pixels of each region of an RGB8 image. */
    void add(const cv::Mat &rgb, const std::vector<Region> &regions);
    /* Mean and inverse covariance per class; classes without samples keep count 0. */
    std::array<ClassStats, 7> stats() const;
    /* Pixels used, per class. */
    const std::vector<cv::Vec3b> &samples(int cls) const { return samples_[cls]; }

  private:
    std::array<std::vector<cv::Vec3b>, 7> samples_;
};

/* LUT cell -> class of minimum Mahalanobis distance, or NONE beyond threshold. */
void build_lut(const std::array<ClassStats, 7> &stats, double threshold, xbv_lut_t *lut);

bool save_stats(const std::string &path, const std::array<ClassStats, 7> &stats, double threshold, std::string &err);

/* confusion[true][predicted], predicted 7 = none. */
std::array<std::array<long, 8>, 7> confusion(const Teacher &t, const xbv_lut_t *lut);

} // namespace xbv
#endif
