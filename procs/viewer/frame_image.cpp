/* Frames to pictures, classes to colours (frame_image.hpp). */
#include "frame_image.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "../vision/xbv_classify.h"
#include "xb/segment_t.hpp"

namespace viewer {

cv::Mat frame_to_rgb(const xb::frame_t &f, std::string *why)
{
    using F = xb::frame_t;
    /* World::apply checked size, stride and format against the data. */
    uint8_t *data = const_cast<uint8_t *>(f.data.data());
    cv::Mat out;
    switch (f.pixel_format) {
    case F::PIXEL_RGB8:
        out = cv::Mat(f.height, f.width, CV_8UC3, data, f.stride);
        break;
    case F::PIXEL_BGR8:
        cv::cvtColor(cv::Mat(f.height, f.width, CV_8UC3, data, f.stride), out, cv::COLOR_BGR2RGB);
        break;
    case F::PIXEL_YUYV:
        cv::cvtColor(cv::Mat(f.height, f.width, CV_8UC2, data, f.stride), out, cv::COLOR_YUV2RGB_YUYV);
        break;
    case F::PIXEL_BAYER_RGGB8:
        /* OpenCV names Bayer patterns by the second row: an RGGB sensor is "BG". */
        cv::cvtColor(cv::Mat(f.height, f.width, CV_8UC1, data, f.stride), out, cv::COLOR_BayerBG2RGB);
        break;
    case F::PIXEL_JPEG: {
        cv::Mat bgr = cv::imdecode(cv::Mat(1, (int)f.data.size(), CV_8UC1, data), cv::IMREAD_COLOR);
        if (bgr.empty() || bgr.cols != f.width || bgr.rows != f.height) {
            *why = "JPEG does not decode to the frame's size";
            return cv::Mat();
        }
        cv::cvtColor(bgr, out, cv::COLOR_BGR2RGB);
        break;
    }
    default:
        *why = "unknown pixel format";
        return cv::Mat();
    }
    return out;
}

QColor class_colour(int c)
{
    using S = xb::segment_t;
    switch (c) {
    case S::CLASS_CARPET: return QColor(20, 80, 30);
    case S::CLASS_WHITE: return QColor(240, 240, 240);
    case S::CLASS_GREEN: return QColor(60, 230, 60);
    case S::CLASS_ORANGE: return QColor(255, 120, 0);
    case S::CLASS_YELLOW: return QColor(250, 230, 0);
    case S::CLASS_BLUE: return QColor(30, 80, 255);
    case S::CLASS_BLACK: return QColor(10, 10, 10);
    default: return QColor(150, 0, 150);
    }
}

Classifier::~Classifier() { xbv_lut_free(&lut_); }

int Classifier::load(const std::string &path, std::string *err)
{
    char e[256] = "";
    xbv_lut_free(&lut_);
    if (xbv_lut_load(&lut_, path.c_str(), e, sizeof e) != 0) {
        *err = e;
        return -1;
    }
    return 0;
}

cv::Mat Classifier::classify(const cv::Mat &rgb) const
{
    cv::Mat out(rgb.rows, rgb.cols, CV_8UC3);
    std::vector<uint8_t> classes(rgb.cols);
    uint8_t palette[256][3];
    for (int c = 0; c < 256; c++) {
        QColor q = class_colour(c == XBV_LUT_NONE ? -1 : c);
        palette[c][0] = (uint8_t)q.red();
        palette[c][1] = (uint8_t)q.green();
        palette[c][2] = (uint8_t)q.blue();
    }
    for (int y = 0; y < rgb.rows; y++) {
        xbv_classify_row(&lut_, rgb.ptr<uint8_t>(y), rgb.cols, XBV_RGB, classes.data());
        uint8_t *o = out.ptr<uint8_t>(y);
        for (int x = 0; x < rgb.cols; x++)
            memcpy(o + 3 * x, palette[classes[x]], 3);
    }
    return out;
}

} // namespace viewer
