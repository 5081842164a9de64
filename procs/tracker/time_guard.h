/* Time sanity for a series of message times (frame capture times, the
 * capture-to-host clock offset): a value more than max_jump away from the
 * last accepted one is not adopted until the next value confirms it (lies
 * within max_jump of it).  One DETECTIONS message stamped a day (or 10 s)
 * ahead is then dropped and counted instead of becoming "the newest frame"
 * that every real frame is older than; a real jump (a camera or simulator
 * restarted, a clock stepped) costs one frame.  Any accepted value in
 * between clears the candidate, so two cameras whose clocks disagree never
 * confirm each other.  Pure, no clock: the same in live use and in replay. */
#ifndef TRACKER_TIME_GUARD_H
#define TRACKER_TIME_GUARD_H
#include <cstdint>

namespace xbt {

struct TimeGuard {
    bool have = false, have_candidate = false;
    int64_t last = 0, candidate = 0;
};

enum class TimeVerdict { ACCEPT, HOLD, JUMP };

/* ACCEPT: within max_jump of the last accepted value (or the first one);
 * HOLD: too far, kept as the candidate and not to be used; JUMP: confirms
 * the candidate, the series has really moved (the caller restarts whatever
 * depends on the old times). */
TimeVerdict time_guard_check(TimeGuard *g, int64_t t, int64_t max_jump);

} // namespace xbt
#endif
