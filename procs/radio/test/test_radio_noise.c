/* Unit tests of the simulator link's line noise (radio_noise.h): off it
 * changes nothing; on at 1 % it replaces about 1 % of the bytes, each by a
 * different value, counted exactly; and through the deframer no corrupted
 * frame of a stream of valid ones comes out as a packet that was not sent
 * (the CRC-16 rejects them), while the clean ones still do. */
#include <check.h>
#include <string.h>

#include "radio_noise.h"
#include "xb_packet.h"

#define FRAMES 20000

static void fill(uint8_t *buf, size_t n)
{
    for (size_t i = 0; i < n; i++)
        buf[i] = (uint8_t)(i * 37 + 11);
}

START_TEST(off_changes_nothing)
{
    radio_noise_t n;
    radio_noise_init(&n, 0.5, 7);
    uint8_t a[4096], b[4096];
    fill(a, sizeof a);
    memcpy(b, a, sizeof b);
    radio_noise_apply(&n, b, sizeof b);
    ck_assert_mem_eq(a, b, sizeof a);
    ck_assert_int_eq(n.corrupted, 0);
}
END_TEST

START_TEST(one_percent_of_the_bytes_each_changed)
{
    radio_noise_t n;
    radio_noise_init(&n, 0.01, 7);
    n.on = true;
    static uint8_t a[200000], b[200000];
    fill(a, sizeof a);
    memcpy(b, a, sizeof b);
    radio_noise_apply(&n, b, sizeof b);
    int64_t differ = 0;
    for (size_t i = 0; i < sizeof a; i++)
        differ += a[i] != b[i];
    ck_assert_int_eq(differ, n.corrupted);
    ck_assert_int_eq(n.bytes, (int64_t)sizeof a);
    /* 2000 expected, sd 44: 10 sd either side */
    ck_assert_int_ge(differ, 1560);
    ck_assert_int_le(differ, 2440);
}
END_TEST

START_TEST(the_crc_rejects_corrupted_frames)
{
    radio_noise_t n;
    radio_noise_init(&n, 0.01, 11);
    n.on = true;
    static uint8_t line[FRAMES * XB_FRAME_LEN];
    xb_packet_t sent = {.dst = xb_robot_addr(0, 3), .src = XB_ADDR_MASTER, .cmd = XB_CMD_BODY_VELOCITY};
    for (int i = 0; i < FRAMES; i++) {
        sent.data[0] = (uint8_t)i; /* frame i carries i mod 256 */
        xb_frame_packet(&sent, line + i * XB_FRAME_LEN);
    }
    radio_noise_apply(&n, line, sizeof line);
    xb_deframer_t d;
    xb_deframer_init(&d);
    xb_packet_t got;
    int good = 0;
    for (size_t i = 0; i < sizeof line; i++)
        if (xb_deframer_push(&d, line[i], &got) == 1) {
            ck_assert_int_eq(got.dst, sent.dst);
            ck_assert_int_eq(got.cmd, sent.cmd);
            ck_assert(!memcmp(got.data + 1, sent.data + 1, sizeof got.data - 1));
            good++;
        }
    /* about 12 % of 13-byte frames carry a corrupted byte */
    ck_assert_int_gt((int)d.rejected, FRAMES / 20);
    ck_assert_int_gt(good, FRAMES * 8 / 10);
    ck_assert_int_lt(good, FRAMES);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("radio_noise");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, off_changes_nothing);
    tcase_add_test(tc, one_percent_of_the_bytes_each_changed);
    tcase_add_test(tc, the_crc_rejects_corrupted_frames);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}
