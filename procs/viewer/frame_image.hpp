/* Camera frames as pictures: any FRAME pixel format to RGB (OpenCV), and the
 * colour-class picture of the colour teaching view, classified by the vision
 * module's own LUT code (procs/vision/xbv_classify.h), never a copy of it. */
#ifndef VIEWER_FRAME_IMAGE_HPP
#define VIEWER_FRAME_IMAGE_HPP
#include <string>

#include <QColor>
#include <opencv2/core.hpp>

#include "../vision/xbv_lut.h"
#include "xb/frame_t.hpp"

namespace viewer {

/* RGB8 picture of a frame, or an empty Mat with the reason in *why.  An RGB8 frame
 * is not copied: the Mat points into f.data and lives as long as f does. */
cv::Mat frame_to_rgb(const xb::frame_t &f, std::string *why);

/* The display colour of a colour class (segment_t.CLASS_*; anything else: the "none" grey). */
QColor class_colour(int color_class);

class Classifier {
  public:
    ~Classifier();
    /* 0, or -1 with a one-line reason naming the file. */
    int load(const std::string &lut_path, std::string *err);
    bool loaded() const { return lut_.table != nullptr; }
    /* RGB picture of the classes of an RGB picture. */
    cv::Mat classify(const cv::Mat &rgb) const;

  private:
    xbv_lut_t lut_{};
};

} // namespace viewer
#endif
