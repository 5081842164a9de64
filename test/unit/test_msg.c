/* Checked decoding (lib/xb_msg.h) and the harness's checked subscriptions:
 * every type's minimal encoding passes and round-trips, truncations, negative
 * and huge counts and lengths, trailing bytes and foreign fingerprints are
 * rejected with a reason, an accepted mutation always decodes to the same
 * bytes, and a subscriber sees only well-formed messages. */
#include <check.h>
#include <stdlib.h>
#include <string.h>

#include "xb_check.h"
#include "xb_msg_types.h"
#include "xb_objects_t.h"
#include "xb_proc.h"
#include "xb_robot_cmd_t.h"

typedef struct {
    uint8_t b[1 << 16];
    int n;
} enc_t;

static void put_be(enc_t *e, uint64_t v, int bytes)
{
    for (int i = bytes - 1; i >= 0; i--)
        e->b[e->n++] = (uint8_t)(v >> (8 * i));
}

/* The smallest encoding of t from its schema: zeros, empty arrays, "" strings. */
static void minimal(enc_t *e, const xb_msg_type_t *t)
{
    static const int size[] = {[XB_F_I8] = 1, [XB_F_BYTE] = 1, [XB_F_BOOL] = 1, [XB_F_I16] = 2,
                               [XB_F_I32] = 4, [XB_F_I64] = 8, [XB_F_F32] = 4, [XB_F_F64] = 8};
    for (int i = 0; i < t->num_fields; i++) {
        const xb_msg_field_t *f = &t->fields[i];
        int count = f->fixed_count; /* counted arrays are empty: their count fields are 0 */
        for (int k = 0; k < count; k++) {
            if (f->kind == XB_F_STRUCT)
                minimal(e, f->type);
            else if (f->kind == XB_F_STRING)
                put_be(e, 1, 4), e->b[e->n++] = 0;
            else
                put_be(e, 0, size[f->kind]);
        }
    }
}

static void minimal_message(enc_t *e, const xb_msg_type_t *t)
{
    e->n = 0;
    put_be(e, (uint64_t)t->hash(), 8);
    minimal(e, t);
}

START_TEST(every_type_minimal_roundtrip)
{
    int types = 0;
    for (const xb_msg_type_t *const *t = xb_msg_all_types; *t; t++, types++) {
        enc_t e;
        minimal_message(&e, *t);
        char why[256];
        ck_assert_msg(xb_msg_check(*t, e.b, e.n, why, sizeof why) == 0, "%s: %s", (*t)->name, why);
        ck_assert_int_eq(e.n, 8 + (*t)->min_size);
        void *m = calloc(1, (*t)->c_size);
        ck_assert_int_eq(xb_msg_decode(*t, e.b, e.n, m, why, sizeof why), 0);
        uint8_t again[1 << 16];
        ck_assert_int_eq((*t)->c_encoded_size(m), e.n);
        ck_assert_int_eq((*t)->c_encode(again, 0, e.n, m), e.n);
        ck_assert_mem_eq(again, e.b, (size_t)e.n);
        xb_msg_free(*t, m);
        free(m);
        ck_assert_ptr_eq(xb_msg_type_of(e.b, e.n), *t);
        ck_assert_ptr_eq(xb_msg_type_by_name((*t)->name), *t);
    }
    ck_assert_int_ge(types, 35);
}
END_TEST

/* A robot_cmd_t with two commands, a track element and a signature. */
static int sample_cmd(uint8_t *buf, int cap, int num_commands)
{
    xb_robot_command_t cmds[40];
    memset(cmds, 0, sizeof cmds);
    xb_track_element_t track = {.kind = 1, .length = 1.0, .speed = 2.0};
    for (int i = 0; i < num_commands; i++) {
        cmds[i].id = (int8_t)i;
        cmds[i].level = 4;
        cmds[i].vx = 0.5 * i;
    }
    cmds[0].num_track = 1;
    cmds[0].track = &track;
    uint8_t auth[32];
    memset(auth, 0xab, sizeof auth);
    xb_robot_cmd_t m = {.utime = 1700000000000000, .seq = 7, .team = 1, .source = "actions-BLUE",
                        .frame_utime = 1699999999990000, .num_commands = num_commands, .commands = cmds,
                        .auth_len = 32, .auth = auth};
    int n = xb_robot_cmd_t_encoded_size(&m);
    ck_assert_int_le(n, cap);
    ck_assert_int_eq(xb_robot_cmd_t_encode(buf, 0, cap, &m), n);
    return n;
}

START_TEST(truncation_at_every_length)
{
    uint8_t buf[4096];
    int n = sample_cmd(buf, sizeof buf, 2);
    char why[256];
    ck_assert_int_eq(xb_msg_check(XB_MSG(robot_cmd_t), buf, n, why, sizeof why), 0);
    for (int len = 0; len < n; len++)
        ck_assert_msg(xb_msg_check(XB_MSG(robot_cmd_t), buf, len, why, sizeof why) < 0, "length %d accepted", len);
    ck_assert_int_lt(xb_msg_check(XB_MSG(robot_cmd_t), buf, n + 1, why, sizeof why), 0);
    ck_assert_ptr_nonnull(strstr(why, "after the end"));
}
END_TEST

static void put_i32(uint8_t *at, int32_t v)
{
    uint32_t u = (uint32_t)v;
    at[0] = (uint8_t)(u >> 24), at[1] = (uint8_t)(u >> 16), at[2] = (uint8_t)(u >> 8), at[3] = (uint8_t)u;
}

START_TEST(bad_counts_and_lengths)
{
    uint8_t buf[16384];
    int n = sample_cmd(buf, sizeof buf, 2);
    char why[256];
    const int source_at = 25, count_at = 25 + 4 + 13 + 8; /* "actions-BLUE" + NUL = 13 bytes */
    int32_t bad[] = {-1, -13, 0x7fffffff, (int32_t)0x80000000, 3};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        uint8_t m[4096];
        memcpy(m, buf, (size_t)n);
        put_i32(m + count_at, bad[i]);
        ck_assert_int_lt(xb_msg_check(XB_MSG(robot_cmd_t), m, n, why, sizeof why), 0);
        ck_assert_msg(strstr(why, "commands"), "count %d: %s", bad[i], why);
        memcpy(m, buf, (size_t)n);
        put_i32(m + source_at, bad[i]);
        ck_assert_int_lt(xb_msg_check(XB_MSG(robot_cmd_t), m, n, why, sizeof why), 0);
        ck_assert_msg(strstr(why, "source"), "length %d: %s", bad[i], why);
    }
    /* A string without its NUL. */
    uint8_t m[4096];
    memcpy(m, buf, (size_t)n);
    m[source_at + 4 + 12] = 'x';
    ck_assert_int_lt(xb_msg_check(XB_MSG(robot_cmd_t), m, n, why, sizeof why), 0);
    ck_assert_ptr_nonnull(strstr(why, "NUL"));
    /* Above the field's [max 32] even though the bytes are there. */
    n = sample_cmd(buf, sizeof buf, 33);
    ck_assert_int_lt(xb_msg_check(XB_MSG(robot_cmd_t), buf, n, why, sizeof why), 0);
    ck_assert_ptr_nonnull(strstr(why, "limit"));
    /* Another type's bytes. */
    n = sample_cmd(buf, sizeof buf, 2);
    ck_assert_int_lt(xb_msg_check(XB_MSG(objects_t), buf, n, why, sizeof why), 0);
    ck_assert_ptr_nonnull(strstr(why, "robot_cmd_t"));
}
END_TEST

/* Whatever the checker accepts, the generated decoder reproduces exactly. */
START_TEST(accepted_mutations_roundtrip)
{
    uint8_t buf[4096];
    int n = sample_cmd(buf, sizeof buf, 3);
    int accepted = 0, rejected = 0;
    for (int bit = 0; bit < n * 8; bit++) {
        uint8_t m[4096];
        memcpy(m, buf, (size_t)n);
        m[bit / 8] ^= (uint8_t)(1 << (bit % 8));
        xb_robot_cmd_t d;
        char why[256];
        if (xb_msg_decode(XB_MSG(robot_cmd_t), m, n, &d, why, sizeof why) < 0) {
            rejected++;
            continue;
        }
        accepted++;
        uint8_t again[4096];
        ck_assert_int_eq(xb_robot_cmd_t_encode(again, 0, sizeof again, &d), n);
        ck_assert_mem_eq(again, m, (size_t)n);
        xb_robot_cmd_t_decode_cleanup(&d);
    }
    /* value bits are accepted, structure bits (counts, lengths, NULs, fingerprint) are not */
    ck_assert_int_gt(accepted, n * 4);
    ck_assert_int_gt(rejected, 64 + 8);
}
END_TEST

typedef struct {
    int calls;
    int64_t last_seq;
    int num_robots;
} got_t;

static void on_objects(void *ctx, const char *channel, const void *msg, int64_t recv_utime)
{
    (void)channel, (void)recv_utime;
    got_t *g = ctx;
    const xb_objects_t *o = msg;
    g->calls++;
    g->last_seq = o->seq;
    g->num_robots = o->num_robots;
}

START_TEST(subscriber_sees_only_good_messages)
{
    xb_proc_t p;
    ck_assert_int_eq(xb_proc_init(&p, "test-msg", "memq://"), 0);
    got_t g = {0};
    ck_assert_int_eq(xb_proc_subscribe(&p, "OBJECTS", XB_MSG(objects_t), on_objects, &g), 0);
    xb_robot_state_t r[3];
    memset(r, 0, sizeof r);
    xb_objects_t o = {.utime = 1, .seq = 4, .num_robots = 3, .robots = r};
    uint8_t buf[4096];
    int n = xb_objects_t_encode(buf, 0, sizeof buf, &o);
    ck_assert_int_gt(n, 0);
    lcm_publish(p.lcm, "OBJECTS", buf, (unsigned)n);
    lcm_handle(p.lcm);
    ck_assert_int_eq(g.calls, 1);
    ck_assert_int_eq(g.num_robots, 3);
    /* count 2^31-1, then random bytes: counted, never handed over */
    uint8_t bad[4096];
    memcpy(bad, buf, (size_t)n);
    put_i32(bad + 8 + 8 * 4 + 8, 0x7fffffff);
    lcm_publish(p.lcm, "OBJECTS", bad, (unsigned)n);
    lcm_handle(p.lcm);
    for (int i = 0; i < n; i++)
        bad[i] = (uint8_t)(i * 37 + 11);
    lcm_publish(p.lcm, "OBJECTS", bad, (unsigned)n);
    lcm_handle(p.lcm);
    ck_assert_int_eq(g.calls, 1);
    ck_assert_int_eq(p.bad_input, 2);
    ck_assert_ptr_nonnull(strstr(p.last_error, "OBJECTS"));
    /* seq 4 -> 9 on the same channel: 4 missed */
    o.seq = 9;
    n = xb_objects_t_encode(buf, 0, sizeof buf, &o);
    lcm_publish(p.lcm, "OBJECTS", buf, (unsigned)n);
    lcm_handle(p.lcm);
    ck_assert_int_eq(g.calls, 2);
    ck_assert_int_eq(p.seq_gaps, 4);
    ck_assert_int_eq(p.messages_in, 2);
    xb_proc_destroy(&p);
}
END_TEST

/* Two senders on one channel keep their own sequences. */
static void count_cmd(void *ctx, const char *channel, const void *msg, int64_t recv_utime)
{
    (void)channel, (void)msg, (void)recv_utime;
    (*(int *)ctx)++;
}

START_TEST(seq_per_sender)
{
    xb_proc_t p;
    ck_assert_int_eq(xb_proc_init(&p, "test-msg", "memq://"), 0);
    int calls = 0;
    ck_assert_int_eq(xb_proc_subscribe(&p, "COMMANDS_.*", XB_MSG(robot_cmd_t), count_cmd, &calls), 0);
    for (int i = 0; i < 10; i++) {
        xb_robot_cmd_t m = {.seq = i / 2, .source = i % 2 ? "a" : "b"};
        xb_proc_publish(&p, "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), &m);
        lcm_handle(p.lcm);
    }
    ck_assert_int_eq(calls, 10);
    ck_assert_int_eq(p.seq_gaps, 0);
    ck_assert_int_eq(p.messages_out, 10);
    xb_proc_destroy(&p);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("msg");
    TCase *tc = tcase_create("msg");
    tcase_add_test(tc, every_type_minimal_roundtrip);
    tcase_add_test(tc, truncation_at_every_length);
    tcase_add_test(tc, bad_counts_and_lengths);
    tcase_add_test(tc, accepted_mutations_roundtrip);
    tcase_add_test(tc, subscriber_sees_only_good_messages);
    tcase_add_test(tc, seq_per_sender);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
