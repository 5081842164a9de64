/* The simulator's side of lockstep (docs/DEVELOPING.md "Lockstep"): who is
 * in the set (LOCKSTEP JOIN/LEAVE/ANSWER), when the run may start (the
 * expected names, or a number of members, have joined — or the start timeout
 * passed), and whether the frame just published has been answered by every
 * member that answers frames.  A member that misses the per-frame timeout is
 * declared MISSING (gone until it answers or joins again); the others get a
 * grace of a quarter timeout to finish the frame, then the run goes on.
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

    void take(const xb_lockstep_t &m) { xb_ls_take(&set_, &m, state_ == State::IDLE ? 0 : frame_); }
    // True once the run may start; *report says who joined (and who not).
    bool ready(int64_t wall_us, std::string *report);
    // The frame with capture time frame_utime was published at wall_us.
    void frame_published(int64_t frame_utime, int64_t wall_us);

    enum class Step { WAIT, MISSING, DONE };
    // DONE once the frame is answered (or its grace has passed); MISSING
    // once, at the timeout, with the members given up on in *missing.
    Step poll(int64_t wall_us, std::vector<std::string> *missing);
    // Wall µs until the next deadline of the frame in hand (-1: none).
    int64_t wait_us(int64_t wall_us) const;
    bool waiting() const { return state_ != State::IDLE; }
    int64_t frame() const { return frame_; }
    int64_t timeouts() const { return timeouts_; }
    const xb_ls_set_t &members() const { return set_; }

private:
    enum class State { IDLE, WAIT, GRACE };
    LockstepOptions opt_;
    xb_ls_set_t set_;
    State state_ = State::IDLE;
    int64_t frame_ = 0, deadline_ = 0, start_wall_ = -1, timeouts_ = 0;
    std::vector<std::string> missing_;
};

}  // namespace sim
#endif
