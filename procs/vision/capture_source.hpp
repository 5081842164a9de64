/* Frame sources of the capture thread: a V4L2 camera or a video file
 * through cv::VideoCapture, or a directory of images (sorted by name),
 * read live or preloaded into memory (each image decoded once, kept in
 * several copies so the frames handed out are spread over more memory than
 * the caches hold, as a camera's fresh buffers are). */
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
    /* Images only: decode them all now, copies times each; read() then hands them out without copying. */
    bool preload(int copies, std::string &err);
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
    std::vector<cv::Mat> pool_; /* preloaded frames, in the order read() returns them */
    size_t next_ = 0;
};

} // namespace xbv
#endif
