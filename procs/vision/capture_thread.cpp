/* The thread, pacing and signalling of capture_thread.hpp. */
#include "capture_thread.hpp"

#include <sys/eventfd.h>
#include <unistd.h>

#include <chrono>
#include <cmath>

namespace xbv {

int64_t capture_mono_us()
{
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

xb_frame_t frame_message(const CapturedFrame &c, int camera_id, int64_t now_utime)
{
    const cv::Mat &m = c.bgr;
    xb_frame_t f{};
    f.utime = now_utime - (capture_mono_us() - c.mono_us);
    f.camera_id = (int16_t)camera_id;
    f.width = m.cols;
    f.height = m.rows;
    f.stride = (int32_t)m.step;
    f.pixel_format = XB_FRAME_T_PIXEL_BGR8;
    f.size = (int32_t)(m.step * m.rows);
    f.data = m.data;
    return f;
}

bool CaptureThread::start(const CaptureOptions &o, std::string &err)
{
    opt_ = o;
    if (o.queue)
        ring_ = std::make_unique<CaptureQueue>(o.queue);
    else
        ring_ = std::make_unique<CaptureRing>();
    if (!src_.open(o.kind, o.source, err) || (o.preload > 0 && !src_.preload(o.preload, err)))
        return false;
    efd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    if (efd_ < 0) {
        err = "eventfd failed";
        return false;
    }
    thread_ = std::thread(&CaptureThread::run, this);
    return true;
}

void CaptureThread::stop()
{
    quit_.store(true);
    if (thread_.joinable())
        thread_.join();
    if (efd_ >= 0)
        close(efd_);
    efd_ = -1;
}

const CapturedFrame *CaptureThread::take(std::string &err)
{
    uint64_t n;
    (void)!read(efd_, &n, sizeof n);
    {
        std::lock_guard<std::mutex> lock(err_mu_);
        err.swap(pending_err_);
        pending_err_.clear();
    }
    return ring_->take();
}

void CaptureThread::run()
{
    double fps = opt_.fps > 0 ? opt_.fps : (src_.live() ? 0 : (src_.rate() > 0 ? src_.rate() : 50.0));
    int64_t period = fps > 0 ? (int64_t)std::llround(1e6 / fps) : 0, next = capture_mono_us(), index = 0;
    while (!quit_.load()) {
        CapturedFrame &f = ring_->back();
        std::string err;
        if (!src_.read(f.bgr, err)) {
            if (!err.empty()) {
                std::lock_guard<std::mutex> lock(err_mu_);
                pending_err_ = err;
            } else if (opt_.loop && src_.rewind()) {
                continue;
            } else {
                break; /* end of the file or directory */
            }
            if (!src_.live() && !err.empty())
                continue; /* skip an undecodable image */
        } else {
            f.mono_us = capture_mono_us();
            f.index = index++;
            if (f.index == 0)
                next = f.mono_us; /* the schedule starts at the first frame, not at a slow open */
            ring_->commit();
        }
        uint64_t one = 1;
        if (write(efd_, &one, sizeof one) < 0)
            break;
        if (period) {
            next += period;
            int64_t wait = next - capture_mono_us();
            if (wait > 0)
                std::this_thread::sleep_for(std::chrono::microseconds(wait));
            else
                next = capture_mono_us();
        }
    }
    done_.store(true);
    uint64_t one = 1;
    (void)!write(efd_, &one, sizeof one);
}

} // namespace xbv
