/* Timeline over an indexed log (log_player.hpp). */
#include "log_player.hpp"

#include <algorithm>
#include <cmath>

namespace viewer {

LogPlayer::LogPlayer(const LogIndex &log, World &world, double window_s)
    : log_(log), world_(world), window_us_((int64_t)(window_s * 1e6)), frame_ch_(log.channel_id("FRAME")),
      objects_ch_(log.channel_id("OBJECTS"))
{
    time_ = log.start_utime();
}

void LogPlayer::apply(size_t i)
{
    if (!log_.read(i, &buf_)) {
        read_failures_++;
        return;
    }
    world_.apply(log_.channel_name(i), buf_.data(), buf_.size(), log_.event(i).utime);
}

void LogPlayer::seek(int64_t t)
{
    t = std::clamp(t, start(), end());
    world_.clear();
    size_t stop = log_.upper_bound(t), from = log_.lower_bound(t - window_us_);
    std::vector<size_t> before;
    for (int c = 0; c < (int)log_.channels().size(); c++) {
        size_t j = log_.last_before(c, c == frame_ch_ ? stop : from);
        if (j != LogIndex::npos)
            before.push_back(j);
    }
    std::sort(before.begin(), before.end());
    for (size_t j : before)
        if (j < from || (int)log_.event(j).channel == frame_ch_)
            apply(j);
    for (size_t i = from; i < stop; i++)
        if ((int)log_.event(i).channel != frame_ch_)
            apply(i);
    next_ = stop;
    time_ = t;
}

void LogPlayer::advance_to(int64_t t)
{
    t = std::min(t, end());
    if (t < time_) {
        seek(t);
        return;
    }
    if (t - time_ > 2 * window_us_) { /* a jump: cheaper as a seek than replaying everything */
        seek(t);
        return;
    }
    size_t stop = log_.upper_bound(t), last_frame = LogIndex::npos;
    for (size_t i = next_; i < stop; i++) {
        if ((int)log_.event(i).channel == frame_ch_)
            last_frame = i;
        else
            apply(i);
    }
    if (last_frame != LogIndex::npos)
        apply(last_frame);
    next_ = stop;
    time_ = t;
}

void LogPlayer::step(int dir)
{
    if (objects_ch_ < 0) {
        advance_to(time_ + (dir > 0 ? 20000 : -20000));
        return;
    }
    if (dir > 0) {
        size_t j = log_.first_from(objects_ch_, next_);
        if (j != LogIndex::npos)
            advance_to(log_.event(j).utime);
    } else {
        /* The OBJECTS event before the one now shown. */
        size_t cur = log_.last_before(objects_ch_, next_);
        size_t j = cur == LogIndex::npos ? cur : log_.last_before(objects_ch_, cur);
        if (j != LogIndex::npos)
            seek(log_.event(j).utime);
    }
}

void LogPlayer::tick(double wall_dt)
{
    if (!playing || !(wall_dt > 0) || !std::isfinite(speed))
        return;
    advance_to(time_ + (int64_t)(wall_dt * speed * 1e6));
    if (at_end())
        playing = false;
}

} // namespace viewer
