/* Unit tests of the serial link's loss detection and reconnect back-off
 * (radio_link.c over radio_tty.c), on a real pty with simulated time: after
 * the port vanishes, the link notices, retries no more than 0.4 s apart, and
 * is back on the first retry after the port returns. */
#include <check.h>
#include <pty.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "radio_link.h"
#include "radio_test_util.h"

#define S 1000000LL

static char link_path[64];

static int make_port(int *slave)
{
    int master;
    char name[128];
    ck_assert_int_eq(openpty(&master, slave, name, NULL, NULL), 0);
    unlink(link_path);
    ck_assert_int_eq(symlink(name, link_path), 0);
    return master;
}

static void setup(void)
{
    snprintf(link_path, sizeof link_path, "/tmp/radio-link-test-%d", (int)getpid());
}

static void teardown(void) { unlink(link_path); }

START_TEST(bytes_both_ways)
{
    int slave, master = make_port(&slave);
    radio_link_t l;
    radio_link_init(&l, RADIO_LINK_TTY_RAW, link_path, 115200);
    ck_assert_int_eq(radio_link_open(&l, 0), 0);
    const uint8_t out[3] = {0xA5, 1, 2};
    ck_assert_uint_eq(radio_link_write(&l, out, 3, 10, 0), 3);
    uint8_t got[8];
    ck_assert_int_eq(read(master, got, sizeof got), 3);
    ck_assert_mem_eq(got, out, 3);
    ck_assert_int_eq(write(master, "xyz", 3), 3);
    usleep(10000);
    ck_assert_int_eq(radio_link_read(&l, got, sizeof got, 0), 3);
    ck_assert_mem_eq(got, "xyz", 3);
    ck_assert_int_eq(radio_link_read(&l, got, sizeof got, 0), 0); /* nothing waiting is not a loss */
    ck_assert_int_eq(l.losses, 0);
    radio_link_close(&l);
    close(master);
    close(slave);
}
END_TEST

START_TEST(vanished_port_reopened_on_first_retry)
{
    int slave, master = make_port(&slave);
    close(slave);
    radio_link_t l;
    radio_link_init(&l, RADIO_LINK_TTY_RAW, link_path, 115200);
    ck_assert_int_eq(radio_link_open(&l, 0), 0);
    /* The port goes: master closed, device link removed. */
    close(master);
    unlink(link_path);
    uint8_t buf[16];
    ck_assert_int_eq(radio_link_read(&l, buf, sizeof buf, 1 * S), 0);
    ck_assert_int_eq(l.losses, 1);
    ck_assert_int_lt(l.fd, 0);
    ck_assert_uint_eq(radio_link_write(&l, buf, 13, 10, 1 * S), 0);
    ck_assert_int_eq(l.bytes_dropped, 13);
    /* Cycles of 20 ms; the port is back at t = 3 s. */
    int64_t last_try = 1 * S, back = 3 * S, reopened = -1;
    int64_t prev_next = l.next_try_utime;
    for (int64_t t = 1 * S; t < 5 * S && reopened < 0; t += 20000) {
        if (t >= back && access(link_path, F_OK) != 0)
            master = make_port(&slave);
        if (radio_link_ensure(&l, t)) {
            reopened = t;
            break;
        }
        if (l.next_try_utime != prev_next) { /* an attempt was made at t */
            ck_assert_int_le(t - last_try, 400000 + 20000);
            last_try = t;
            prev_next = l.next_try_utime;
        }
    }
    ck_assert_int_ge(reopened, back);
    ck_assert_int_le(reopened - back, 400000 + 20000);
    ck_assert_int_eq(l.opens, 2);
    ck_assert(l.last_outage > 1.9 && l.last_outage < 2.5);
    radio_link_close(&l);
    close(master);
    close(slave);
}
END_TEST

START_TEST(missing_port_named_in_error)
{
    radio_link_t l;
    radio_link_init(&l, RADIO_LINK_TTY_RAW, "/nonexistent/ttyX", 115200);
    ck_assert_int_eq(radio_link_open(&l, 0), -1);
    ck_assert_ptr_nonnull(strstr(l.last_error, "/nonexistent/ttyX"));
    radio_link_init(&l, RADIO_LINK_SERIAL, "/nonexistent/ttyUSB9", 115200);
    ck_assert_int_eq(radio_link_open(&l, 0), -1);
    ck_assert_ptr_nonnull(strstr(l.last_error, "/nonexistent/ttyUSB9"));
    radio_link_init(&l, RADIO_LINK_TTY_RAW, "/dev/null", 115200);
    ck_assert_int_eq(radio_link_open(&l, 0), -1);
    ck_assert_ptr_nonnull(strstr(l.last_error, "not a tty"));
}
END_TEST

int main(void)
{
    const TTest *tests[] = {
        bytes_both_ways,
        vanished_port_reopened_on_first_retry,
        missing_port_named_in_error,
        NULL,
    };
    return rt_run_tests("radio_link", setup, teardown, tests);
}
