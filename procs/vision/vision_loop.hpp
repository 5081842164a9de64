/* The vision process's per-frame work, between its LCM wiring and the
 * pipeline: a frame (from FRAME, decoded in place, or from its own capture
 * thread) goes through the pipeline; SEGMENTS and DETECTIONS are published;
 * with online refinement the refiner collects and, every refine period of
 * frame time, the LUT is rebuilt from the taught plus collected statistics
 * (older samples fading with the half-life) and optionally written out;
 * in capture mode FRAME is published for viewers at a low rate, by a
 * thread of its own (frame_publisher.hpp). */
#ifndef XBV_VISION_LOOP_HPP
#define XBV_VISION_LOOP_HPP
#include <cstdio>
#include <memory>
#include <string>

#include "frame_publisher.hpp"
#include "pipeline.hpp"
#include "refine.hpp"
#include "xb_proc.h"

namespace xbv {

struct VisionOutputs {
    std::string seg_ch = "SEGMENTS", det_ch = "DETECTIONS", frame_ch = "FRAME";
    bool segments = true;
    double frame_rate = 0; /* capture mode: FRAME for viewers at most this often (Hz), 0 = never */
};

struct OnlineRefine {
    double period = 2.0;     /* s of frame time between rebuilds */
    double half_life = 300;  /* s; 0 = keep every sample */
    std::string out_prefix;  /* write PREFIX.lut and PREFIX.yaml at every rebuild ("" = not) */
};

class VisionLoop {
  public:
    VisionLoop(xb_proc_t *proc, std::unique_ptr<Pipeline> pipe, const VisionOutputs &out);
    /* Starts online refinement from the taught statistics. */
    void enable_refine(const ColourModel &taught, const OnlineRefine &r);

    /* A checked frame through everything; false (counted as bad input by the caller) with the reason. */
    bool frame(const xb_frame_t &f, std::string &err);
    /* Capture mode: publishes f on FRAME if the viewer rate allows (f.data must be valid). */
    void maybe_publish_frame(const xb_frame_t &f);
    long rebuilds() const { return rebuilds_; }
    /* The last frame's result (what DETECTIONS and SEGMENTS were made of). */
    const Result &result() const { return pipe_->result(); }

    /* Where a frame's time goes (ms summed over frames, wall clock and this
     * thread's CPU time, which a preemption does not lengthen), for the exit report. */
    struct Times {
        long frames = 0;
        double pipeline = 0, segments = 0, detections = 0, refine = 0, viewer_frames = 0, handler = 0;
        double pipeline_cpu = 0, handler_cpu = 0;
    };
    const Times &times() const { return t_; }
    /* The caller's whole handling of one frame (wall, CPU ms), counted in the report. */
    void add_handler_time(double wall_ms, double cpu_ms)
    {
        t_.handler += wall_ms;
        t_.handler_cpu += cpu_ms;
    }
    /* One line: frames and the mean ms of each part. */
    void report(FILE *f) const;

  private:
    void publish_results(const xb_frame_t &f);
    void refine_after(int64_t utime);

    xb_proc_t *proc_;
    std::unique_ptr<Pipeline> pipe_;
    VisionOutputs out_;
    std::unique_ptr<Refiner> refiner_;
    std::unique_ptr<FramePublisher> viewer_; /* capture mode, frame_rate > 0 */
    long viewer_counted_ = 0;
    OnlineRefine ref_opt_;
    int64_t next_rebuild_ = 0, last_rebuild_ = 0, next_frame_out_ = 0;
    int64_t seg_seq_ = 0, det_seq_ = 0, frame_seq_ = 0;
    long rebuilds_ = 0;
    Times t_;
};

} // namespace xbv
#endif
