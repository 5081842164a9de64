/* The checked log reader (lib/xb_logread.h): an intact log reads whole with
 * nothing lost; every kind of damage — a data length of 0x7fffffff, a
 * negative channel length, a flipped sync byte, the file cut at every
 * length, random bytes, a sync word inside the data, a logger restarted with
 * --append after a cut-off event — is skipped, counted, and the events
 * after it are read again. */
#include <check.h>
#include <lcm/eventlog.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "xb_check.h"
#include "xb_logread.h"

#define N_EVENTS 40

static char g_path[64];

/* A log of N_EVENTS events, event i on channel "CH<i%3>" with i+5 data bytes. */
/* lcm_eventlog numbers the events of each writer from 0 itself. */
static long write_log(const char *path, int n, int first_num, const char *mode)
{
    lcm_eventlog_t *log = lcm_eventlog_create(path, mode);
    ck_assert_ptr_nonnull(log);
    for (int i = 0; i < n; i++) {
        uint8_t data[64];
        for (int k = 0; k < i + 5; k++)
            data[k] = (uint8_t)(i * 7 + k);
        char ch[8];
        snprintf(ch, sizeof ch, "CH%d", i % 3);
        lcm_eventlog_event_t ev = {.eventnum = first_num + i, .timestamp = 1000000 + (int64_t)i * 20000,
                                   .channellen = (int32_t)strlen(ch), .datalen = i + 5, .channel = ch, .data = data};
        ck_assert_int_eq(lcm_eventlog_write_event(log, &ev), 0);
    }
    lcm_eventlog_destroy(log);
    FILE *f = fopen(path, "rb");
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fclose(f);
    return size;
}

static void read_bytes(const char *path, uint8_t *b, long n)
{
    FILE *f = fopen(path, "rb");
    ck_assert_int_eq((long)fread(b, 1, (size_t)n, f), n);
    fclose(f);
}

static void write_bytes(const char *path, const uint8_t *b, long n)
{
    FILE *f = fopen(path, "wb");
    ck_assert_int_eq((long)fwrite(b, 1, (size_t)n, f), n);
    fclose(f);
}

typedef struct {
    int events, bad_content;
    xb_logread_t r;
} result_t;

/* Reads path to the end; checks every event it returns is one we wrote. */
static result_t read_all(const char *path)
{
    result_t res = {0};
    char err[256];
    ck_assert_int_eq(xb_logread_open(&res.r, path, err, sizeof err), 0);
    xb_log_event_t ev;
    int rc;
    while ((rc = xb_logread_next(&res.r, &ev)) == 1) {
        int i = (int)(ev.eventnum % 1000);
        char ch[8];
        snprintf(ch, sizeof ch, "CH%d", i % 3);
        bool ok = ev.datalen == i + 5 && !strcmp(ev.channel, ch);
        for (int k = 0; ok && k < ev.datalen; k++)
            ok = ev.data[k] == (uint8_t)(i * 7 + k);
        res.bad_content += !ok;
        res.events++;
    }
    ck_assert_int_eq(rc, 0);
    xb_logread_close(&res.r);
    return res;
}

static void setup(void)
{
    /* thousands of small files: memory, not disk */
    snprintf(g_path, sizeof g_path, "%s/test_logread_%d.lcm", access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp",
             (int)getpid());
}

static void teardown(void) { unlink(g_path); }

START_TEST(intact_log)
{
    write_log(g_path, N_EVENTS, 0, "w");
    result_t r = read_all(g_path);
    ck_assert_int_eq(r.events, N_EVENTS);
    ck_assert_int_eq(r.bad_content, 0);
    ck_assert(!xb_logread_lost(&r.r));
    ck_assert_int_eq(r.r.damaged, 0);
}
END_TEST

/* Byte offset of event i: 28 + 3 + (i + 5) bytes each before it. */
static long offset_of(int i)
{
    long at = 0;
    for (int k = 0; k < i; k++)
        at += 28 + 3 + k + 5;
    return at;
}

static void put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24), p[1] = (uint8_t)(v >> 16), p[2] = (uint8_t)(v >> 8), p[3] = (uint8_t)v;
}

START_TEST(bad_lengths_lose_one_event)
{
    long size = write_log(g_path, N_EVENTS, 0, "w");
    static uint8_t b[1 << 16];
    read_bytes(g_path, b, size);
    const uint32_t bad[] = {0x7fffffff, 0xffffffff, 0x80000000, 100000, 2};
    for (int field = 0; field < 2; field++)
        for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
            static uint8_t m[1 << 16];
            memcpy(m, b, (size_t)size);
            put32(m + offset_of(10) + (field ? 24 : 20), bad[k]);
            write_bytes(g_path, m, size);
            result_t r = read_all(g_path);
            ck_assert_msg(r.events == N_EVENTS - 1, "field %d value %u: %d events", field, bad[k], r.events);
            ck_assert_int_eq(r.bad_content, 0);
            ck_assert_int_eq(r.r.events_lost, 1);
            ck_assert_int_eq(r.r.damaged, 1);
            ck_assert_int_eq(r.r.bytes_lost, 28 + 3 + 15);
            ck_assert(xb_logread_lost(&r.r));
        }
}
END_TEST

START_TEST(cut_at_every_length)
{
    long size = write_log(g_path, N_EVENTS, 0, "w");
    static uint8_t b[1 << 16];
    read_bytes(g_path, b, size);
    for (long cut = 0; cut <= size; cut++) {
        write_bytes(g_path, b, cut);
        result_t r = read_all(g_path);
        int whole = 0;
        while (whole < N_EVENTS && offset_of(whole + 1) <= cut)
            whole++;
        ck_assert_int_eq(r.events, whole);
        ck_assert_int_eq(r.bad_content, 0);
        bool boundary = cut == offset_of(whole);
        ck_assert_int_eq(r.r.events_lost, boundary ? 0 : 1);
        ck_assert_int_eq(r.r.bytes_lost, cut - offset_of(whole));
    }
}
END_TEST

START_TEST(flipped_bytes_resync)
{
    long size = write_log(g_path, N_EVENTS, 0, "w");
    static uint8_t b[1 << 16], m[1 << 16];
    read_bytes(g_path, b, size);
    srand(7);
    int total_lost = 0;
    for (int trial = 0; trial < 300; trial++) {
        memcpy(m, b, (size_t)size);
        int flips = 1 + rand() % 4;
        for (int k = 0; k < flips; k++)
            m[rand() % size] ^= (uint8_t)(1 + rand() % 255);
        write_bytes(g_path, m, size);
        result_t r = read_all(g_path);
        /* flipped data bytes come through as content changes; structure damage loses events */
        ck_assert_int_le(r.events, N_EVENTS);
        ck_assert_int_ge(r.events, N_EVENTS - 2 * flips);
        ck_assert_int_le(r.bad_content, flips);
        ck_assert_int_ge(r.events + (int)r.r.events_lost, N_EVENTS - flips);
        total_lost += (int)r.r.events_lost;
    }
    ck_assert_int_gt(total_lost, 0);
}
END_TEST

START_TEST(random_bytes)
{
    static uint8_t m[1 << 16];
    srand(3);
    for (size_t i = 0; i < sizeof m; i++)
        m[i] = (uint8_t)rand();
    write_bytes(g_path, m, sizeof m);
    result_t r = read_all(g_path);
    ck_assert_int_eq(r.events, 0);
    ck_assert_int_eq(r.r.bytes_lost, (long)sizeof m);
    ck_assert(xb_logread_lost(&r.r));
}
END_TEST

/* A logger killed mid-event and restarted with --append: the cut-off event is
 * lost, the new run (numbered from 0) is read, the restart is counted. */
START_TEST(restart_after_cut)
{
    long size = write_log(g_path, 20, 0, "w");
    static uint8_t b[1 << 16];
    read_bytes(g_path, b, size);
    write_bytes(g_path, b, size - 9);
    write_log(g_path, 20, 0, "a");
    result_t r = read_all(g_path);
    ck_assert_int_eq(r.events, 39);
    ck_assert_int_eq(r.bad_content, 0);
    ck_assert_int_eq(r.r.events_lost, 1);
    ck_assert_int_eq(r.r.bytes_lost, 28 + 3 + 24 - 9);
    ck_assert_int_eq(r.r.restarts, 1);
    char line[512];
    xb_logread_summary(&r.r, line, sizeof line);
    ck_assert_ptr_nonnull(strstr(line, "39 events"));
    ck_assert_ptr_nonnull(strstr(line, "1 event and"));
    ck_assert_ptr_nonnull(strstr(line, "1 logger restart"));
}
END_TEST

/* Data that happens to contain the sync word is not damage. */
START_TEST(sync_word_in_data)
{
    lcm_eventlog_t *log = lcm_eventlog_create(g_path, "w");
    for (int i = 0; i < 5; i++) {
        uint8_t data[16] = {0xED, 0xA1, 0xDA, 0x01, 0, 0, 0, 0, 0xED, 0xA1, 0xDA, 0x01};
        lcm_eventlog_event_t ev = {.eventnum = i, .timestamp = i, .channellen = 1, .datalen = 16, .channel = "X",
                                   .data = data};
        lcm_eventlog_write_event(log, &ev);
    }
    lcm_eventlog_destroy(log);
    xb_logread_t r;
    char err[128];
    ck_assert_int_eq(xb_logread_open(&r, g_path, err, sizeof err), 0);
    xb_log_event_t ev;
    int n = 0;
    while (xb_logread_next(&r, &ev) == 1)
        n++;
    ck_assert_int_eq(n, 5);
    ck_assert(!xb_logread_lost(&r));
    xb_logread_close(&r);
}
END_TEST

START_TEST(missing_file)
{
    xb_logread_t r;
    char err[256];
    ck_assert_int_eq(xb_logread_open(&r, "/nonexistent/x.lcm", err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "/nonexistent/x.lcm"));
    ck_assert_int_eq(xb_logread_open(&r, "/tmp", err, sizeof err), -1);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("logread");
    TCase *tc = tcase_create("logread");
    tcase_add_checked_fixture(tc, setup, teardown);
    tcase_add_test(tc, intact_log);
    tcase_add_test(tc, bad_lengths_lose_one_event);
    tcase_add_test(tc, cut_at_every_length);
    tcase_add_test(tc, flipped_bytes_resync);
    tcase_add_test(tc, random_bytes);
    tcase_add_test(tc, restart_after_cut);
    tcase_add_test(tc, sync_word_in_data);
    tcase_add_test(tc, missing_file);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
