/* Signed commands (lib/xb_auth.h): a key file is taken only as 32..64 hex
 * bytes not readable by others; a signed message verifies and any flipped
 * bit, another key, another channel, an old timestamp or a second delivery
 * fails; through the harness an agent's messages are signed by
 * configuration and a subscriber drops unsigned, forged and replayed ones
 * while a channel without a key stays open. */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "xb_auth.h"
#include "xb_check.h"
#include "xb_msg_types.h"
#include "xb_proc.h"
#include "xb_robot_cmd_t.h"

static char g_dir[64];

static void write_key(const char *name, const char *hex, mode_t mode)
{
    char path[128];
    snprintf(path, sizeof path, "%s/%s.key", g_dir, name);
    FILE *f = fopen(path, "w");
    fprintf(f, "# test key\n%s\n", hex);
    fclose(f);
    chmod(path, mode);
}

static const char *const kYellow = "00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff";
static const char *const kOther = "ffeeddccbbaa99887766554433221100ffeeddccbbaa99887766554433221100";

static void setup(void)
{
    snprintf(g_dir, sizeof g_dir, "/tmp/test_auth_%d", (int)getpid());
    mkdir(g_dir, 0700);
}

static void teardown(void)
{
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", g_dir);
    ck_assert_int_eq(system(cmd), 0);
}

START_TEST(key_files)
{
    xb_auth_t a;
    char err[256];
    ck_assert_int_eq(xb_auth_load_dir(&a, g_dir, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "no NAME.key"));
    write_key("YELLOW", "0011", 0600);
    ck_assert_int_eq(xb_auth_load_dir(&a, g_dir, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "YELLOW.key"));
    write_key("YELLOW", "zz112233445566778899aabbccddeeff00112233445566778899aabbccddeeff", 0600);
    ck_assert_int_eq(xb_auth_load_dir(&a, g_dir, err, sizeof err), -1);
    write_key("YELLOW", kYellow, 0644);
    ck_assert_int_eq(xb_auth_load_dir(&a, g_dir, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "readable by others"));
    write_key("YELLOW", kYellow, 0600);
    ck_assert_int_eq(xb_auth_load_dir(&a, g_dir, err, sizeof err), 0);
    ck_assert_int_eq(a.num_keys, 1);
    ck_assert_int_eq(a.keys[0].key_len, 32);
    ck_assert_ptr_nonnull(xb_auth_key_for(&a, "COMMANDS_YELLOW"));
    ck_assert_ptr_nonnull(xb_auth_key_for(&a, "ACTIONS_YELLOW"));
    ck_assert_ptr_nonnull(xb_auth_key_for(&a, "COMMANDS_YELLOW_B")); /* a group channel of the team */
    ck_assert_ptr_null(xb_auth_key_for(&a, "COMMANDS_BLUE"));
    ck_assert_ptr_null(xb_auth_key_for(&a, "OBJECTS"));
    ck_assert_ptr_null(xb_auth_key_for(NULL, "COMMANDS_YELLOW"));
}
END_TEST

static xb_robot_command_t g_cmd[2];

static xb_robot_cmd_t sample(int64_t utime, int64_t seq)
{
    memset(g_cmd, 0, sizeof g_cmd);
    g_cmd[0].level = XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY;
    g_cmd[0].vx = 0.5;
    g_cmd[1].id = 3;
    return (xb_robot_cmd_t){.utime = utime, .seq = seq, .team = 0, .source = "agent", .num_commands = 2,
                            .commands = g_cmd};
}

START_TEST(sign_and_verify)
{
    xb_auth_t a;
    char err[256], why[256];
    write_key("YELLOW", kYellow, 0600);
    write_key("BLUE", kOther, 0600);
    ck_assert_int_eq(xb_auth_load_dir(&a, g_dir, err, sizeof err), 0);
    const xb_auth_key_t *y = xb_auth_key_for(&a, "COMMANDS_YELLOW"), *b = xb_auth_key_for(&a, "COMMANDS_BLUE");
    const int64_t now = 1700000000000000;
    xb_robot_cmd_t m = sample(now, 1);
    uint8_t mac[XB_AUTH_MAC_LEN];
    ck_assert_int_eq(xb_auth_sign(y, "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), &m, mac), 0);
    ck_assert_int_eq(m.auth_len, 32);
    /* encoded and decoded again, as a receiver sees it */
    uint8_t buf[1024], bad[1024];
    int n = xb_robot_cmd_t_encode(buf, 0, sizeof buf, &m);
    xb_robot_cmd_t d;
    ck_assert_int_eq(xb_msg_decode(XB_MSG(robot_cmd_t), buf, n, &d, why, sizeof why), 0);
    ck_assert_msg(xb_auth_verify(&a, y, "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), &d, now, why, sizeof why) == 0,
                  "%s", why);
    /* the same message again: a replay */
    ck_assert_int_eq(xb_auth_verify(&a, y, "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), &d, now, why, sizeof why), -1);
    ck_assert_ptr_nonnull(strstr(why, "replay"));
    /* another team's key, another channel */
    ck_assert_int_eq(xb_auth_verify(&a, b, "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), &d, now, why, sizeof why), -1);
    ck_assert_ptr_nonnull(strstr(why, "wrong signature"));
    ck_assert_int_eq(xb_auth_verify(&a, y, "COMMANDS_YELLOW_B", XB_MSG(robot_cmd_t), &d, now, why, sizeof why), -1);
    xb_robot_cmd_t_decode_cleanup(&d);
    /* every flipped bit of the signed part (fingerprint to auth_len) fails: the decoded
     * message is either refused by the schema or by the signature */
    int decoded = 0;
    for (int bit = 64; bit < (n - 32) * 8; bit++) {
        memcpy(bad, buf, (size_t)n);
        bad[bit / 8] ^= (uint8_t)(1 << (bit % 8));
        if (xb_msg_decode(XB_MSG(robot_cmd_t), bad, n, &d, why, sizeof why) < 0)
            continue;
        decoded++;
        ck_assert_msg(xb_auth_verify(&a, y, "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), &d, now, why, sizeof why) == -1,
                      "bit %d accepted", bit);
        xb_robot_cmd_t_decode_cleanup(&d);
    }
    ck_assert_int_gt(decoded, 100);
    /* outside the window */
    xb_robot_cmd_t old = sample(now - 3000000, 2);
    ck_assert_int_eq(xb_auth_sign(y, "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), &old, mac), 0);
    ck_assert_int_eq(xb_auth_verify(&a, y, "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), &old, now, why, sizeof why), -1);
    ck_assert_ptr_nonnull(strstr(why, "from the clock"));
    /* unsigned */
    xb_robot_cmd_t plain = sample(now + 1000, 3);
    ck_assert_int_eq(xb_auth_verify(&a, y, "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), &plain, now, why, sizeof why), -1);
    ck_assert_ptr_nonnull(strstr(why, "not signed"));
    /* newer seq from the same source passes */
    xb_robot_cmd_t next = sample(now + 20000, 2);
    ck_assert_int_eq(xb_auth_sign(y, "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), &next, mac), 0);
    ck_assert_int_eq(xb_auth_verify(&a, y, "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), &next, now, why, sizeof why), 0);
}
END_TEST

static void count(void *ctx, const char *channel, const void *msg, int64_t recv_utime)
{
    (void)channel, (void)msg, (void)recv_utime;
    (*(int *)ctx)++;
}

START_TEST(harness_signs_and_checks)
{
    write_key("YELLOW", kYellow, 0600);
    setenv("XB_AUTH_KEYS", g_dir, 1);
    xb_proc_t p;
    ck_assert_int_eq(xb_proc_init(&p, "test-auth", "memq://"), 0);
    unsetenv("XB_AUTH_KEYS");
    int got = 0;
    ck_assert_int_eq(xb_proc_subscribe(&p, "COMMANDS_.*", XB_MSG(robot_cmd_t), count, &got), 0);
    /* signed by configuration in the publish path */
    xb_robot_cmd_t m = sample(xb_now_utime(), 1);
    ck_assert_int_eq(xb_proc_publish(&p, "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), &m), 0);
    lcm_handle(p.lcm);
    ck_assert_int_eq(got, 1);
    ck_assert_int_eq(p.bad_input, 0);
    /* the same bytes played again, unsigned bytes, and a forged MAC */
    uint8_t mac[32], buf[1024];
    xb_auth_t *a = p.auth;
    xb_robot_cmd_t again = m;
    xb_auth_sign(xb_auth_key_for(a, "COMMANDS_YELLOW"), "COMMANDS_YELLOW", XB_MSG(robot_cmd_t), &again, mac);
    int n = xb_robot_cmd_t_encode(buf, 0, sizeof buf, &again);
    lcm_publish(p.lcm, "COMMANDS_YELLOW", buf, (unsigned)n);
    lcm_handle(p.lcm);
    xb_robot_cmd_t plain = sample(xb_now_utime(), 2);
    n = xb_robot_cmd_t_encode(buf, 0, sizeof buf, &plain);
    lcm_publish(p.lcm, "COMMANDS_YELLOW", buf, (unsigned)n);
    lcm_handle(p.lcm);
    xb_robot_cmd_t forged = sample(xb_now_utime(), 3);
    memset(mac, 0x5a, sizeof mac);
    forged.auth_len = 32;
    forged.auth = mac;
    n = xb_robot_cmd_t_encode(buf, 0, sizeof buf, &forged);
    lcm_publish(p.lcm, "COMMANDS_YELLOW", buf, (unsigned)n);
    lcm_handle(p.lcm);
    ck_assert_int_eq(got, 1);
    ck_assert_int_eq(p.bad_input, 3);
    ck_assert_ptr_nonnull(strstr(p.last_error, "wrong signature"));
    /* BLUE has no key: open as before */
    plain.team = 1;
    n = xb_robot_cmd_t_encode(buf, 0, sizeof buf, &plain);
    lcm_publish(p.lcm, "COMMANDS_BLUE", buf, (unsigned)n);
    lcm_handle(p.lcm);
    ck_assert_int_eq(got, 2);
    xb_proc_destroy(&p);
}
END_TEST

START_TEST(bad_key_dir_fails_init)
{
    setenv("XB_AUTH_KEYS", "/nonexistent/keys", 1);
    xb_proc_t p;
    ck_assert_int_eq(xb_proc_init(&p, "test-auth", "memq://"), -1);
    unsetenv("XB_AUTH_KEYS");
}
END_TEST

int main(void)
{
    Suite *s = suite_create("auth");
    TCase *tc = tcase_create("auth");
    tcase_add_checked_fixture(tc, setup, teardown);
    tcase_add_test(tc, key_files);
    tcase_add_test(tc, sign_and_verify);
    tcase_add_test(tc, harness_signs_and_checks);
    tcase_add_test(tc, bad_key_dir_fails_init);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
