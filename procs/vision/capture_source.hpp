/* Frame sources of vision-capture: a V4L2 camera or a video file through
 * cv::VideoCapture, or a directory of images (sorted by name). */
#ifndef XBV_CAPTURE_SOURCE_HPP
#define XBV_CAPTURE_SOURCE_HPP
#include <opencv2/videoio.hpp>

#include <string>
#include <vector>

namespace xbv {

class CaptureSource {
  public:
    enum Kind { DEVICE, VIDEO, IMAGES };
    /* false with a one-line reason naming the device, file or directory. */
    bool open(Kind kind, const std::string &what, std::string &err);
    /* Next frame (BGR8); false at the end of a file or directory, or on a read error (err says which). */
    bool read(cv::Mat &bgr, std::string &err);
    bool rewind();
    /* Frames per second the source announces (0 if none). */
    double rate() const;
    bool live() const { return kind_ == DEVICE; }

  private:
    Kind kind_ = DEVICE;
    std::string what_;
    cv::VideoCapture cap_;
    std::vector<std::string> files_;
    size_t next_ = 0;
};

} // namespace xbv
#endif
