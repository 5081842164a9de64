/* Time sanity for a series of message times (frame capture times, the
 * capture-to-host clock offset).  A value is taken when it lies within
 * max_jump of where the series should be by now: the last accepted value
 * advanced by the process's clock since then (or not advanced, for a series
 * that stays put like a clock offset, or when the clock is unknown: 0).  A
 * value elsewhere is held, and adopted only when the next one confirms it
 * the same way — a camera or simulator restarted, a clock stepped.  So one
 * DETECTIONS message stamped a day (or 10 s) ahead is dropped and counted
 * instead of becoming "the newest frame" that every real frame is older
 * than, a real jump costs one frame, and a camera paused for minutes is
 * taken at once.  Any accepted value in between clears the candidate: two
 * cameras whose clocks disagree never confirm each other.  Pure: the clock
 * is passed in (the set's clock live, the log's in replay). */
#ifndef TRACKER_TIME_GUARD_H
#define TRACKER_TIME_GUARD_H
#include <cstdint>

namespace xbt {

struct TimeGuard {
    bool have = false, have_candidate = false;
    int64_t last = 0, last_clock = 0, candidate = 0, candidate_clock = 0;
};

enum class TimeVerdict { ACCEPT, HOLD, JUMP };

/* ACCEPT: where the series should be (or the first value); HOLD: too far,
 * kept as the candidate and not to be used; JUMP: confirms the candidate,
 * the series has really moved (the caller restarts whatever depends on the
 * old times).  follows_clock: the series advances with the clock. */
TimeVerdict time_guard_check(TimeGuard *g, int64_t t, int64_t clock, int64_t max_jump, bool follows_clock);

} // namespace xbt
#endif
