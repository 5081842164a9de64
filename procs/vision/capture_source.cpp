/* Device, video file and image directory sources of capture_source.hpp. */
#include "capture_source.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

namespace xbv {

static bool is_image(const std::filesystem::path &p)
{
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return (char)std::tolower(c); });
    return e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".bmp" || e == ".ppm" || e == ".pgm" || e == ".tif";
}

bool CaptureSource::open(Kind kind, const std::string &what, std::string &err)
{
    kind_ = kind;
    what_ = what;
    if (kind == IMAGES) {
        std::error_code ec;
        for (const auto &e : std::filesystem::directory_iterator(what, ec))
            if (e.is_regular_file() && is_image(e.path()))
                files_.push_back(e.path().string());
        if (ec) {
            err = "cannot read image directory '" + what + "': " + ec.message();
            return false;
        }
        if (files_.empty()) {
            err = "no images (png, jpg, bmp, ppm, tif) in directory '" + what + "'";
            return false;
        }
        std::sort(files_.begin(), files_.end());
        return true;
    }
    bool ok;
    if (kind == DEVICE) {
        char *end;
        long idx = std::strtol(what.c_str(), &end, 10);
        ok = *end == '\0' ? cap_.open((int)idx, cv::CAP_V4L2) : cap_.open(what, cv::CAP_V4L2);
    } else {
        if (!std::filesystem::is_regular_file(what)) {
            err = "no video file '" + what + "'";
            return false;
        }
        ok = cap_.open(what);
    }
    if (!ok || !cap_.isOpened()) {
        err = std::string("cannot open ") + (kind == DEVICE ? "video device '" : "video file '") + what + "'";
        return false;
    }
    return true;
}

bool CaptureSource::preload(int copies, std::string &err)
{
    if (kind_ != IMAGES) {
        err = "only an image directory can be preloaded";
        return false;
    }
    std::vector<cv::Mat> decoded;
    for (const std::string &f : files_) {
        decoded.push_back(cv::imread(f, cv::IMREAD_COLOR));
        if (decoded.back().empty()) {
            err = "cannot decode image '" + f + "'";
            return false;
        }
    }
    for (int k = 0; k < copies; k++)
        for (const cv::Mat &m : decoded)
            pool_.push_back(k == 0 ? m : m.clone());
    return true;
}

bool CaptureSource::read(cv::Mat &bgr, std::string &err)
{
    if (!pool_.empty()) {
        if (next_ >= pool_.size())
            return false;
        bgr = pool_[next_++];
        return true;
    }
    if (kind_ == IMAGES) {
        if (next_ >= files_.size())
            return false;
        const std::string &f = files_[next_++];
        bgr = cv::imread(f, cv::IMREAD_COLOR);
        if (bgr.empty()) {
            err = "cannot decode image '" + f + "'";
            return false;
        }
        return true;
    }
    if (!cap_.read(bgr) || bgr.empty()) {
        err = kind_ == DEVICE ? "video device '" + what_ + "' delivered no frame" : "";
        return false;
    }
    return true;
}

bool CaptureSource::rewind()
{
    if (kind_ == IMAGES) {
        next_ = 0;
        return true;
    }
    return kind_ == VIDEO && cap_.set(cv::CAP_PROP_POS_FRAMES, 0);
}

double CaptureSource::rate() const { return kind_ == IMAGES ? 0.0 : cap_.get(cv::CAP_PROP_FPS); }

} // namespace xbv
