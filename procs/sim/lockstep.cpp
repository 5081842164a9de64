#include "lockstep.h"

#include <cstdlib>

namespace sim {

bool parse_lockstep_who(const std::string &arg, LockstepOptions *o)
{
    if (arg.empty())
        return false;
    if (arg == "join") {
        o->names.clear();
        o->count = 0;
        return true;
    }
    char *end;
    long n = strtol(arg.c_str(), &end, 10);
    if (!*end) {
        if (n < 0 || n > XB_LS_MAX_MEMBERS)
            return false;
        o->count = (int)n;
        o->names.clear();
        return true;
    }
    o->names = arg;
    o->count = 0;
    return true;
}

static int64_t us(double s) { return (int64_t)(s * 1e6); }

static bool is_present(const xb_ls_set_t &set, const std::string &member)
{
    for (int i = 0; i < set.n; i++) {
        char name[96];
        xb_ls_member_name(&set.m[i], name, sizeof name);
        if (member == name)
            return set.m[i].present;
    }
    return false;
}

bool Lockstep::ready(int64_t wall_us, std::string *report)
{
    if (start_wall_ < 0)
        start_wall_ = wall_us;
    char missing[512] = "";
    bool all = opt_.names.empty() ? xb_ls_present(&set_) >= opt_.count
                                  : xb_ls_has_names(&set_, opt_.names.c_str(), missing, sizeof missing);
    bool late = wall_us - start_wall_ >= us(opt_.start_timeout);
    if (!all && !late)
        return false;
    std::string who;
    for (int i = 0; i < set_.n; i++)
        if (set_.m[i].present)
            who += (who.empty() ? "" : ", ") + std::string(set_.m[i].source) +
                   (set_.m[i].answers[0] ? "" : " (observer)");
    *report = std::to_string(xb_ls_present(&set_)) + " joined: " + (who.empty() ? "none" : who);
    if (!all)
        *report += opt_.names.empty() ? "; expected " + std::to_string(opt_.count) + ", starting without the rest"
                                      : std::string("; not joined: ") + missing + ", starting without them";
    return true;
}

void Lockstep::begin(Phase p, int64_t wall_us)
{
    phase_ = p;
    state_ = State::WAIT;
    deadline_ = wall_us + us(opt_.timeout);
}

void Lockstep::clock_published(int64_t utime, int64_t wall_us)
{
    tick_ = utime;
    begin(Phase::TICK, wall_us);
}

void Lockstep::frame_published(int64_t frame_utime, int64_t wall_us)
{
    frame_ = frame_utime;
    begin(Phase::FRAME, wall_us);
}

Lockstep::Step Lockstep::poll(int64_t wall_us, std::vector<std::string> *missing)
{
    if (state_ == State::IDLE)
        return Step::DONE;
    if (state_ == State::GRACE) {
        // Done early only when every member given up on is back with its answer.
        bool back = owing(nullptr, 0) == 0;
        for (const std::string &m : missing_)
            back = back && is_present(set_, m);
        if (!back && wall_us < deadline_)
            return Step::WAIT;
        state_ = State::IDLE;
        return Step::DONE;
    }
    if (owing(nullptr, 0) == 0) {
        state_ = State::IDLE;
        return Step::DONE;
    }
    if (wall_us < deadline_)
        return Step::WAIT;
    char list[2048];
    owing(list, sizeof list);
    missing_.clear();
    std::string all = list;
    for (size_t a = 0; a <= all.size();) {
        size_t b = all.find(',', a);
        if (b == std::string::npos)
            b = all.size();
        if (b > a)
            missing_.push_back(all.substr(a, b - a));
        a = b + 1;
    }
    for (const std::string &m : missing_)
        xb_ls_gone(&set_, m.c_str());
    *missing = missing_;
    timeouts_++;
    state_ = State::GRACE;
    deadline_ = wall_us + us(opt_.timeout / 4);
    return Step::MISSING;
}

int64_t Lockstep::wait_us(int64_t wall_us) const
{
    if (state_ == State::IDLE)
        return -1;
    return deadline_ > wall_us ? deadline_ - wall_us : 0;
}

}  // namespace sim
