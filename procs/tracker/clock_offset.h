/* Offset between the cameras' capture clock (frame_utime) and this host's
 * clock (DETECTIONS utime, COMMANDS utime).  A simulator's clock or a
 * camera's clock can run tens of ms to seconds apart from the PC's; taken
 * as latency, the offset would make the tracker predict that far along the
 * commands.  The smallest (utime - frame_utime) of the recent frames is
 * offset plus the shortest latency: up to latency_bound it is taken as
 * latency (the clocks agree), beyond it as offset (latency then unknown,
 * its jitter above the shortest still predicted over). */
#ifndef CLOCK_OFFSET_H
#define CLOCK_OFFSET_H
#include <cstdint>

namespace xbt {

enum { kClockWindow = 50 }; // one second at 50 Hz: follows a drifting clock

struct ClockOffset {
    int64_t delay[kClockWindow] = {};
    int n = 0, next = 0;
};

void clock_offset_add(ClockOffset *c, int64_t utime, int64_t frame_utime);
/* The offset in us (host = capture + offset), 0 before the first frame. */
int64_t clock_offset_us(const ClockOffset &c, double latency_bound);

} // namespace xbt
#endif
