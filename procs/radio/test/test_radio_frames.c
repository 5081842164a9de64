/* When a frame's commands are complete (radio_frames.c): real time with one
 * and two agents, the deadline, a forgotten agent; lockstep by the agents'
 * LOCKSTEP answers, MISSING and LEAVE. */
#include <check.h>
#include <string.h>

#include "radio_frames.h"
#include "radio_test_util.h"

#define T0 1000000000000LL
#define MS 1000LL
#define F(k) (T0 - 5 * MS + (k) * 20 * MS) /* capture times of frames k */

static radio_frames_t fr;

START_TEST(one_agent_frame_due_at_once)
{
    radio_frames_init(&fr, false, 0.004, 0.1);
    ck_assert_int_eq(radio_frames_due(&fr, T0), 0);
    radio_frames_command(&fr, "control-1", F(0), T0);
    ck_assert_int_eq(radio_frames_due(&fr, T0), F(0));
    ck_assert_int_eq(radio_frames_due(&fr, T0), 0); /* pushed once */
    /* commands that answer no frame wait for the keep-alive cycle */
    radio_frames_command(&fr, "teleop", 0, T0 + 5 * MS);
    ck_assert_int_eq(radio_frames_due(&fr, T0 + 5 * MS), 0);
    /* a late repeat of a pushed frame is no new frame */
    radio_frames_command(&fr, "control-1", F(0), T0 + 6 * MS);
    ck_assert_int_eq(radio_frames_due(&fr, T0 + 6 * MS), 0);
}
END_TEST

START_TEST(two_agents_wait_for_each_other_or_the_deadline)
{
    radio_frames_init(&fr, false, 0.004, 0.1);
    radio_frames_command(&fr, "a", F(0), T0);
    ck_assert_int_eq(radio_frames_due(&fr, T0), F(0)); /* only a known so far */
    radio_frames_command(&fr, "b", F(0), T0 + 1 * MS);
    /* frame 1: a answers, b is expected */
    radio_frames_command(&fr, "a", F(1), T0 + 20 * MS);
    ck_assert_int_eq(radio_frames_due(&fr, T0 + 20 * MS), 0);
    ck_assert_int_eq(radio_frames_deadline(&fr), T0 + 24 * MS);
    radio_frames_command(&fr, "b", F(1), T0 + 22 * MS);
    ck_assert_int_eq(radio_frames_due(&fr, T0 + 22 * MS), F(1));
    /* frame 2: b is late: pushed at the deadline, counted */
    radio_frames_command(&fr, "a", F(2), T0 + 40 * MS);
    ck_assert_int_eq(radio_frames_due(&fr, T0 + 43 * MS), 0);
    ck_assert_int_eq(radio_frames_due(&fr, T0 + 44 * MS), F(2));
    ck_assert_int_eq(fr.late, 1);
    /* b silent for more than forget (100 ms): no longer waited for */
    radio_frames_command(&fr, "a", F(9), T0 + 180 * MS);
    ck_assert_int_eq(radio_frames_due(&fr, T0 + 180 * MS), F(9));
    ck_assert_int_eq(fr.late, 1);
}
END_TEST

START_TEST(a_newer_frame_does_not_move_the_deadline)
{
    radio_frames_init(&fr, false, 0.004, 0.1);
    radio_frames_command(&fr, "a", F(0), T0);
    radio_frames_command(&fr, "b", F(0), T0);
    radio_frames_due(&fr, T0);
    radio_frames_command(&fr, "a", F(1), T0 + 20 * MS);
    radio_frames_command(&fr, "a", F(2), T0 + 23 * MS); /* b never answered frame 1 */
    ck_assert_int_eq(radio_frames_deadline(&fr), T0 + 24 * MS);
    ck_assert_int_eq(radio_frames_due(&fr, T0 + 24 * MS), F(2));
}
END_TEST

static xb_lockstep_t ls(const char *source, int pid, int kind, int64_t frame, const char *publishes)
{
    xb_lockstep_t m = {.source = (char *)source, .pid = pid, .kind = (int8_t)kind, .frame_utime = frame,
                       .answers = (char *)(kind == XB_LOCKSTEP_T_KIND_JOIN ? "OBJECTS" : ""),
                       .publishes = (char *)publishes};
    return m;
}

START_TEST(lockstep_waits_for_the_agents_answers)
{
    radio_frames_init(&fr, true, 0.004, 0.1);
    xb_lockstep_t j[] = {ls("tracker", 1, XB_LOCKSTEP_T_KIND_JOIN, 0, "OBJECTS,PATHS"),
                         ls("control-yellow-0", 2, XB_LOCKSTEP_T_KIND_JOIN, 0, "COMMANDS_YELLOW"),
                         ls("actions-BLUE", 3, XB_LOCKSTEP_T_KIND_JOIN, 0, "COMMANDS_BLUE,ACTION_STATE_BLUE")};
    for (int i = 0; i < 3; i++)
        radio_frames_lockstep(&fr, &j[i]);
    /* the tracker's answer tells the frame; the agents still owe it */
    xb_lockstep_t a = ls("tracker", 1, XB_LOCKSTEP_T_KIND_ANSWER, F(0), "");
    radio_frames_lockstep(&fr, &a);
    radio_frames_command(&fr, "control-1", F(0), T0);
    ck_assert_int_eq(radio_frames_due(&fr, T0), 0);
    ck_assert_int_eq(radio_frames_deadline(&fr), 0); /* no deadline: time stands still */
    a = ls("control-yellow-0", 2, XB_LOCKSTEP_T_KIND_ANSWER, F(0), "");
    radio_frames_lockstep(&fr, &a);
    ck_assert_int_eq(radio_frames_due(&fr, T0 + 50 * MS), 0);
    a = ls("actions-BLUE", 3, XB_LOCKSTEP_T_KIND_ANSWER, F(0), "");
    radio_frames_lockstep(&fr, &a);
    ck_assert_int_eq(radio_frames_due(&fr, T0), F(0));
    /* frame 1: the blue agent is declared MISSING by the simulator */
    a = ls("tracker", 1, XB_LOCKSTEP_T_KIND_ANSWER, F(1), "");
    radio_frames_lockstep(&fr, &a);
    a = ls("control-yellow-0", 2, XB_LOCKSTEP_T_KIND_ANSWER, F(1), "");
    radio_frames_lockstep(&fr, &a);
    ck_assert_int_eq(radio_frames_due(&fr, T0), 0);
    char *names[] = {"actions-BLUE/3", "radio/4"};
    xb_lockstep_t miss = ls("sim", 9, XB_LOCKSTEP_T_KIND_MISSING, F(1), "");
    miss.num_members = 2;
    miss.members = names;
    radio_frames_lockstep(&fr, &miss);
    ck_assert_int_eq(radio_frames_due(&fr, T0), F(1));
    /* frame 2: the yellow agent leaves; no agent left, the tracker's answer is enough */
    xb_lockstep_t leave = ls("control-yellow-0", 2, XB_LOCKSTEP_T_KIND_LEAVE, 0, "");
    radio_frames_lockstep(&fr, &leave);
    a = ls("tracker", 1, XB_LOCKSTEP_T_KIND_ANSWER, F(2), "");
    radio_frames_lockstep(&fr, &a);
    ck_assert_int_eq(radio_frames_due(&fr, T0), F(2));
}
END_TEST

int main(void)
{
    const TTest *tests[] = {
        one_agent_frame_due_at_once,
        two_agents_wait_for_each_other_or_the_deadline,
        a_newer_frame_does_not_move_the_deadline,
        lockstep_waits_for_the_agents_answers,
        NULL,
    };
    return rt_run_tests("radio_frames", NULL, NULL, tests);
}
