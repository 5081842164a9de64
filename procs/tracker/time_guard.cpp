/* Time sanity of a message time series (time_guard.h). */
#include "time_guard.h"

namespace xbt {

static bool near(int64_t a, int64_t b, int64_t d) { return a - b <= d && b - a <= d; }

TimeVerdict time_guard_check(TimeGuard *g, int64_t t, int64_t max_jump)
{
    if (!g->have || near(t, g->last, max_jump)) {
        if (!g->have || t > g->last)
            g->last = t;
        g->have = true;
        g->have_candidate = false;
        return TimeVerdict::ACCEPT;
    }
    if (g->have_candidate && near(t, g->candidate, max_jump)) {
        g->last = t;
        g->have_candidate = false;
        return TimeVerdict::JUMP;
    }
    g->candidate = t;
    g->have_candidate = true;
    return TimeVerdict::HOLD;
}

} // namespace xbt
