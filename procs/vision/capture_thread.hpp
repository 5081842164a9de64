/* The capture thread of §4.6.1, shared by vision-capture and by vision
 * when it captures itself: it reads the source into the 3-buffer ring
 * (capture_ring.hpp), paced to fps for files and directories, and signals
 * an eventfd that the LCM loop watches, so capture never waits on the
 * consumer; a frame the consumer has not taken in time is overwritten
 * (dropped): the newest frame wins, or with a queue, frames come in order
 * and only a consumer late by more than the queue loses the oldest. */
#ifndef XBV_CAPTURE_THREAD_HPP
#define XBV_CAPTURE_THREAD_HPP
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "capture_ring.hpp"
#include "capture_source.hpp"
#include "xb_frame_t.h"

namespace xbv {

struct CaptureOptions {
    CaptureSource::Kind kind = CaptureSource::DEVICE;
    std::string source;
    double fps = 0;   /* 0 = the source's rate (images: 50) */
    bool loop = false;
    int preload = 0;  /* images: decode once, keep this many copies of each in memory (0 = read files live) */
    int queue = 0;    /* 0: the newest frame wins (CaptureRing); N >= 3: frames in order, N buffers (CaptureQueue) */
};

class CaptureThread {
  public:
    ~CaptureThread() { stop(); }
    /* Opens the source and starts the thread; false with a one-line reason naming the source. */
    bool start(const CaptureOptions &o, std::string &err);
    /* Readable when a frame, an error or the end is pending. */
    int fd() const { return efd_; }
    /* On the fd: clears it; the newest frame or nullptr, and a read error of the thread in err. */
    const CapturedFrame *take(std::string &err);
    bool done() const { return done_.load(); }
    int64_t dropped() const { return ring_ ? ring_->dropped() : 0; }
    void stop();

  private:
    void run();

    CaptureOptions opt_;
    CaptureSource src_;
    std::unique_ptr<FrameBuffers> ring_;
    int efd_ = -1;
    std::thread thread_;
    std::atomic<bool> done_{false}, quit_{false};
    std::mutex err_mu_;
    std::string pending_err_;
};

/* CLOCK_MONOTONIC, microseconds (the capture times of CapturedFrame). */
int64_t capture_mono_us();

/* A captured frame as a BGR8 xb_frame_t pointing at its pixels (no copy);
 * the monotonic capture time becomes a wall-clock utime at now_utime, so a
 * clock step cannot reorder frames.  seq is the caller's. */
xb_frame_t frame_message(const CapturedFrame &c, int camera_id, int64_t now_utime);

} // namespace xbv
#endif
