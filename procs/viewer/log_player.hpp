/* Timeline over an indexed log: play, pause, speed, step, seek; it feeds the
 * events into a World exactly as live reception would.
 * Contract: after seek(t) the world shows the state at log time t: the newest
 * message of every channel before the replay window, then every event of the
 * window [t - window, t] in file order, camera frames excepted (only the last
 * one before t is decoded), so a seek costs the same anywhere in a log of any
 * length.  advance_to(t) applies the events after the current time up to t;
 * of several frames in one advance only the last is decoded.  Time is log
 * time (microseconds); tick() moves it by wall time x speed while playing.
 * Events that fail to read or decode are counted (World::bad_input,
 * read_failures()), never fatal. */
#ifndef VIEWER_LOG_PLAYER_HPP
#define VIEWER_LOG_PLAYER_HPP
#include <cstdint>
#include <vector>

#include "log_index.hpp"
#include "world.hpp"

namespace viewer {

class LogPlayer {
  public:
    LogPlayer(const LogIndex &log, World &world, double window_s = 3.0);

    void seek(int64_t t);
    void advance_to(int64_t t);
    /* Moves to the next (dir > 0) or previous OBJECTS event, or by 20 ms if the log has none. */
    void step(int dir);
    void tick(double wall_dt);

    int64_t time() const { return time_; }
    int64_t start() const { return log_.start_utime(); }
    int64_t end() const { return log_.end_utime(); }
    bool at_end() const { return next_ >= log_.size(); }
    bool playing = false;
    double speed = 1.0;
    int64_t read_failures() const { return read_failures_; }

  private:
    void apply(size_t i);
    const LogIndex &log_;
    World &world_;
    int64_t window_us_;
    int64_t time_ = 0;
    size_t next_ = 0; /* first event not applied */
    int frame_ch_, objects_ch_;
    int64_t read_failures_ = 0;
    std::vector<uint8_t> buf_;
};

} // namespace viewer
#endif
