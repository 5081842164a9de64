/* One frame through the vision (§4.6): check the frame against what was
 * announced, convert YUYV / Bayer / JPEG to RGB with OpenCV (RGB8 and BGR8
 * are classified in place), classify + segment (xbv_segment.h; every 64
 * frames the classifier's carpet box is seeded anew from the frame), find
 * the robots and the ball (xbv_jersey.h), and fill SEGMENTS and DETECTIONS.
 * No LCM I/O here: messages in, messages out. */
#ifndef XBV_PIPELINE_HPP
#define XBV_PIPELINE_HPP
#include <opencv2/core.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "pixel_to_field.hpp"
#include "xb_detections_t.h"
#include "xb_frame_t.h"
#include "xb_segments_t.h"
#include "xbv_jersey.h"
#include "xbv_segment.h"

namespace xbv {

struct PipelineOptions {
    uint32_t class_mask = (1u << 1) | (1u << 2) | (1u << 3) | (1u << 4) | (1u << 5); /* not carpet, black */
    int32_t min_area = 2;                   /* pixels, smaller regions are dropped */
    std::vector<cv::Point2d> boundary;      /* ball search polygon, pixels (empty = whole image) */
};

struct Result {
    const xbv_region_t *regions = nullptr;
    size_t num_regions = 0;
    std::vector<xbv_robot_t> robots;
    bool has_ball = false;
    xbv_ball_t ball{};
};

/* "" if the frame can be processed at width x height, else what is wrong. */
std::string check_frame(const xb_frame_t &f, int width, int height);
/* A checked frame of any format as RGB8 (a copy); false with the reason. */
bool frame_to_rgb(const xb_frame_t &f, cv::Mat &rgb, std::string &err);

class Pipeline {
  public:
    /* Takes ownership of lut. */
    Pipeline(const xb_camera_model_t &cam, xbv_lut_t lut, const PipelineOptions &opt);
    ~Pipeline();
    Pipeline(const Pipeline &) = delete;
    Pipeline &operator=(const Pipeline &) = delete;

    /* Packed RGB8/BGR8 rows of the calibrated size. */
    const Result &process_rgb(const uint8_t *img, size_t stride, xbv_order_t order);
    /* Any frame_t; false with a reason in err (frame counted as bad by the caller). */
    bool process_frame(const xb_frame_t &f, std::string &err);
    const Result &result() const { return res_; }
    /* Forget the previous frame (no reconstruction across a cut). */
    void reset_tracking() { js_.num_prev = 0; }
    /* Replaces the LUT by a copy of lut (same bit depth or not), e.g. after a refinement. */
    void set_lut(const xbv_lut_t &lut);
    int lut_bits() const { return lut_.bits; }

    /* The pixel rows the last result was computed from (the frame's own
     * data, or the RGB conversion), valid until the next call. */
    struct Image {
        const uint8_t *data = nullptr;
        size_t stride = 0;
        xbv_order_t order = XBV_RGB;
    };
    const Image &image() const { return img_; }

    /* The last result as messages (arrays point into this object until the next call). */
    void fill_segments(const xb_frame_t &f, xb_segments_t *msg);
    void fill_detections(const xb_frame_t &f, xb_detections_t *msg);

    const xbv_jersey_params_t &jersey_params() const { return jp_; }
    xbv_jersey_params_t &jersey_params() { return jp_; }
    const xb_camera_model_t &camera() const { return cam_; }

  private:
    void fold_unsegmented();
    /* The classifier's NONE box (xbv_lut_set_none_box) around the carpet of this frame. */
    void seed_box(const uint8_t *img, size_t stride, xbv_order_t order);
    static constexpr int kBoxEvery = 64; /* frames between new boxes: the light changes slowly */

    xb_camera_model_t cam_;
    xbv_lut_t lut_;
    PipelineOptions opt_;
    Image img_;
    int box_age_ = kBoxEvery;
    std::vector<std::array<uint8_t, 3>> box_px_;
    PixelToField p2f_;
    xbv_jersey_params_t jp_;
    xbv_jersey_state_t js_{};
    xbv_seg_t seg_{};
    Result res_;
    cv::Mat rgb_;
    std::vector<double> boundary_;
    std::vector<xb_segment_t> seg_msg_;
    std::vector<xb_robot_detection_t> robot_msg_;
    std::vector<xb_ball_detection_t> ball_msg_;
};

} // namespace xbv
#endif
