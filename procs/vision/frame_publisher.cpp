/* The publishing thread of frame_publisher.hpp. */
#include "frame_publisher.hpp"

#include <cstdio>

namespace xbv {

FramePublisher::FramePublisher(lcm_t *lcm, const std::string &channel) : lcm_(lcm), channel_(channel)
{
    thread_ = std::thread(&FramePublisher::run, this);
}

FramePublisher::~FramePublisher()
{
    {
        std::lock_guard<std::mutex> lock(mu_);
        quit_ = true;
    }
    cv_.notify_one();
    thread_.join();
}

bool FramePublisher::offer(const xb_frame_t &f)
{
    std::unique_lock<std::mutex> lock(mu_);
    if (pending_)
        return false;
    buf_.resize((size_t)xb_frame_t_encoded_size(&f));
    if (xb_frame_t_encode(buf_.data(), 0, (int)buf_.size(), &f) != (int)buf_.size())
        return false;
    pending_ = true;
    lock.unlock();
    cv_.notify_one();
    return true;
}

void FramePublisher::run()
{
    std::unique_lock<std::mutex> lock(mu_);
    for (;;) {
        cv_.wait(lock, [this] { return pending_ || quit_; });
        if (quit_)
            return;
        /* buf_ is ours until pending_ is cleared: offer() does not touch it meanwhile */
        lock.unlock();
        if (lcm_publish(lcm_, channel_.c_str(), buf_.data(), (unsigned)buf_.size()) == 0)
            published_++;
        else
            fprintf(stderr, "vision: cannot publish a FRAME for viewers on %s\n", channel_.c_str());
        lock.lock();
        pending_ = false;
    }
}

} // namespace xbv
