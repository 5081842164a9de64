/* pty-relay: a lossy serial line for the radio tests.  Creates two ptys,
 * links their slave ends at --a and --b (like socat's link=), and copies
 * bytes between them, dropping each byte with probability --drop and
 * replacing it with a different random value with probability --corrupt
 * (seeded, reproducible).  It holds the slave ends open itself, so a client
 * may close and reopen its end at will; killing the relay makes both ports
 * vanish (the clients see a hang-up), as a USB modem being pulled does.
 * SIGTERM removes the links and prints the byte counts. */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

typedef struct {
    int master, slave;
    const char *link;
    char name[128];
} relay_pty_t;

typedef struct {
    int64_t bytes, dropped, corrupted, overflow;
} relay_dir_t;

static volatile sig_atomic_t g_stop;
static void on_signal(int s) { (void)s; g_stop = 1; }

/* xorshift64*: a seeded stream independent of libc's rand(). */
static uint64_t rng_next(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return *s * 2685821657736338717ULL;
}
static double rng_unit(uint64_t *s) { return (double)(rng_next(s) >> 11) * (1.0 / 9007199254740992.0); }

static int make_pty(relay_pty_t *p)
{
    struct termios t;
    if (openpty(&p->master, &p->slave, p->name, NULL, NULL)) {
        fprintf(stderr, "pty-relay: openpty: %s\n", strerror(errno));
        return -1;
    }
    tcgetattr(p->slave, &t);
    cfmakeraw(&t);
    tcsetattr(p->slave, TCSANOW, &t);
    fcntl(p->master, F_SETFL, O_NONBLOCK);
    char tmp[512];
    snprintf(tmp, sizeof tmp, "%s.new", p->link);
    unlink(tmp);
    /* rename() replaces an old link atomically: a client never sees it missing. */
    if (symlink(p->name, tmp) || rename(tmp, p->link)) {
        fprintf(stderr, "pty-relay: cannot link %s -> %s: %s\n", p->link, p->name, strerror(errno));
        return -1;
    }
    return 0;
}

static void copy(int from, int to, relay_dir_t *d, double drop, double corrupt, uint64_t *rng)
{
    uint8_t in[4096], out[4096];
    ssize_t k = read(from, in, sizeof in);
    size_t n = 0;
    for (ssize_t i = 0; i < k; i++) {
        double u = rng_unit(rng);
        d->bytes++;
        if (u < drop) {
            d->dropped++;
            continue;
        }
        uint8_t b = in[i];
        if (u < drop + corrupt) {
            b ^= (uint8_t)(1 + rng_next(rng) % 255);
            d->corrupted++;
        }
        out[n++] = b;
    }
    ssize_t w = n ? write(to, out, n) : 0;
    if (w < (ssize_t)n)
        d->overflow += (int64_t)n - (w > 0 ? w : 0);
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"a", required_argument, 0, 'a'},       {"b", required_argument, 0, 'b'},
        {"drop", required_argument, 0, 'd'},    {"corrupt", required_argument, 0, 'c'},
        {"seed", required_argument, 0, 's'},    {"help", no_argument, 0, 'h'}, {0, 0, 0, 0},
    };
    relay_pty_t pa = {0}, pb = {0};
    double drop = 0, corrupt = 0;
    uint64_t rng = 0x9E3779B97F4A7C15ULL;
    int c;
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        switch (c) {
        case 'a': pa.link = optarg; break;
        case 'b': pb.link = optarg; break;
        case 'd': drop = atof(optarg); break;
        case 'c': corrupt = atof(optarg); break;
        case 's': rng ^= strtoull(optarg, NULL, 0) * 0xBF58476D1CE4E5B9ULL; break;
        case 'h':
        default:
            fprintf(c == 'h' ? stdout : stderr,
                    "usage: pty-relay --a LINK --b LINK [--drop P] [--corrupt P] [--seed N]\n");
            return c == 'h' ? 0 : 2;
        }
    }
    if (!pa.link || !pb.link || drop < 0 || corrupt < 0 || drop + corrupt > 1) {
        fprintf(stderr, "pty-relay: need --a and --b, 0 <= drop + corrupt <= 1\n");
        return 2;
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    if (make_pty(&pa) || make_pty(&pb))
        return 1;
    relay_dir_t ab = {0}, ba = {0};
    while (!g_stop) {
        struct pollfd p[2] = {{.fd = pa.master, .events = POLLIN}, {.fd = pb.master, .events = POLLIN}};
        if (poll(p, 2, 100) < 0 && errno != EINTR)
            break;
        if (p[0].revents & POLLIN)
            copy(pa.master, pb.master, &ab, drop, corrupt, &rng);
        if (p[1].revents & POLLIN)
            copy(pb.master, pa.master, &ba, drop, corrupt, &rng);
    }
    unlink(pa.link);
    unlink(pb.link);
    fprintf(stderr,
            "pty-relay: a->b bytes=%lld dropped=%lld corrupted=%lld overflow=%lld; "
            "b->a bytes=%lld dropped=%lld corrupted=%lld overflow=%lld\n",
            (long long)ab.bytes, (long long)ab.dropped, (long long)ab.corrupted, (long long)ab.overflow,
            (long long)ba.bytes, (long long)ba.dropped, (long long)ba.corrupted, (long long)ba.overflow);
    return 0;
}
