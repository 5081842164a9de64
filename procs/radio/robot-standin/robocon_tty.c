/* robocon-tty: robot stand-in for the radio tests.  Runs the RoboCon
 * firmware host build of N robots on the far end of a tty (a socat pty or
 * the test relay): bytes from the tty reach every robot's receiver at the
 * modem's byte rate (all robots hear one radio channel), each robot's
 * firmware steps every 1.6 ms, and whatever the robots send goes back onto
 * the tty.  Logs what each firmware executed; reopens the tty if it
 * disappears.  See docs/radio.md. */
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "radio_tty.h"
#include "standin_lcm.h"
#include "standin_robot.h"
#include "xb_opt.h"

#define MAX_ROBOTS 32
#define STEP_US 1600
#define LINE_FIFO 65536

typedef struct {
    const char *tty, *log_path, *lcm_url;
    bool packets; /* the simulator link (PACKETS / PACKETS_REPLY) instead of a tty */
    standin_lcm_t lcm;
    int baud;
    double duration;
    standin_robot_t robot[MAX_ROBOTS];
    int n;
    int fd;
    FILE *log;
    uint8_t fifo[LINE_FIFO]; /* bytes read from the tty, not yet "on the air" */
    size_t fifo_len;
    double byte_credit;
    int64_t bytes_in, bytes_out, reopens;
    uint32_t next_open_ms; /* reopen attempts while the tty is gone, 50 ms apart */
} standin_t;

static volatile sig_atomic_t g_stop;
static void on_signal(int s) { (void)s; g_stop = 1; }

static void usage(FILE *f)
{
    fprintf(f, "usage: robocon-tty (--tty PATH | --packets) --robots TEAM:ID[,ID...] [--robots ...] [options]\n"
               "  --tty PATH        tty of the robots' modem end (e.g. a socat pty)\n"
               "  --packets         the simulator link instead: bytes from PACKETS, replies on PACKETS_REPLY\n"
               "  --lcm-url URL     with --packets, default $LCM_DEFAULT_URL\n"
               "  --robots SPEC     YELLOW:0,1,2 or BLUE:4; repeatable\n"
               "  --baud N          modem byte rate the robots receive at, default 115200 (0: unpaced)\n"
               "  --log FILE        what each firmware executed, one line per change ('-' = stdout)\n"
               "  --duration S      stop after S seconds (default: at SIGINT/SIGTERM)\n"
               "  --help\n");
}

static int add_robots(standin_t *s, const char *spec)
{
    char team[16];
    const char *colon = strchr(spec, ':');
    if (!colon || colon - spec >= (long)sizeof team)
        return -1;
    memcpy(team, spec, (size_t)(colon - spec));
    team[colon - spec] = 0;
    int t = !strcmp(team, "YELLOW") ? 0 : !strcmp(team, "BLUE") ? 1 : -1;
    if (t < 0)
        return -1;
    for (const char *p = colon + 1; *p;) {
        char *end;
        long id = strtol(p, &end, 10);
        if (end == p || id < 0 || id > 15 || s->n >= MAX_ROBOTS)
            return -1;
        standin_robot_init(&s->robot[s->n++], xb_robot_addr(t, (int)id));
        p = *end == ',' ? end + 1 : end;
        if (*end && *end != ',')
            return -1;
    }
    return 0;
}

static int parse(int argc, char **argv, standin_t *s)
{
    static const struct option opts[] = {
        {"tty", required_argument, 0, 't'}, {"robots", required_argument, 0, 'r'},
        {"baud", required_argument, 0, 'b'}, {"log", required_argument, 0, 'l'},
        {"duration", required_argument, 0, 'd'}, {"packets", no_argument, 0, 'p'},
        {"lcm-url", required_argument, 0, 'u'}, {"help", no_argument, 0, 'h'}, {0, 0, 0, 0},
    };
    s->baud = 115200;
    int c;
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case 't': s->tty = optarg; break;
        case 'r':
            if (add_robots(s, optarg)) {
                fprintf(stderr, "robocon-tty: bad --robots '%s' (want YELLOW:0,1 or BLUE:3)\n", optarg);
                return -1;
            }
            break;
        case 'b':
            if (xb_opt_int("robocon-tty", "--baud", optarg, 1, 4000000, &s->baud))
                return -1;
            break;
        case 'l': s->log_path = optarg; break;
        case 'd':
            if (xb_opt_double("robocon-tty", "--duration", optarg, 0, 1e9, &s->duration))
                return -1;
            break;
        case 'p': s->packets = true; break;
        case 'u': s->lcm_url = optarg; break;
        case 'h': usage(stdout); exit(0);
        default: usage(stderr); return -1;
        }
    }
    if (!s->tty == !s->packets || s->n == 0 || optind != argc || s->baud < 0) {
        usage(stderr);
        return -1;
    }
    return 0;
}

/* The line rate the modem delivers: bytes leave the FIFO at baud/10 per second. */
static void feed_robots(standin_t *s, double dt)
{
    size_t n = s->fifo_len;
    if (s->baud > 0) {
        s->byte_credit += dt * s->baud / 10.0;
        if ((double)n > s->byte_credit)
            n = (size_t)s->byte_credit;
        s->byte_credit -= (double)n;
        if (s->fifo_len == n)
            s->byte_credit = 0; /* an idle line saves up no bytes */
    }
    for (int i = 0; i < s->n; i++)
        rc_host_rx_push(&s->robot[i].host, s->fifo, n);
    memmove(s->fifo, s->fifo + n, s->fifo_len - n);
    s->fifo_len -= n;
}

static void line_lost(standin_t *s)
{
    fprintf(stderr, "robocon-tty: %s hung up; reopening\n", s->tty);
    close(s->fd);
    s->fd = -1;
}

static void pump_in(standin_t *s)
{
    if (s->packets) {
        size_t before = s->fifo_len;
        standin_lcm_poll(&s->lcm);
        s->bytes_in += (int64_t)(s->fifo_len - before);
        return;
    }
    if (s->fd < 0)
        return;
    ssize_t k = radio_fd_read(s->fd, s->fifo + s->fifo_len, LINE_FIFO - s->fifo_len);
    if (k < 0)
        line_lost(s);
    else {
        s->fifo_len += (size_t)k;
        s->bytes_in += k;
    }
}

static void pump_out(standin_t *s)
{
    uint8_t buf[RC_HOST_RING];
    for (int i = 0; i < s->n; i++) {
        size_t k = rc_host_tx_pop(&s->robot[i].host, buf, sizeof buf);
        if (k && s->packets) {
            standin_lcm_reply(&s->lcm, buf, k);
            s->bytes_out += (int64_t)k;
        } else if (k && s->fd >= 0) {
            ssize_t w = radio_fd_write(s->fd, buf, k, 2);
            if (w < 0)
                line_lost(s);
            else
                s->bytes_out += w;
        }
    }
}

static void try_reopen(standin_t *s, uint32_t ms)
{
    if (s->packets || s->fd >= 0 || ms < s->next_open_ms)
        return;
    char err[300];
    s->fd = radio_tty_open(s->tty, 115200, err, sizeof err);
    s->next_open_ms = ms + 50;
    if (s->fd >= 0) {
        s->reopens++;
        fprintf(stderr, "robocon-tty: %s reopened at %u ms\n", s->tty, ms);
    }
}

static int64_t mono_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

static void run(standin_t *s)
{
    int64_t t0 = mono_us(), next = t0;
    while (!g_stop) {
        next += STEP_US;
        int64_t now = mono_us();
        if (next > now) {
            struct timespec ts = {(time_t)(next / 1000000), (long)(next % 1000000) * 1000};
            clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL);
        } else if (now - next > 100 * STEP_US) {
            next = now; /* descheduled for long: do not replay the lost steps in a burst */
        }
        uint32_t ms = (uint32_t)((next - t0) / 1000);
        if (s->duration > 0 && (double)(next - t0) * 1e-6 >= s->duration)
            break;
        try_reopen(s, ms);
        pump_in(s);
        feed_robots(s, STEP_US * 1e-6);
        for (int i = 0; i < s->n; i++) {
            standin_robot_step(&s->robot[i], ms, STEP_US * 1e-6f);
            standin_robot_log(&s->robot[i], s->log, ms);
        }
        pump_out(s);
    }
}

static void report(const standin_t *s)
{
    fprintf(stderr, "robocon-tty: line bytes_in=%lld bytes_out=%lld reopens=%lld\n", (long long)s->bytes_in,
            (long long)s->bytes_out, (long long)s->reopens);
    for (int i = 0; i < s->n; i++) {
        const standin_robot_t *r = &s->robot[i];
        char name[4];
        standin_robot_name(r, name);
        fprintf(stderr,
                "robocon-tty: robot %s packets=%u rejected=%u skipped=%u decode_errors=%u executed=%lld "
                "refused=%lld level=%u watchdog=%d rx_dropped=%u\n",
                name, r->rc.deframer.packets, r->rc.deframer.rejected, r->rc.deframer.skipped,
                r->rc.decode_errors, (long long)r->executed, (long long)r->refused, r->rc.level, r->rc.watchdog,
                r->host.rx.dropped);
    }
}

int main(int argc, char **argv)
{
    static standin_t s;
    if (parse(argc, argv, &s))
        return 2;
    char err[300];
    s.fd = -1;
    if (s.packets) {
        if (standin_lcm_open(&s.lcm, s.lcm_url, s.fifo, &s.fifo_len, LINE_FIFO))
            return 1;
    } else if ((s.fd = radio_tty_open(s.tty, 115200, err, sizeof err)) < 0) {
        fprintf(stderr, "robocon-tty: %s\n", err);
        return 1;
    }
    if (s.log_path) {
        s.log = strcmp(s.log_path, "-") ? fopen(s.log_path, "w") : stdout;
        if (!s.log) {
            fprintf(stderr, "robocon-tty: cannot write log %s\n", s.log_path);
            return 1;
        }
        setvbuf(s.log, NULL, _IOLBF, 0);
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    run(&s);
    report(&s);
    if (s.log && s.log != stdout)
        fclose(s.log);
    if (s.fd >= 0)
        close(s.fd);
    standin_lcm_close(&s.lcm);
    return 0;
}
