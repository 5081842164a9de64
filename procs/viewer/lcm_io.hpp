/* The viewer's LCM side, in a thread of its own so that drawing never holds
 * up reception and reception never waits for drawing.
 * Contract: the thread copies every message of the viewer's channels into a
 * bounded queue; camera frames go to a slot that holds only the newest one
 * (an untaken frame is replaced and counted as dropped; LCM's own queue for
 * FRAME holds 2).  The GUI takes what is pending whenever it is ready to
 * draw; if it falls more than kMaxQueue messages behind, the oldest are
 * dropped and counted.  Publishing from the GUI goes through an outbox the
 * thread sends from.  The thread also publishes the viewer's PROC_STATUS
 * once a second (rate = frames drawn per second, loop time = drawing time)
 * and ends on SIGINT/SIGTERM (the window polls the same flag, xb_proc_stopping). */
#ifndef VIEWER_LCM_IO_HPP
#define VIEWER_LCM_IO_HPP
#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "xb_proc.h"

namespace viewer {

class LcmIo {
  public:
    static constexpr size_t kMaxQueue = 20000;
    /* Everything the viewer draws; FRAME separately (newest only). */
    static constexpr const char *kChannels =
        "OBJECTS|DETECTIONS|SIM_TRUTH|PATHS|SEGMENTS|REFEREE|PROC_STATUS|STATUS|FORMATION_.*|ACTION_STATE_.*|"
        "REGIE_STATE_.*|COMMANDS_.*";

    struct Msg {
        std::string channel;
        std::vector<uint8_t> data;
        int64_t rx = 0;
    };

    LcmIo() = default;
    LcmIo(const LcmIo &) = delete;
    LcmIo &operator=(const LcmIo &) = delete;
    ~LcmIo();

    /* 0, or -1 with the reason in *err. */
    int start(const std::string &url, std::string *err);
    void stop();

    /* GUI thread: appends everything pending to *out (the newest frame last). */
    void take(std::vector<Msg> *out);
    void publish(const std::string &channel, std::vector<uint8_t> bytes);
    /* GUI thread: the counters of the world model and one drawing time, for PROC_STATUS. */
    void report(int64_t bad_input, int64_t seq_gaps, const std::string &last_error);
    void drawn(double seconds);

    int64_t received() const { return received_; }
    int64_t frames_dropped() const { return frames_dropped_; }
    int64_t dropped() const { return dropped_; }

  private:
    static void on_message(const lcm_recv_buf_t *rbuf, const char *channel, void *ctx);
    void run();
    void flush_outbox();

    xb_proc_t proc_{};
    bool proc_ok_ = false;
    std::thread thread_;
    std::atomic<bool> quit_{false};
    int wake_fd_ = -1;
    std::mutex mu_;
    std::deque<Msg> queue_;
    Msg frame_;
    bool frame_pending_ = false;
    std::deque<Msg> outbox_;
    std::atomic<int64_t> received_{0}, frames_dropped_{0}, dropped_{0};
    /* reported by the GUI, under mu_ */
    int64_t bad_input_ = 0, seq_gaps_ = 0, draws_ = 0;
    double draw_sum_ = 0, draw_max_ = 0;
    std::string last_error_;
};

} // namespace viewer
#endif
