/* The 3-buffer ring of §4.6.1 between the capture thread and the publisher:
 * capture always has a free buffer to fill (never waits), the publisher
 * always takes the newest complete frame; a frame not taken in time is
 * overwritten (dropped), never queued.  Lock-free: one atomic holds the
 * index of the middle buffer and whether it is fresh. */
#ifndef XBV_CAPTURE_RING_HPP
#define XBV_CAPTURE_RING_HPP
#include <opencv2/core.hpp>

#include <atomic>
#include <cstdint>

namespace xbv {

struct CapturedFrame {
    cv::Mat bgr;
    int64_t mono_us = 0;   /* capture time, CLOCK_MONOTONIC */
    int64_t index = 0;     /* frames captured before this one */
};

class CaptureRing {
  public:
    /* Capture side: the buffer to fill, then commit() it. */
    CapturedFrame &back() { return slots_[back_]; }
    void commit()
    {
        int prev = middle_.exchange(back_ | kFresh);
        if (prev & kFresh)
            dropped_++;
        back_ = prev & 3;
    }
    /* Publisher side: the newest committed frame, or nullptr if none since the last take. */
    const CapturedFrame *take()
    {
        if (!(middle_.load() & kFresh))
            return nullptr;
        front_ = middle_.exchange(front_) & 3;
        return &slots_[front_];
    }
    int64_t dropped() const { return dropped_.load(); }

  private:
    static constexpr int kFresh = 4;
    CapturedFrame slots_[3];
    int back_ = 0, front_ = 1;
    std::atomic<int> middle_{2};
    std::atomic<int64_t> dropped_{0};
};

} // namespace xbv
#endif
