/* qemu_check: talks to the RoboCon image running in QEMU over its USART1
 * (a Unix socket) with the shared codec and checks, in order:
 *   boot banner; status poll answered; a parameter and a velocity command
 *   acknowledged (ACK flag) and in force; a corrupted packet rejected (no ACK,
 *   the rejected counter up by one); the watchdog stops the motors (status
 *   flag, level STOP) once no packet arrives.
 * Usage: qemu_check SOCKET [ADDR]    exit 0 = all passed */
#include <errno.h>
#include <poll.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#include "xb_protocol.h"

typedef struct {
    int fd;
    uint8_t addr;
    xb_deframer_t rx;
    xb_assembler_t as;
    uint8_t tag;
} link_t;

static long now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1000L + t.tv_nsec / 1000000L;
}

static int connect_unix(const char *path)
{
    for (long t0 = now_ms(); now_ms() - t0 < 10000;) {
        int fd = socket(AF_UNIX, SOCK_STREAM, 0);
        struct sockaddr_un a = {.sun_family = AF_UNIX};
        snprintf(a.sun_path, sizeof a.sun_path, "%s", path);
        if (fd >= 0 && connect(fd, (struct sockaddr *)&a, sizeof a) == 0)
            return fd;
        if (fd >= 0)
            close(fd);
        usleep(50000);
    }
    return -1;
}

/* One byte within timeout_ms: 1, 0 on timeout, -1 on error/EOF. */
static int read_byte(int fd, uint8_t *b, int timeout_ms)
{
    struct pollfd p = {.fd = fd, .events = POLLIN};
    int r = poll(&p, 1, timeout_ms);
    if (r <= 0)
        return r;
    return read(fd, b, 1) == 1 ? 1 : -1;
}

static int wait_banner(link_t *l, int timeout_ms)
{
    char line[128];
    size_t n = 0;
    for (long t0 = now_ms(); now_ms() - t0 < timeout_ms;) {
        uint8_t b;
        if (read_byte(l->fd, &b, 100) != 1)
            continue;
        if (b == '\n') {
            line[n] = 0;
            if (strstr(line, "RoboCon") && strstr(line, "ready")) {
                printf("banner: %s\n", line);
                return 0;
            }
            n = 0;
        } else if (n + 1 < sizeof line) {
            line[n++] = (char)b;
        }
    }
    return -1;
}

static int send_msg(link_t *l, xb_msg_t *m, int corrupt)
{
    xb_packet_t pk[XB_MAX_PARTS];
    m->dst = l->addr;
    m->src = XB_ADDR_MASTER;
    int n = xb_encode(m, l->tag++ & 3u, pk);
    for (int i = 0; i < n; i++) {
        uint8_t f[XB_FRAME_LEN];
        xb_frame_packet(&pk[i], f);
        if (corrupt)
            f[7] ^= 0x10;
        if (write(l->fd, f, sizeof f) != (ssize_t)sizeof f)
            return -1;
    }
    return n > 0 ? 0 : -1;
}

/* Next decoded reply from the robot within timeout_ms. */
static int recv_msg(link_t *l, xb_msg_t *out, int timeout_ms)
{
    for (long t0 = now_ms(); now_ms() - t0 < timeout_ms;) {
        uint8_t b;
        xb_packet_t p;
        int r = read_byte(l->fd, &b, 20);
        if (r < 0)
            return -1;
        if (r == 1 && xb_deframer_push(&l->rx, b, &p) == 1 && xb_decode(&l->as, &p, out) == 1)
            return 0;
    }
    return -1;
}

static int poll_status(link_t *l, xb_status_basic_t *s)
{
    xb_msg_t q = {.code = XB_CMD_STATUS_REQUEST}, a;
    if (send_msg(l, &q, 0) || recv_msg(l, &a, 1000) || a.code != XB_CMD_STATUS || a.src != l->addr)
        return -1;
    *s = a.u.status.basic;
    return 0;
}

static int expect_ack(link_t *l, uint8_t code)
{
    xb_msg_t a;
    if (recv_msg(l, &a, 1000) || a.code != XB_CMD_ACK || a.u.ack.cmd != code || a.u.ack.accepted != 1)
        return -1;
    return 0;
}

#define CHECK(cond, what)                                                                                    \
    do {                                                                                                     \
        if (!(cond)) {                                                                                       \
            fprintf(stderr, "qemu_check: FAIL %s\n", what);                                                  \
            return 1;                                                                                        \
        }                                                                                                    \
        printf("ok   %s\n", what);                                                                           \
    } while (0)

int main(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help")) {
        fprintf(argc < 2 ? stderr : stdout, "usage: qemu_check SOCKET [ADDR]\n");
        return argc < 2 ? 2 : 0;
    }
    link_t l = {.addr = argc > 2 ? (uint8_t)strtoul(argv[2], NULL, 0) : 0};
    xb_deframer_init(&l.rx);
    xb_assembler_init(&l.as);
    l.fd = connect_unix(argv[1]);
    if (l.fd < 0) {
        fprintf(stderr, "qemu_check: cannot connect to %s: %s\n", argv[1], strerror(errno));
        return 1;
    }
    CHECK(wait_banner(&l, 20000) == 0, "boot banner");

    xb_status_basic_t s0, s;
    CHECK(poll_status(&l, &s0) == 0 && s0.level == XB_LEVEL_STOP, "status poll answered, level STOP");
    printf("     battery %.1f V, kicker %.0f V, flags 0x%02x\n", (double)s0.battery, (double)s0.kicker_voltage, s0.flags);

    /* A long watchdog first, so the command checks do not race the 200 ms default. */
    xb_msg_t pm = {.code = XB_CMD_PARAM, .want_ack = true};
    pm.u.param.id = XB_PARAM_WATCHDOG_MS;
    pm.u.param.value = 1000.0f;
    CHECK(send_msg(&l, &pm, 0) == 0 && expect_ack(&l, XB_CMD_PARAM) == 0, "parameter command acknowledged");

    xb_msg_t v = {.code = XB_CMD_BODY_VELOCITY, .want_ack = true};
    v.u.vel.vx = 0.5f;
    CHECK(send_msg(&l, &v, 0) == 0 && expect_ack(&l, XB_CMD_BODY_VELOCITY) == 0, "velocity command acknowledged");
    CHECK(poll_status(&l, &s) == 0 && s.level == XB_LEVEL_BODY_VELOCITY && !(s.flags & XB_STATUS_WATCHDOG),
          "velocity level in force");
    CHECK((uint8_t)(s.accepted - s0.accepted) == 2, "accepted counter +2");

    xb_msg_t bad = v, junk;
    CHECK(send_msg(&l, &bad, 1) == 0 && recv_msg(&l, &junk, 300) != 0, "corrupted packet not acknowledged");
    xb_status_basic_t s1;
    CHECK(poll_status(&l, &s1) == 0 && (uint8_t)(s1.rejected - s.rejected) == 1, "rejected counter +1");

    /* Silence: after the watchdog time the motors must be stopped.  QEMU's
     * clock runs slower than the wall clock on a loaded host, so the silence
     * grows until it has covered 1 s of the robot's time (a poll is a valid
     * packet and restarts the timer, hence one poll per attempt).  The exact
     * timing is the host unit test's job. */
    bool tripped = false;
    for (int silence_ms = 1500; silence_ms <= 24000 && !tripped; silence_ms *= 2) {
        usleep((useconds_t)silence_ms * 1000u);
        CHECK(poll_status(&l, &s) == 0, "status poll after silence");
        tripped = s.level == XB_LEVEL_STOP && (s.flags & XB_STATUS_WATCHDOG);
        if (!tripped) {
            /* Not yet: command motion again so the next attempt starts moving. */
            CHECK(send_msg(&l, &v, 0) == 0 && expect_ack(&l, XB_CMD_BODY_VELOCITY) == 0, "velocity again");
        }
    }
    CHECK(tripped, "watchdog stopped the motors (level STOP, watchdog flag)");
    printf("qemu_check: all passed\n");
    close(l.fd);
    return 0;
}
