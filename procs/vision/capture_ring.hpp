/* Buffers between a capture thread and its consumer; capture always has a
 * free buffer to fill (never waits).  CaptureRing, the 3-buffer ring of
 * §4.6.1: the consumer always takes the newest complete frame, a frame not
 * taken in time is overwritten (dropped), never queued; lock-free, one
 * atomic holds the index of the middle buffer and whether it is fresh.
 * CaptureQueue of depth buffers: the consumer takes the frames in order;
 * besides the one being filled and the one the consumer holds, depth - 2
 * can wait, so a consumer that falls behind for a few frame periods (a
 * loaded machine's scheduling) catches up instead of losing frames; only
 * when all are taken is the oldest waiting one overwritten (dropped). */
#ifndef XBV_CAPTURE_RING_HPP
#define XBV_CAPTURE_RING_HPP
#include <opencv2/core.hpp>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

namespace xbv {

struct CapturedFrame {
    cv::Mat bgr;
    int64_t mono_us = 0;   /* capture time, CLOCK_MONOTONIC */
    int64_t index = 0;     /* frames captured before this one */
};

class FrameBuffers {
  public:
    virtual ~FrameBuffers() = default;
    /* Capture side: the buffer to fill, then commit() it. */
    virtual CapturedFrame &back() = 0;
    virtual void commit() = 0;
    /* Consumer side: the next frame, or nullptr if none; valid until the next take. */
    virtual const CapturedFrame *take() = 0;
    virtual int64_t dropped() const = 0;
};

class CaptureRing : public FrameBuffers {
  public:
    CapturedFrame &back() override { return slots_[back_]; }
    void commit() override
    {
        int prev = middle_.exchange(back_ | kFresh);
        if (prev & kFresh)
            dropped_++;
        back_ = prev & 3;
    }
    /* The newest committed frame, or nullptr if none since the last take. */
    const CapturedFrame *take() override
    {
        if (!(middle_.load() & kFresh))
            return nullptr;
        front_ = middle_.exchange(front_) & 3;
        return &slots_[front_];
    }
    int64_t dropped() const override { return dropped_.load(); }

  private:
    static constexpr int kFresh = 4;
    CapturedFrame slots_[3];
    int back_ = 0, front_ = 1;
    std::atomic<int> middle_{2};
    std::atomic<int64_t> dropped_{0};
};

class CaptureQueue : public FrameBuffers {
  public:
    explicit CaptureQueue(int depth) : slots_((size_t)(depth < 3 ? 3 : depth)) {}
    CapturedFrame &back() override { return slots_[(size_t)filling_]; }
    void commit() override
    {
        std::lock_guard<std::mutex> lock(mu_);
        waiting_.push_back(filling_);
        /* the next slot to fill: one neither waiting nor held by the consumer, else the oldest waiting */
        for (int i = 0; i < (int)slots_.size(); i++)
            if (i != held_ && std::find(waiting_.begin(), waiting_.end(), i) == waiting_.end()) {
                filling_ = i;
                return;
            }
        filling_ = waiting_.front();
        waiting_.pop_front();
        dropped_++;
    }
    /* The oldest waiting frame (the one taken before is released), or nullptr. */
    const CapturedFrame *take() override
    {
        std::lock_guard<std::mutex> lock(mu_);
        held_ = -1;
        if (waiting_.empty())
            return nullptr;
        held_ = waiting_.front();
        waiting_.pop_front();
        return &slots_[(size_t)held_];
    }
    int64_t dropped() const override { return dropped_.load(); }

  private:
    std::vector<CapturedFrame> slots_;
    std::mutex mu_;
    std::deque<int> waiting_; /* committed, not yet taken, oldest first */
    int filling_ = 0, held_ = -1;
    std::atomic<int64_t> dropped_{0};
};

} // namespace xbv
#endif
