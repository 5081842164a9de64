/* FRAME for viewers from a process that captures itself, off its loop: at
 * 1920x1200 one FRAME is 6.9 MB, and publishing it over udpm hands 106
 * datagrams to every LCM socket of the set, tens of milliseconds in the
 * sender's system call, long enough for the capture ring to drop frames.
 * offer() encodes the frame into the publisher's buffer (one copy) if the
 * previous one is out, and a thread of its own does the lcm_publish; a
 * frame offered while it is busy is skipped (viewers get what they can). */
#ifndef XBV_FRAME_PUBLISHER_HPP
#define XBV_FRAME_PUBLISHER_HPP
#include <lcm/lcm.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "xb_frame_t.h"

namespace xbv {

class FramePublisher {
  public:
    FramePublisher(lcm_t *lcm, const std::string &channel);
    ~FramePublisher();
    FramePublisher(const FramePublisher &) = delete;
    FramePublisher &operator=(const FramePublisher &) = delete;

    /* true if f was taken (encoded now, published soon), false if the thread is still busy. */
    bool offer(const xb_frame_t &f);
    /* Frames published so far. */
    long published() const { return published_.load(); }

  private:
    void run();

    lcm_t *lcm_;
    std::string channel_;
    std::vector<uint8_t> buf_;
    std::mutex mu_;
    std::condition_variable cv_;
    bool pending_ = false, quit_ = false;
    std::atomic<long> published_{0};
    std::thread thread_;
};

} // namespace xbv
#endif
