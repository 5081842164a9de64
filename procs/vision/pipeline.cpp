/* Frame checks, conversions and message filling of pipeline.hpp. */
#include "pipeline.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>

#include "../sim/render/jersey_layout.h"

namespace xbv {

static const char *format_name(int f)
{
    static const char *names[] = {"RGB8", "BGR8", "YUYV", "BAYER_RGGB8", "JPEG"};
    return f >= 0 && f <= 4 ? names[f] : "unknown";
}

std::string check_frame(const xb_frame_t &f, int width, int height)
{
    char buf[200];
    int bpp;
    switch (f.pixel_format) {
    case XB_FRAME_T_PIXEL_RGB8:
    case XB_FRAME_T_PIXEL_BGR8: bpp = 3; break;
    case XB_FRAME_T_PIXEL_YUYV: bpp = 2; break;
    case XB_FRAME_T_PIXEL_BAYER_RGGB8: bpp = 1; break;
    case XB_FRAME_T_PIXEL_JPEG: bpp = 0; break;
    default:
        snprintf(buf, sizeof buf, "frame %lld: unknown pixel format %d", (long long)f.seq, f.pixel_format);
        return buf;
    }
    if (f.width != width || f.height != height) {
        snprintf(buf, sizeof buf, "frame %lld: size %dx%d, calibration is %dx%d", (long long)f.seq, f.width, f.height,
                 width, height);
        return buf;
    }
    if (f.size < 0 || (f.size > 0 && !f.data)) {
        snprintf(buf, sizeof buf, "frame %lld: no data", (long long)f.seq);
        return buf;
    }
    if (bpp == 0)
        return f.size > 0 ? "" : "frame: empty JPEG";
    if (f.pixel_format == XB_FRAME_T_PIXEL_YUYV && width % 2) {
        snprintf(buf, sizeof buf, "frame %lld: YUYV needs an even width, got %d", (long long)f.seq, width);
        return buf;
    }
    if (f.stride < (int64_t)width * bpp) {
        snprintf(buf, sizeof buf, "frame %lld: stride %d < %d bytes for %d %s pixels", (long long)f.seq, f.stride,
                 width * bpp, width, format_name(f.pixel_format));
        return buf;
    }
    int64_t need = (int64_t)f.stride * (height - 1) + (int64_t)width * bpp;
    if (f.size < need) {
        snprintf(buf, sizeof buf, "frame %lld: truncated, %d bytes of %lld for %dx%d %s", (long long)f.seq, f.size,
                 (long long)need, width, height, format_name(f.pixel_format));
        return buf;
    }
    return "";
}

Pipeline::Pipeline(const xb_camera_model_t &cam, xbv_lut_t lut, const PipelineOptions &opt)
    : cam_(cam), lut_(lut), opt_(opt), p2f_(cam)
{
    xbv_jersey_params_default(&jp_, p2f_.scale_at_centre(XB_ROBOT_TOP), p2f_.scale_at_centre(XB_BALL_RADIUS));
    fold_unsegmented();
    size_t px = (size_t)cam.width * cam.height;
    if (xbv_seg_init(&seg_, cam.width, cam.height, px / 4 + 4096, px / 16 + 1024))
        throw std::bad_alloc();
    for (const cv::Point2d &p : opt.boundary) {
        boundary_.push_back(p.x);
        boundary_.push_back(p.y);
    }
}

void Pipeline::fold_unsegmented()
{
    /* Classes nobody segments become NONE in the table: carpet/none flicker then makes no run boundaries. */
    for (size_t i = 0; i < lut_.size; i++)
        if (lut_.table[i] != XBV_LUT_NONE && !((opt_.class_mask >> lut_.table[i]) & 1))
            lut_.table[i] = XBV_LUT_NONE;
    lut_.box_valid = 0;
    box_age_ = kBoxEvery; /* a new box from the next frame */
}

void Pipeline::seed_box(const uint8_t *img, size_t stride, xbv_order_t order)
{
    /* The NONE pixels on a sparse grid: mostly the carpet as the camera sees it now. */
    const int step = std::max(4, cam_.width / 48);
    box_px_.clear();
    for (int v = step / 2; v < cam_.height; v += step)
        for (int u = step / 2; u < cam_.width; u += step) {
            const uint8_t *p = img + (size_t)v * stride + 3 * (size_t)u;
            std::array<uint8_t, 3> c = {p[order == XBV_BGR ? 2 : 0], p[1], p[order == XBV_BGR ? 0 : 2]};
            if (lut_.table[xbv_lut_index(&lut_, c[0], c[1], c[2])] == XBV_LUT_NONE)
                box_px_.push_back(c);
        }
    lut_.box_valid = 0;
    if (box_px_.size() >= 16)
        xbv_lut_fit_none_box(&lut_, reinterpret_cast<const uint8_t(*)[3]>(box_px_.data()), box_px_.size());
}

void Pipeline::set_lut(const xbv_lut_t &lut)
{
    if (lut.bits != lut_.bits) {
        xbv_lut_t fresh;
        if (xbv_lut_init(&fresh, lut.bits))
            throw std::bad_alloc();
        xbv_lut_free(&lut_);
        lut_ = fresh;
    }
    std::copy(lut.table, lut.table + lut.size, lut_.table);
    fold_unsegmented();
}

Pipeline::~Pipeline()
{
    xbv_seg_free(&seg_);
    xbv_lut_free(&lut_);
}

const Result &Pipeline::process_rgb(const uint8_t *img, size_t stride, xbv_order_t order)
{
    img_ = {img, stride, order};
    if (++box_age_ >= kBoxEvery) {
        seed_box(img, stride, order);
        box_age_ = 0;
    }
    xbv_segment_rgb(&seg_, &lut_, img, cam_.width, cam_.height, stride, order, opt_.class_mask, opt_.min_area);
    res_.regions = seg_.regions;
    res_.num_regions = seg_.num_regions;
    res_.robots.resize(XBV_MAX_ROBOTS);
    int n = xbv_find_robots(&jp_, &js_, seg_.regions, seg_.num_regions, PixelToField::callback, &p2f_,
                            res_.robots.data(), XBV_MAX_ROBOTS);
    res_.robots.resize(n);
    res_.has_ball = xbv_find_ball(&jp_, seg_.regions, seg_.num_regions,
                                  reinterpret_cast<const double(*)[2]>(boundary_.data()), (int)boundary_.size() / 2,
                                  PixelToField::callback, &p2f_, &res_.ball) == 1;
    return res_;
}

bool frame_to_rgb(const xb_frame_t &f, cv::Mat &rgb, std::string &err)
{
    switch (f.pixel_format) {
    case XB_FRAME_T_PIXEL_RGB8:
        cv::Mat(f.height, f.width, CV_8UC3, f.data, f.stride).copyTo(rgb);
        return true;
    case XB_FRAME_T_PIXEL_BGR8:
        cv::cvtColor(cv::Mat(f.height, f.width, CV_8UC3, f.data, f.stride), rgb, cv::COLOR_BGR2RGB);
        return true;
    case XB_FRAME_T_PIXEL_YUYV:
        cv::cvtColor(cv::Mat(f.height, f.width, CV_8UC2, f.data, f.stride), rgb, cv::COLOR_YUV2RGB_YUYV);
        return true;
    case XB_FRAME_T_PIXEL_BAYER_RGGB8:
        /* OpenCV names Bayer patterns by the second row's first two pixels: RGGB is "BG". */
        cv::cvtColor(cv::Mat(f.height, f.width, CV_8UC1, f.data, f.stride), rgb, cv::COLOR_BayerBG2RGB);
        return true;
    case XB_FRAME_T_PIXEL_JPEG: {
        cv::Mat bgr = cv::imdecode(cv::Mat(1, f.size, CV_8U, f.data), cv::IMREAD_COLOR);
        if (bgr.empty() || bgr.cols != f.width || bgr.rows != f.height) {
            err = "frame " + std::to_string(f.seq) + ": JPEG does not decode to " + std::to_string(f.width) + "x" +
                  std::to_string(f.height);
            return false;
        }
        cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
        return true;
    }
    }
    err = "frame " + std::to_string(f.seq) + ": unknown pixel format " + std::to_string(f.pixel_format);
    return false;
}

bool Pipeline::process_frame(const xb_frame_t &f, std::string &err)
{
    err = check_frame(f, cam_.width, cam_.height);
    if (!err.empty())
        return false;
    if (f.pixel_format == XB_FRAME_T_PIXEL_RGB8 || f.pixel_format == XB_FRAME_T_PIXEL_BGR8) {
        /* Classified in place: the LUT lookup reads the channels in either order. */
        process_rgb(f.data, (size_t)f.stride, f.pixel_format == XB_FRAME_T_PIXEL_BGR8 ? XBV_BGR : XBV_RGB);
        return true;
    }
    if (!frame_to_rgb(f, rgb_, err))
        return false;
    process_rgb(rgb_.data, rgb_.step, XBV_RGB);
    return true;
}

void Pipeline::fill_segments(const xb_frame_t &f, xb_segments_t *msg)
{
    seg_msg_.resize(res_.num_regions);
    for (size_t i = 0; i < res_.num_regions; i++) {
        const xbv_region_t &g = res_.regions[i];
        seg_msg_[i] = {(int8_t)g.cls, g.cx, g.cy, g.area, g.x0, g.y0, g.x1, g.y1};
    }
    msg->frame_utime = f.utime;
    msg->camera_id = f.camera_id;
    msg->num_segments = (int32_t)seg_msg_.size();
    msg->segments = seg_msg_.data();
}

void Pipeline::fill_detections(const xb_frame_t &f, xb_detections_t *msg)
{
    robot_msg_.clear();
    for (const xbv_robot_t &r : res_.robots)
        robot_msg_.push_back({(int8_t)r.team, (int8_t)r.id, r.x, r.y, r.phi, r.confidence, (int8_t)r.markers_seen,
                              (int8_t)r.reconstructed, r.px, r.py});
    ball_msg_.clear();
    if (res_.has_ball) {
        const xbv_ball_t &b = res_.ball;
        ball_msg_.push_back({b.x, b.y, b.z, b.confidence, b.area, b.px, b.py});
    }
    msg->frame_utime = f.utime;
    msg->camera_id = f.camera_id;
    msg->num_robots = (int32_t)robot_msg_.size();
    msg->robots = robot_msg_.data();
    msg->num_balls = (int32_t)ball_msg_.size();
    msg->balls = ball_msg_.data();
}

} // namespace xbv
