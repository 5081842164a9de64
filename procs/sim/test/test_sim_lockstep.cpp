/* The simulator's lockstep controller (procs/sim/lockstep.h): the start by
 * names or by a number of members, or at the start timeout; each frame's wait
 * for the members that answer frames (observers never waited for); the
 * timeout that names the laggards MISSING, the grace for the others, and a
 * member that comes back.  Wall times are passed in (µs). */
#include <string>
#include <vector>

#include "lockstep.h"
#include "sim_test_util.h"

using namespace sim;

namespace {

constexpr int64_t S = 1000000;

xb_lockstep_t msg(const char *source, int pid, int kind, int64_t frame = 0, const char *answers = "")
{
    xb_lockstep_t m{};
    m.source = const_cast<char *>(source);
    m.pid = pid;
    m.kind = (int8_t)kind;
    m.frame_utime = frame;
    m.answers = const_cast<char *>(answers);
    m.publishes = const_cast<char *>("");
    return m;
}

void join(Lockstep &l, const char *source, int pid, const char *answers)
{
    l.take(msg(source, pid, XB_LOCKSTEP_T_KIND_JOIN, 0, answers));
}

void answer(Lockstep &l, const char *source, int pid, int64_t frame)
{
    l.take(msg(source, pid, XB_LOCKSTEP_T_KIND_ANSWER, frame));
}

}  // namespace

START_TEST(starts_when_the_named_members_joined)
{
    LockstepOptions o;
    ck_assert(parse_lockstep_who("tracker,control-yellow-0", &o));
    Lockstep l(o);
    std::string report;
    ck_assert(!l.ready(0, &report));
    join(l, "tracker", 1, "DETECTIONS");
    join(l, "xb-monitor", 2, "");
    ck_assert(!l.ready(S, &report));
    join(l, "control-yellow-0", 3, "OBJECTS");
    ck_assert(l.ready(2 * S, &report));
    ck_assert_str_eq(report.c_str(), "3 joined: tracker, xb-monitor (observer), control-yellow-0");
}
END_TEST

START_TEST(starts_by_count_or_at_the_start_timeout)
{
    LockstepOptions o;
    ck_assert(parse_lockstep_who("2", &o));
    o.start_timeout = 5;
    Lockstep l(o);
    std::string report;
    join(l, "vision", 1, "FRAME");
    ck_assert(!l.ready(0, &report));
    ck_assert(!l.ready(4 * S, &report));
    ck_assert(l.ready(5 * S, &report)); /* only one came: the run starts, and says so */
    ck_assert(report.find("expected 2, starting without the rest") != std::string::npos);
    ck_assert(!parse_lockstep_who("", &o));
    ck_assert(!parse_lockstep_who("-1", &o));
    ck_assert(parse_lockstep_who("join", &o) && o.count == 0 && o.names.empty());
}
END_TEST

START_TEST(frame_waits_for_every_answering_member)
{
    LockstepOptions o;
    Lockstep l(o);
    join(l, "vision", 1, "FRAME");
    join(l, "tracker", 2, "DETECTIONS");
    join(l, "xb-monitor", 3, "");
    std::vector<std::string> missing;
    l.frame_published(1000, 0);
    ck_assert(l.waiting());
    ck_assert(l.poll(10, &missing) == Lockstep::Step::WAIT);
    answer(l, "vision", 1, 1000);
    ck_assert(l.poll(20, &missing) == Lockstep::Step::WAIT);
    answer(l, "tracker", 2, 1000); /* the observer never answers: not waited for */
    ck_assert(l.poll(30, &missing) == Lockstep::Step::DONE);
    ck_assert(!l.waiting());
    ck_assert_int_eq(l.timeouts(), 0);
}
END_TEST

START_TEST(timeout_names_the_missing_and_grants_a_grace)
{
    LockstepOptions o;
    o.timeout = 2;
    Lockstep l(o);
    join(l, "tracker", 2, "DETECTIONS");
    join(l, "control-yellow-0", 3, "OBJECTS");
    join(l, "radio", 4, "COMMANDS_.*");
    std::vector<std::string> missing;
    l.frame_published(1000, 0);
    answer(l, "tracker", 2, 1000);
    ck_assert(l.poll(2 * S - 1, &missing) == Lockstep::Step::WAIT);
    ck_assert_int_eq(l.wait_us(2 * S - 1), 1);
    ck_assert(l.poll(2 * S, &missing) == Lockstep::Step::MISSING);
    ck_assert_uint_eq(missing.size(), 2);
    ck_assert_str_eq(missing[0].c_str(), "control-yellow-0/3");
    ck_assert_str_eq(missing[1].c_str(), "radio/4");
    ck_assert_int_eq(l.timeouts(), 1);
    /* grace (a quarter timeout): radio comes back with its answer, control does not */
    answer(l, "radio", 4, 1000);
    ck_assert(l.poll(2 * S + 1000, &missing) == Lockstep::Step::WAIT);
    ck_assert(l.poll(2 * S + S / 2, &missing) == Lockstep::Step::DONE);
    /* the next frame: control is not waited for until it answers again */
    l.frame_published(1020, 3 * S);
    answer(l, "tracker", 2, 1020);
    answer(l, "radio", 4, 1020);
    ck_assert(l.poll(3 * S + 10, &missing) == Lockstep::Step::DONE);
    answer(l, "control-yellow-0", 3, 1020);
    l.frame_published(1040, 4 * S);
    answer(l, "tracker", 2, 1040);
    answer(l, "radio", 4, 1040);
    ck_assert(l.poll(4 * S + 10, &missing) == Lockstep::Step::WAIT);
    answer(l, "control-yellow-0", 3, 1040);
    ck_assert(l.poll(4 * S + 20, &missing) == Lockstep::Step::DONE);
}
END_TEST

START_TEST(grace_ends_early_when_all_come_back)
{
    LockstepOptions o;
    Lockstep l(o);
    join(l, "radio", 4, "COMMANDS_.*");
    std::vector<std::string> missing;
    l.frame_published(1000, 0);
    ck_assert(l.poll(2 * S, &missing) == Lockstep::Step::MISSING);
    answer(l, "radio", 4, 1000);
    ck_assert(l.poll(2 * S + 10, &missing) == Lockstep::Step::DONE);
}
END_TEST

START_TEST(a_restarted_member_does_not_owe_the_frame_in_hand)
{
    LockstepOptions o;
    Lockstep l(o);
    join(l, "tracker", 2, "DETECTIONS");
    std::vector<std::string> missing;
    l.frame_published(1000, 0);
    l.take(msg("tracker", 2, XB_LOCKSTEP_T_KIND_LEAVE));
    join(l, "tracker", 9, "DETECTIONS"); /* the new one never saw frame 1000 */
    ck_assert(l.poll(10, &missing) == Lockstep::Step::DONE);
    l.frame_published(1020, 20);
    ck_assert(l.poll(30, &missing) == Lockstep::Step::WAIT);
    answer(l, "tracker", 9, 1020);
    ck_assert(l.poll(40, &missing) == Lockstep::Step::DONE);
}
END_TEST

int main(void)
{
    return run_tests("sim_lockstep", starts_when_the_named_members_joined, starts_by_count_or_at_the_start_timeout,
                     frame_waits_for_every_answering_member, timeout_names_the_missing_and_grants_a_grace,
                     grace_ends_early_when_all_come_back, a_restarted_member_does_not_owe_the_frame_in_hand);
}
