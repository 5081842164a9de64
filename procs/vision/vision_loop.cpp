/* Publishing and online refinement of vision_loop.hpp. */
#include "vision_loop.hpp"

#include <time.h>

#include <cmath>
#include <cstdio>

#include "xb_msg_types.h"

namespace xbv {

static double clock_ms(clockid_t c)
{
    timespec t;
    clock_gettime(c, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}
static double mono_ms() { return clock_ms(CLOCK_MONOTONIC); }
static double cpu_ms() { return clock_ms(CLOCK_THREAD_CPUTIME_ID); }

VisionLoop::VisionLoop(xb_proc_t *proc, std::unique_ptr<Pipeline> pipe, const VisionOutputs &out)
    : proc_(proc), pipe_(std::move(pipe)), out_(out)
{
    if (out_.frame_rate > 0)
        viewer_ = std::make_unique<FramePublisher>(proc_->lcm, out_.frame_ch);
}

void VisionLoop::enable_refine(const ColourModel &taught, const OnlineRefine &r)
{
    refiner_ = std::make_unique<Refiner>(pipe_->camera(), taught);
    ref_opt_ = r;
}

bool VisionLoop::frame(const xb_frame_t &f, std::string &err)
{
    double t0 = mono_ms(), c0 = cpu_ms();
    if (!pipe_->process_frame(f, err))
        return false;
    double t1 = mono_ms();
    t_.pipeline += t1 - t0;
    t_.pipeline_cpu += cpu_ms() - c0;
    t_.frames++;
    publish_results(f);
    double t2 = mono_ms();
    refine_after(f.utime);
    t_.refine += mono_ms() - t2;
    return true;
}

void VisionLoop::report(FILE *out) const
{
    double n = t_.frames ? (double)t_.frames : 1.0;
    fprintf(out,
            "vision: %ld frames; mean ms per frame: handler %.3f (cpu %.3f), pipeline %.3f (cpu %.3f), SEGMENTS %.3f, "
            "DETECTIONS %.3f, refinement %.3f, FRAME for viewers %.3f\n",
            t_.frames, t_.handler / n, t_.handler_cpu / n, t_.pipeline / n, t_.pipeline_cpu / n, t_.segments / n,
            t_.detections / n, t_.refine / n, t_.viewer_frames / n);
}

void VisionLoop::publish_results(const xb_frame_t &f)
{
    int64_t now = xb_proc_now(proc_);
    double t0 = mono_ms();
    if (out_.segments) {
        xb_segments_t seg{};
        pipe_->fill_segments(f, &seg);
        seg.utime = now;
        seg.seq = seg_seq_++;
        xb_proc_publish(proc_, out_.seg_ch.c_str(), XB_MSG(segments_t), &seg);
    }
    double t1 = mono_ms();
    t_.segments += t1 - t0;
    xb_detections_t det{};
    pipe_->fill_detections(f, &det);
    det.utime = now;
    det.seq = det_seq_++;
    xb_proc_publish(proc_, out_.det_ch.c_str(), XB_MSG(detections_t), &det);
    t_.detections += mono_ms() - t1;
}

void VisionLoop::refine_after(int64_t utime)
{
    if (!refiner_)
        return;
    const Pipeline::Image &img = pipe_->image();
    refiner_->collect(img.data, img.stride, img.order, pipe_->result(), utime);
    const int64_t period = (int64_t)(ref_opt_.period * 1e6);
    if (next_rebuild_ == 0) {
        last_rebuild_ = utime;
        next_rebuild_ = utime + period;
        return;
    }
    /* Time running backwards (a replay starting again) rebuilds and starts the schedule anew. */
    if (utime < next_rebuild_ && utime >= last_rebuild_)
        return;
    ColourModel m = refiner_->model();
    xbv_lut_t lut;
    if (xbv_lut_init(&lut, pipe_->lut_bits()))
        return;
    m.build_lut(&lut);
    pipe_->set_lut(lut);
    refiner_->set_current(m);
    if (ref_opt_.half_life > 0) {
        double dt = std::min(std::max((utime - last_rebuild_) * 1e-6, 0.0), 10 * ref_opt_.period);
        refiner_->decay(std::pow(0.5, dt / ref_opt_.half_life));
    }
    rebuilds_++;
    if (!ref_opt_.out_prefix.empty()) {
        char cerr[256];
        std::string err;
        if (xbv_lut_save(&lut, (ref_opt_.out_prefix + ".lut").c_str(), cerr, sizeof cerr))
            xb_proc_bad_input(proc_, "refine: %s", cerr);
        else if (!m.save(ref_opt_.out_prefix + ".yaml", err))
            xb_proc_bad_input(proc_, "refine: %s", err.c_str());
    }
    xbv_lut_free(&lut);
    last_rebuild_ = utime;
    next_rebuild_ = utime + period;
}

void VisionLoop::maybe_publish_frame(const xb_frame_t &f)
{
    if (!(out_.frame_rate > 0))
        return;
    if (f.utime + (int64_t)2e6 < next_frame_out_)
        next_frame_out_ = f.utime; /* the clock went back */
    if (f.utime < next_frame_out_)
        return;
    xb_frame_t m = f;
    m.seq = frame_seq_;
    double t0 = mono_ms();
    if (viewer_->offer(m)) {
        frame_seq_++;
        next_frame_out_ = f.utime + (int64_t)(1e6 / out_.frame_rate);
    }
    t_.viewer_frames += mono_ms() - t0;
    long n = viewer_->published(); /* the thread's publications, counted here where PROC_STATUS is made */
    proc_->messages_out += n - viewer_counted_;
    viewer_counted_ = n;
}

} // namespace xbv
