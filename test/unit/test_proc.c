/* The harness's clock, timers, lockstep messages and input record
 * (lib/xb_proc.h), in-process over memq://, and the lockstep member table
 * (lib/xb_lockstep.h). */
#include <check.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "xb_check.h"
#include "xb_clock_t.h"
#include "xb_inputs_t.h"
#include "xb_lockstep.h"
#include "xb_lockstep_t.h"
#include "xb_msg_types.h"
#include "xb_proc.h"

static void set_env(const char *clock, const char *lockstep)
{
    if (clock)
        setenv("XB_CLOCK", clock, 1);
    else
        unsetenv("XB_CLOCK");
    if (lockstep)
        setenv("XB_LOCKSTEP", lockstep, 1);
    else
        unsetenv("XB_LOCKSTEP");
}

typedef struct {
    int calls;
    int64_t when[64];
} ticks_t;

static void on_tick(void *ctx, int64_t now)
{
    ticks_t *t = ctx;
    if (t->calls < 64)
        t->when[t->calls] = now;
    t->calls++;
}

static void publish_clock(xb_proc_t *p, int64_t utime, int64_t seq, double speed, bool lockstep)
{
    xb_clock_t c = {.utime = utime, .seq = seq, .speed = speed, .lockstep = lockstep, .paused = false};
    xb_proc_publish(p, "CLOCK", XB_MSG(clock_t), &c);
}

/* Handles everything queued (memq delivers on lcm_handle). */
static void drain(xb_proc_t *p, int rounds)
{
    for (int i = 0; i < rounds; i++)
        xb_proc_poll(p, 0);
}

START_TEST(wall_clock_is_the_wall)
{
    set_env(NULL, NULL);
    xb_proc_t p;
    ck_assert_int_eq(xb_proc_init(&p, "test-proc", "memq://"), 0);
    int64_t a = xb_now_utime(), n = xb_proc_now(&p), b = xb_now_utime();
    ck_assert(a <= n && n <= b);
    ck_assert(xb_proc_clock_running(&p));
    ticks_t t = {0};
    ck_assert_int_ge(xb_proc_add_timer(&p, 0.005, on_tick, &t), 0);
    int64_t end = xb_now_utime() + 60000;
    while (xb_now_utime() < end)
        xb_proc_poll(&p, 10000);
    /* 60 ms of 5 ms ticks: never more, and (however loaded) some */
    ck_assert_int_le(t.calls, 12);
    ck_assert_int_ge(t.calls, 1);
    xb_proc_destroy(&p);
}
END_TEST

START_TEST(sim_clock_drives_timers_in_lockstep)
{
    set_env("sim", NULL);
    xb_proc_t p;
    ck_assert_int_eq(xb_proc_init(&p, "test-proc", "memq://"), 0);
    ticks_t t = {0};
    ck_assert_int_ge(xb_proc_add_timer(&p, 0.020, on_tick, &t), 0);
    /* before the first CLOCK: no time, nothing runs, however long we wait */
    drain(&p, 3);
    usleep(30000);
    drain(&p, 3);
    ck_assert(!xb_proc_clock_running(&p));
    ck_assert_int_eq(xb_proc_now(&p), 0);
    ck_assert_int_eq(t.calls, 0);
    const int64_t t0 = 1767225600000000LL;
    /* frames every 20 ms; between them the time stands still */
    for (int k = 0; k <= 10; k++) {
        publish_clock(&p, t0 + k * 20000, k, 0, true);
        drain(&p, 2);
        ck_assert_int_eq(xb_proc_now(&p), t0 + k * 20000);
    }
    usleep(30000);
    drain(&p, 2);
    ck_assert_int_eq(xb_proc_now(&p), t0 + 200000);
    /* rephased at the first CLOCK: ticks at +20, +40, ... +200 ms */
    ck_assert_int_eq(t.calls, 10);
    for (int k = 0; k < 10; k++)
        ck_assert_int_eq(t.when[k], t0 + (k + 1) * 20000);
    /* a 100 ms step: the timer fires once and keeps its period after it */
    publish_clock(&p, t0 + 300000, 11, 0, true);
    drain(&p, 2);
    ck_assert_int_eq(t.calls, 11);
    publish_clock(&p, t0 + 320000, 12, 0, true);
    drain(&p, 2);
    ck_assert_int_eq(t.calls, 12);
    xb_proc_destroy(&p);
}
END_TEST

START_TEST(sim_clock_runs_on_at_real_time_but_not_far)
{
    set_env("sim", NULL);
    xb_proc_t p;
    ck_assert_int_eq(xb_proc_init(&p, "test-proc", "memq://"), 0);
    const int64_t t0 = 1000000000000LL;
    publish_clock(&p, t0, 0, 1.0, false);
    drain(&p, 2);
    int64_t a = xb_proc_now(&p);
    ck_assert(a >= t0 && a < t0 + 25000);
    usleep(60000);
    /* the simulator went quiet: its time runs on 25 ms at most */
    ck_assert_int_eq(xb_proc_now(&p), t0 + 25000);
    /* a CLOCK behind what we showed: time never goes back */
    publish_clock(&p, t0 + 10000, 1, 1.0, false);
    drain(&p, 2);
    ck_assert_int_ge(xb_proc_now(&p), t0 + 25000);
    /* garbage clocks are counted and ignored */
    int64_t before = xb_proc_now(&p);
    publish_clock(&p, -5, 2, 1.0, false);
    publish_clock(&p, t0 + 40000, 3, 0.0 / 0.0, false);
    drain(&p, 3);
    ck_assert_int_eq(p.bad_input, 2);
    ck_assert_int_ge(xb_proc_now(&p), before);
    ck_assert(xb_proc_now(&p) < t0 + 40000);
    /* a new simulator (seq from 0, time far back): the time starts again */
    publish_clock(&p, t0 - 5000000, 0, 1.0, false);
    drain(&p, 2);
    ck_assert(xb_proc_now(&p) < t0 - 4900000);
    ck_assert_int_eq(p.clock.restarts, 1);
    xb_proc_destroy(&p);
}
END_TEST

typedef struct {
    int n;
    xb_lockstep_t m[16];
    char source[16][64], answers[16][64], publishes[16][128];
} ls_log_t;

static void on_lockstep(void *ctx, const char *channel, const void *msg, int64_t recv_utime)
{
    (void)channel, (void)recv_utime;
    ls_log_t *l = ctx;
    const xb_lockstep_t *m = msg;
    if (l->n == 16)
        return;
    l->m[l->n] = *m;
    snprintf(l->source[l->n], 64, "%s", m->source);
    snprintf(l->answers[l->n], 64, "%s", m->answers);
    snprintf(l->publishes[l->n], 128, "%s", m->publishes);
    l->n++;
}

/* A timer's output, marked as a LOCKSTEP message of source "timer". */
static void on_timer_mark(void *ctx, int64_t now)
{
    xb_lockstep_t m = {.utime = now, .source = "timer", .kind = 99, .answers = "", .publishes = ""};
    xb_proc_publish(ctx, "LOCKSTEP", XB_MSG(lockstep_t), &m);
}

/* XB_MAX_SKEW (docs/robustness.md): seconds, 0 = off; anything else is an
 * error of xb_proc_init (the process exits 1), never a silent default. */
START_TEST(max_skew_from_the_environment)
{
    set_env("sim", NULL);
    xb_proc_t p;
    ck_assert_int_eq(xb_proc_init(&p, "test-proc", "memq://"), 0);
    ck_assert_int_eq(p.max_skew_us, 2000000); /* the sim clock's default */
    xb_proc_destroy(&p);
    setenv("XB_MAX_SKEW", "0.5", 1);
    ck_assert_int_eq(xb_proc_init(&p, "test-proc", "memq://"), 0);
    ck_assert_int_eq(p.max_skew_us, 500000);
    xb_proc_destroy(&p);
    const char *bad[] = {"two", "2s", "-1", "1e12"};
    for (int i = 0; i < 4; i++) {
        setenv("XB_MAX_SKEW", bad[i], 1);
        ck_assert_int_eq(xb_proc_init(&p, "test-proc", "memq://"), -1);
        ck_assert_ptr_null(p.lcm);
    }
    unsetenv("XB_MAX_SKEW");
}
END_TEST

START_TEST(lockstep_join_answer_leave)
{
    set_env("sim", "1");
    xb_proc_t p;
    ck_assert_int_eq(xb_proc_init(&p, "agent", "memq://"), 0);
    ck_assert(xb_proc_lockstep(&p));
    static ls_log_t l;
    memset(&l, 0, sizeof l);
    ck_assert_int_eq(xb_proc_subscribe(&p, "LOCKSTEP", XB_MSG(lockstep_t), on_lockstep, &l), 0);
    xb_proc_lockstep_join(&p, "OBJECTS", "COMMANDS_YELLOW");
    drain(&p, 3); /* JOIN as the loop starts */
    ck_assert_int_eq(l.n, 1);
    ck_assert_int_eq(l.m[0].kind, XB_LOCKSTEP_T_KIND_JOIN);
    ck_assert_str_eq(l.source[0], "agent");
    ck_assert_int_eq(l.m[0].pid, getpid());
    ck_assert_str_eq(l.answers[0], "OBJECTS");
    ck_assert_str_eq(l.publishes[0], "COMMANDS_YELLOW");
    ck_assert_int_ge(xb_proc_add_timer(&p, 0.020, on_timer_mark, &p), 0);
    publish_clock(&p, 5000000, 0, 0, true);
    drain(&p, 3); /* and again at the first CLOCK, then its TICK */
    ck_assert_int_eq(l.n, 3);
    ck_assert_int_eq(l.m[1].kind, XB_LOCKSTEP_T_KIND_JOIN);
    ck_assert_int_eq(l.m[2].kind, XB_LOCKSTEP_T_KIND_TICK);
    ck_assert_int_eq(l.m[2].frame_utime, 5000000);
    xb_proc_answered(&p, 4980000);
    drain(&p, 2);
    ck_assert_int_eq(l.n, 4);
    ck_assert_int_eq(l.m[3].kind, XB_LOCKSTEP_T_KIND_ANSWER);
    ck_assert_int_eq(l.m[3].frame_utime, 4980000);
    ck_assert_int_eq(l.m[3].utime, 5000000);
    ck_assert_int_eq(l.m[3].seq, 3);
    /* the next frame's CLOCK: the timer due by it publishes first, then the TICK */
    publish_clock(&p, 5020000, 1, 0, true);
    drain(&p, 4);
    ck_assert_int_eq(l.n, 6);
    ck_assert_str_eq(l.source[4], "timer");
    ck_assert_int_eq(l.m[5].kind, XB_LOCKSTEP_T_KIND_TICK);
    ck_assert_int_eq(l.m[5].frame_utime, 5020000);
    /* LEAVE goes out as the process ends (it is the last message) */
    xb_proc_destroy(&p);
}
END_TEST

START_TEST(lockstep_off_sends_nothing)
{
    set_env(NULL, NULL);
    xb_proc_t p;
    ck_assert_int_eq(xb_proc_init(&p, "agent", "memq://"), 0);
    static ls_log_t l;
    memset(&l, 0, sizeof l);
    ck_assert_int_eq(xb_proc_subscribe(&p, "LOCKSTEP", XB_MSG(lockstep_t), on_lockstep, &l), 0);
    xb_proc_lockstep_join(&p, "OBJECTS", "COMMANDS_YELLOW");
    drain(&p, 2);
    xb_proc_answered(&p, 1);
    drain(&p, 2);
    ck_assert_int_eq(l.n, 0);
    xb_proc_destroy(&p);
}
END_TEST

typedef struct {
    int n;
    char channel[8][48];
    int64_t hash[8];
} inputs_log_t;

static void on_inputs(void *ctx, const char *channel, const void *msg, int64_t recv_utime)
{
    (void)channel, (void)recv_utime;
    inputs_log_t *l = ctx;
    const xb_inputs_t *m = msg;
    for (int i = 0; i < m->num_inputs && l->n < 8; i++, l->n++) {
        snprintf(l->channel[l->n], 48, "%s", m->channel[i]);
        l->hash[l->n] = m->hash[i];
    }
}

static void ignore(void *ctx, const char *channel, const void *data, int len, int64_t recv_utime)
{
    (void)channel, (void)data, (void)len, (void)recv_utime;
    (*(int *)ctx)++;
}

START_TEST(inputs_are_recorded_in_order_with_their_hash)
{
    set_env(NULL, NULL);
    xb_proc_t p;
    ck_assert_int_eq(xb_proc_init(&p, "tracker", "memq://"), 0);
    static inputs_log_t l;
    memset(&l, 0, sizeof l);
    int got = 0;
    ck_assert_int_eq(xb_proc_subscribe_raw(&p, "CLOCK", XB_MSG(clock_t), ignore, &got), 0);
    ck_assert_int_eq(xb_proc_record_inputs(&p), 0);
    ck_assert_int_eq(xb_proc_subscribe(&p, "INPUTS", XB_MSG(inputs_t), on_inputs, &l), 0);
    uint8_t buf[3][256];
    int len[3];
    for (int k = 0; k < 3; k++) {
        xb_clock_t c = {.utime = 100 + k, .seq = k};
        len[k] = xb_clock_t_encode(buf[k], 0, sizeof buf[k], &c);
        lcm_publish(p.lcm, "CLOCK", buf[k], (unsigned)len[k]);
    }
    /* a malformed one is not consumed, so not recorded */
    lcm_publish(p.lcm, "CLOCK", "garbage!", 8);
    drain(&p, 6);
    ck_assert_int_eq(got, 3);
    xb_proc_inputs_flush(&p);
    xb_proc_inputs_flush(&p); /* nothing new: nothing sent */
    drain(&p, 3);
    ck_assert_int_eq(l.n, 3);
    for (int k = 0; k < 3; k++) {
        ck_assert_str_eq(l.channel[k], "CLOCK");
        ck_assert(l.hash[k] == xb_input_hash(buf[k], len[k]));
    }
    ck_assert(l.hash[0] != l.hash[1]);
    /* FNV-1a 64 reference values */
    ck_assert(xb_input_hash("", 0) == (int64_t)0xcbf29ce484222325ull);
    ck_assert(xb_input_hash("a", 1) == (int64_t)0xaf63dc4c8601ec8cull);
    xb_proc_destroy(&p);
}
END_TEST

static xb_lockstep_t ls_msg(const char *source, int pid, int kind, int64_t frame, const char *answers,
                            const char *publishes)
{
    xb_lockstep_t m = {.source = (char *)source, .pid = pid, .kind = (int8_t)kind, .frame_utime = frame,
                       .answers = (char *)answers, .publishes = (char *)publishes};
    return m;
}

START_TEST(member_table)
{
    xb_ls_set_t s;
    xb_ls_init(&s);
    xb_lockstep_t m[] = {ls_msg("vision", 10, XB_LOCKSTEP_T_KIND_JOIN, 0, "FRAME", "DETECTIONS,SEGMENTS"),
                         ls_msg("tracker", 11, XB_LOCKSTEP_T_KIND_JOIN, 0, "DETECTIONS", "OBJECTS,PATHS"),
                         ls_msg("control-yellow-0", 12, XB_LOCKSTEP_T_KIND_JOIN, 0, "OBJECTS", "COMMANDS_YELLOW"),
                         ls_msg("radio", 13, XB_LOCKSTEP_T_KIND_JOIN, 0, "COMMANDS_.*", "PACKETS"),
                         ls_msg("xb-monitor", 14, XB_LOCKSTEP_T_KIND_JOIN, 0, "", "")};
    for (int i = 0; i < 5; i++)
        ck_assert_ptr_nonnull(xb_ls_take(&s, &m[i], 0, 0));
    ck_assert_int_eq(xb_ls_present(&s), 5);
    char list[256];
    ck_assert_int_eq(xb_ls_owing(&s, 1000, NULL, list, sizeof list), 4);
    ck_assert_str_eq(list, "vision/10,tracker/11,control-yellow-0/12,radio/13");
    ck_assert_int_eq(xb_ls_owing(&s, 1000, "COMMANDS_", list, sizeof list), 1);
    ck_assert_str_eq(list, "control-yellow-0/12");
    xb_lockstep_t a = ls_msg("control-yellow-0", 12, XB_LOCKSTEP_T_KIND_ANSWER, 1000, "", "");
    xb_ls_take(&s, &a, 0, 0);
    ck_assert_int_eq(xb_ls_owing(&s, 1000, "COMMANDS_", NULL, 0), 0);
    ck_assert_int_eq(xb_ls_owing(&s, 1020, "COMMANDS_", NULL, 0), 1);
    /* an older answer does not undo a newer one */
    a.frame_utime = 980;
    xb_ls_take(&s, &a, 0, 0);
    ck_assert_int_eq(xb_ls_owing(&s, 1000, "COMMANDS_", NULL, 0), 0);
    /* MISSING: gone until it answers again */
    char *names[] = {"control-yellow-0/12", "radio/13"};
    xb_lockstep_t miss = ls_msg("sim", 1, XB_LOCKSTEP_T_KIND_MISSING, 1020, "", "");
    miss.num_members = 2;
    miss.members = names;
    ck_assert_ptr_null(xb_ls_take(&s, &miss, 0, 0));
    ck_assert_int_eq(xb_ls_owing(&s, 1020, NULL, list, sizeof list), 2);
    ck_assert_str_eq(list, "vision/10,tracker/11");
    a = ls_msg("radio", 13, XB_LOCKSTEP_T_KIND_ANSWER, 1020, "", "");
    xb_ls_take(&s, &a, 0, 0);
    ck_assert_int_eq(xb_ls_owing(&s, 1040, NULL, list, sizeof list), 3);
    ck_assert_str_eq(list, "vision/10,tracker/11,radio/13");
    /* names: the restarted control (new pid) joins under the same name */
    ck_assert(!xb_ls_has_names(&s, "vision,control-yellow-0", list, sizeof list));
    ck_assert_str_eq(list, "control-yellow-0");
    xb_lockstep_t j = ls_msg("control-yellow-0", 99, XB_LOCKSTEP_T_KIND_JOIN, 0, "OBJECTS", "COMMANDS_YELLOW");
    xb_ls_take(&s, &j, 0, 0);
    ck_assert(xb_ls_has_names(&s, "vision,control-yellow-0", list, sizeof list));
    /* LEAVE */
    xb_lockstep_t leave = ls_msg("vision", 10, XB_LOCKSTEP_T_KIND_LEAVE, 0, "", "");
    xb_ls_take(&s, &leave, 0, 0);
    ck_assert_int_eq(xb_ls_owing(&s, 1040, NULL, list, sizeof list), 3);
    ck_assert_str_eq(list, "tracker/11,radio/13,control-yellow-0/99");
    /* an answer from a stranger: it joined before we listened */
    xb_lockstep_t x = ls_msg("late", 50, XB_LOCKSTEP_T_KIND_ANSWER, 1040, "", "");
    ck_assert_ptr_nonnull(xb_ls_take(&s, &x, 0, 0));
    ck_assert_int_eq(xb_ls_owing(&s, 1060, NULL, NULL, 0), 4);
    /* a member arriving while frame 1060 is in hand never saw it: not owed */
    xb_lockstep_t newcomer = ls_msg("tracker", 77, XB_LOCKSTEP_T_KIND_JOIN, 0, "DETECTIONS", "OBJECTS");
    xb_ls_take(&s, &newcomer, 1060, 0);
    ck_assert_int_eq(xb_ls_owing(&s, 1060, NULL, NULL, 0), 4);
    ck_assert_int_eq(xb_ls_owing(&s, 1080, NULL, NULL, 0), 5);
    /* but a present member's repeated JOIN does not excuse it */
    xb_ls_take(&s, &newcomer, 1080, 0);
    ck_assert_int_eq(xb_ls_owing(&s, 1080, NULL, NULL, 0), 5);
}
END_TEST

START_TEST(member_table_full_reuses_departed)
{
    xb_ls_set_t s;
    xb_ls_init(&s);
    char name[32];
    for (int i = 0; i < XB_LS_MAX_MEMBERS; i++) {
        snprintf(name, sizeof name, "p%d", i);
        xb_lockstep_t j = ls_msg(name, i, XB_LOCKSTEP_T_KIND_JOIN, 0, "OBJECTS", "");
        ck_assert_ptr_nonnull(xb_ls_take(&s, &j, 0, 0));
    }
    xb_lockstep_t extra = ls_msg("extra", 1000, XB_LOCKSTEP_T_KIND_JOIN, 0, "OBJECTS", "");
    ck_assert_ptr_null(xb_ls_take(&s, &extra, 0, 0));
    ck_assert_int_eq(s.full, 1);
    xb_lockstep_t leave = ls_msg("p3", 3, XB_LOCKSTEP_T_KIND_LEAVE, 0, "", "");
    xb_ls_take(&s, &leave, 0, 0);
    ck_assert_ptr_nonnull(xb_ls_take(&s, &extra, 0, 0));
    ck_assert_int_eq(xb_ls_present(&s), XB_LS_MAX_MEMBERS);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("proc");
    TCase *tc = tcase_create("proc");
    tcase_add_test(tc, wall_clock_is_the_wall);
    tcase_add_test(tc, sim_clock_drives_timers_in_lockstep);
    tcase_add_test(tc, sim_clock_runs_on_at_real_time_but_not_far);
    tcase_add_test(tc, max_skew_from_the_environment);
    tcase_add_test(tc, lockstep_join_answer_leave);
    tcase_add_test(tc, lockstep_off_sends_nothing);
    tcase_add_test(tc, inputs_are_recorded_in_order_with_their_hash);
    tcase_add_test(tc, member_table);
    tcase_add_test(tc, member_table_full_reuses_departed);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
