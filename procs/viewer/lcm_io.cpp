/* The LCM thread (lcm_io.hpp). */
#include "lcm_io.hpp"

#include <cstring>
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

namespace viewer {

LcmIo::~LcmIo() { stop(); }

int LcmIo::start(const std::string &url, std::string *err)
{
    if (xb_proc_init(&proc_, "viewer", url.empty() ? nullptr : url.c_str()) != 0) {
        *err = "cannot open LCM" + (url.empty() ? std::string() : " at " + url);
        return -1;
    }
    proc_ok_ = true;
    wake_fd_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    if (wake_fd_ < 0) {
        *err = std::string("eventfd: ") + strerror(errno);
        return -1;
    }
    // LCM's own queue of 30 dropped a burst unseen while the GUI thread was
    // busy (probes on a loaded machine: 17 of 3537 never counted).
    lcm_subscription_t *all = lcm_subscribe(proc_.lcm, kChannels, &LcmIo::on_message, this);
    lcm_subscription_set_queue_capacity(all, XB_QUEUE_DEFAULT);
    lcm_subscription_t *f = lcm_subscribe(proc_.lcm, "FRAME", &LcmIo::on_message, this);
    lcm_subscription_set_queue_capacity(f, 2);
    thread_ = std::thread(&LcmIo::run, this);
    return 0;
}

void LcmIo::stop()
{
    if (thread_.joinable()) {
        quit_ = true;
        uint64_t one = 1;
        if (write(wake_fd_, &one, sizeof one) < 0) { /* the poll times out within 100 ms anyway */
        }
        thread_.join();
    }
    if (wake_fd_ >= 0)
        close(wake_fd_);
    wake_fd_ = -1;
    if (proc_ok_)
        xb_proc_destroy(&proc_);
    proc_ok_ = false;
}

void LcmIo::on_message(const lcm_recv_buf_t *rbuf, const char *channel, void *ctx)
{
    auto *io = static_cast<LcmIo *>(ctx);
    io->received_++;
    io->proc_.messages_in++;
    Msg m{channel, std::vector<uint8_t>((const uint8_t *)rbuf->data, (const uint8_t *)rbuf->data + rbuf->data_size),
          rbuf->recv_utime};
    std::lock_guard<std::mutex> g(io->mu_);
    if (m.channel == "FRAME") {
        if (io->frame_pending_)
            io->frames_dropped_++;
        io->frame_ = std::move(m);
        io->frame_pending_ = true;
        return;
    }
    if (io->queue_.size() >= kMaxQueue) {
        io->queue_.pop_front();
        io->dropped_++;
    }
    io->queue_.push_back(std::move(m));
}

void LcmIo::take(std::vector<Msg> *out)
{
    std::lock_guard<std::mutex> g(mu_);
    for (auto &m : queue_)
        out->push_back(std::move(m));
    queue_.clear();
    if (frame_pending_) {
        out->push_back(std::move(frame_));
        frame_pending_ = false;
    }
}

void LcmIo::publish(const std::string &channel, std::vector<uint8_t> bytes)
{
    {
        std::lock_guard<std::mutex> g(mu_);
        outbox_.push_back(Msg{channel, std::move(bytes), 0});
    }
    uint64_t one = 1;
    if (wake_fd_ >= 0 && write(wake_fd_, &one, sizeof one) < 0) { /* sent at the next wake-up */
    }
}

void LcmIo::report(int64_t bad_input, int64_t seq_gaps, const std::string &last_error)
{
    std::lock_guard<std::mutex> g(mu_);
    bad_input_ = bad_input;
    seq_gaps_ = seq_gaps;
    last_error_ = last_error;
}

void LcmIo::drawn(double s)
{
    std::lock_guard<std::mutex> g(mu_);
    draws_++;
    draw_sum_ += s;
    draw_max_ = std::max(draw_max_, s);
}

void LcmIo::flush_outbox()
{
    std::deque<Msg> out;
    {
        std::lock_guard<std::mutex> g(mu_);
        out.swap(outbox_);
    }
    for (const auto &m : out)
        if (lcm_publish(proc_.lcm, m.channel.c_str(), m.data.data(), (unsigned)m.data.size()) == 0)
            proc_.messages_out++;
}

void LcmIo::run()
{
    int lfd = lcm_get_fileno(proc_.lcm);
    int64_t status_due = xb_now_utime() + 1000000;
    while (!quit_) {
        if (xb_proc_stopping())
            break;
        struct pollfd fds[2] = {{lfd, POLLIN, 0}, {wake_fd_, POLLIN, 0}};
        int rc = poll(fds, 2, 100);
        if (rc > 0 && (fds[0].revents & POLLIN))
            lcm_handle(proc_.lcm);
        if (rc > 0 && (fds[1].revents & POLLIN)) {
            uint64_t n;
            if (read(wake_fd_, &n, sizeof n) < 0) { /* nothing to drain */
            }
        }
        flush_outbox();
        int64_t now = xb_now_utime();
        if (now >= status_due) {
            {
                std::lock_guard<std::mutex> g(mu_);
                proc_.bad_input = bad_input_; /* drops are not bad input: the exit line reports them */
                proc_.seq_gaps = seq_gaps_;
                snprintf(proc_.last_error, sizeof proc_.last_error, "%s", last_error_.c_str());
                /* The viewer's loop is its drawing: rate = frames drawn, loop time = drawing time. */
                proc_.window_in = draws_;
                proc_.busy_sum = draw_sum_;
                proc_.busy_max = draw_max_;
                draws_ = 0;
                draw_sum_ = draw_max_ = 0;
            }
            xb_proc_publish_status(&proc_, now);
            status_due = now + 1000000;
        }
    }
    flush_outbox();
}

} // namespace viewer
