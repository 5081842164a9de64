/* Time sanity of a message time series (time_guard.h). */
#include "time_guard.h"

namespace xbt {

/* Where a series last at (t0, c0) should be at clock c. */
static int64_t expected(int64_t t0, int64_t c0, int64_t c, bool follows_clock)
{
    return follows_clock && c0 > 0 && c > 0 ? t0 + (c - c0) : t0;
}

static bool near(int64_t a, int64_t b, int64_t d) { return a - b <= d && b - a <= d; }

TimeVerdict time_guard_check(TimeGuard *g, int64_t t, int64_t clock, int64_t max_jump, bool follows_clock)
{
    if (!g->have || near(t, expected(g->last, g->last_clock, clock, follows_clock), max_jump)) {
        if (!g->have || t >= g->last) { /* the newest; a lagging camera's older frame is no new reference */
            g->last = t;
            g->last_clock = clock;
        }
        g->have = true;
        g->have_candidate = false;
        return TimeVerdict::ACCEPT;
    }
    if (g->have_candidate &&
        near(t, expected(g->candidate, g->candidate_clock, clock, follows_clock), max_jump)) {
        g->last = t;
        g->last_clock = clock;
        g->have_candidate = false;
        return TimeVerdict::JUMP;
    }
    g->candidate = t;
    g->candidate_clock = clock;
    g->have_candidate = true;
    return TimeVerdict::HOLD;
}

} // namespace xbt
