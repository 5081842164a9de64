/* Clock offset of the capture clock (clock_offset.h). */
#include "clock_offset.h"

#include <algorithm>
#include <cmath>

namespace xbt {

void clock_offset_add(ClockOffset *c, int64_t utime, int64_t frame_utime)
{
    c->delay[c->next] = utime - frame_utime;
    c->next = (c->next + 1) % kClockWindow;
    c->n = std::min(c->n + 1, (int)kClockWindow);
}

int64_t clock_offset_us(const ClockOffset &c, double latency_bound)
{
    if (c.n == 0)
        return 0;
    int64_t lo = *std::min_element(c.delay, c.delay + c.n);
    if (lo < 0)
        return lo; // the capture clock is ahead: no latency is negative
    /* Within the bound the clocks agree and the delay is latency, to be
     * predicted over; beyond it the latency cannot be told from the offset,
     * and the shortest delay is taken as none. */
    return lo > (int64_t)std::llround(latency_bound * 1e6) ? lo : 0;
}

} // namespace xbt
