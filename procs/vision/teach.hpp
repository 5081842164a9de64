/* Colour learning of teach-colors (§4.6.2): the pixels of labelled regions
 * become the class statistics of a ColourModel (colour_model.hpp), which
 * builds the LUT.
 *
 * Label file (one region per line, '#' comments):
 *   image PATH                     following regions are in this image (relative to the label file)
 *   frame LOG N [CHANNEL]          ... in the N-th (0-based) frame on CHANNEL (default FRAME) of an LCM log
 *   CLASS rect X0 Y0 X1 Y1         pixel rectangle, inclusive
 *   CLASS circle CX CY R           disc
 *   CLASS poly X1 Y1 X2 Y2 ...     polygon (>= 3 corners)
 *   CLASS point X Y [X Y ...]      clicked marker centres: a disc of radius 2 px around each
 * CLASS is one of carpet white green orange yellow blue black. */
#ifndef XBV_TEACH_HPP
#define XBV_TEACH_HPP
#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

#include "colour_model.hpp"
#include "xbv_lut.h"

namespace xbv {

extern const char *const kClassNames[7];
int class_from_name(const std::string &name); /* -1 if unknown */

constexpr int kPointRadius = 2; /* pixels, the disc of a 'point' label */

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

class Teacher {
  public:
    /* Adds the pixels of each region of an RGB8 image. */
    void add(const cv::Mat &rgb, const std::vector<Region> &regions);
    /* Pixels used, per class. */
    const std::vector<cv::Vec3b> &samples(int cls) const { return samples_[cls]; }
    /* The class statistics of every sample in the space of p. */
    ColourModel model(const ModelParams &p) const;

  private:
    std::array<std::vector<cv::Vec3b>, 7> samples_;
};

/* confusion[true][predicted], predicted 7 = none. */
std::array<std::array<long, 8>, 7> confusion(const Teacher &t, const xbv_lut_t *lut);

} // namespace xbv
#endif
