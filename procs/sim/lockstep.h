/* The simulator's side of lockstep (docs/DEVELOPING.md "Lockstep"): who is
 * in the set (LOCKSTEP JOIN/LEAVE/TICK/ANSWER), when the run may start (the
 * expected names, or a number of members, have joined — or the start timeout
 * passed), and the two waits of every frame: for each member's TICK of the
 * CLOCK sent before it (everything before that instant handled, its timers
 * run), then for each one's ANSWER of the frame.  A member that misses the
 * timeout is declared MISSING (gone until it answers or joins again); the
 * others get a grace of a quarter timeout, then the run goes on.
 * Pure: messages and wall times (µs, monotonic) in, decisions out. */
#ifndef SIM_LOCKSTEP_H
#define SIM_LOCKSTEP_H
#include <cstdint>
#include <string>
#include <vector>

extern "C" {
#include "xb_lockstep.h"
}

namespace sim {

struct LockstepOptions {
    std::string names;          // comma separated process names to wait for at the start
    int count = 0;              // or this many members (observers included)
    double timeout = 2.0;       // wall seconds a frame may take before MISSING
    double start_timeout = 30;  // wall seconds to wait for the expected members
};

// "join" (start at once), a number N, or NAME,NAME...; false if empty.
bool parse_lockstep_who(const std::string &arg, LockstepOptions *o);

class Lockstep {
public:
    explicit Lockstep(const LockstepOptions &o) : opt_(o) { xb_ls_init(&set_); }

    void take(const xb_lockstep_t &m)
    {
        bool busy = state_ != State::IDLE;
        xb_ls_take(&set_, &m, busy && phase_ == Phase::FRAME ? frame_ : 0, busy ? tick_ : 0);
    }
    // True once the run may start; *report says who joined (and who not).
    bool ready(int64_t wall_us, std::string *report);
    // CLOCK with time utime went out at wall_us, a frame is to follow.
    void clock_published(int64_t utime, int64_t wall_us);
    // The frame with capture time frame_utime was published at wall_us.
    void frame_published(int64_t frame_utime, int64_t wall_us);

    enum class Step { WAIT, MISSING, DONE };
    // DONE once every TICK (or ANSWER) is in (or its grace has passed);
    // MISSING once, at the timeout, with the members given up on in *missing.
    Step poll(int64_t wall_us, std::vector<std::string> *missing);
    // Wall µs until the next deadline of the wait in hand (-1: none).
    int64_t wait_us(int64_t wall_us) const;
    bool waiting() const { return state_ != State::IDLE; }
    bool ticking() const { return state_ != State::IDLE && phase_ == Phase::TICK; }
    int64_t frame() const { return phase_ == Phase::TICK ? tick_ : frame_; }
    int64_t timeouts() const { return timeouts_; }
    const xb_ls_set_t &members() const { return set_; }

private:
    enum class State { IDLE, WAIT, GRACE };
    enum class Phase { TICK, FRAME };
    int owing(char *list, size_t len) const
    {
        return phase_ == Phase::TICK ? xb_ls_owing_tick(&set_, tick_, list, len)
                                     : xb_ls_owing(&set_, frame_, nullptr, list, len);
    }
    void begin(Phase p, int64_t wall_us);
    LockstepOptions opt_;
    xb_ls_set_t set_;
    State state_ = State::IDLE;
    Phase phase_ = Phase::FRAME;
    int64_t frame_ = 0, tick_ = 0, deadline_ = 0, start_wall_ = -1, timeouts_ = 0;
    std::vector<std::string> missing_;
};

}  // namespace sim
#endif
