/* xb-lcm-hop: the bare LCM hop a benchmark compares its stages with.
 * Publishes clock_t messages on BENCH_HOP stamped with the wall clock at the
 * moment of sending; the logger's receive time minus that stamp is one hop
 * (publish -> kernel -> a receiving process), on the same machine under the
 * same load as the chain measured beside it.
 *   xb-lcm-hop [--rate HZ] [--duration S] [--lcm-url URL] */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>

#include "xb_clock_t.h"
#include "xb_msg_types.h"
#include "xb_proc.h"

typedef struct {
    xb_proc_t proc;
    int64_t seq, left;
} hop_t;

static void send_one(void *ctx, int64_t now)
{
    (void)now;
    hop_t *h = ctx;
    xb_clock_t m = {.utime = xb_now_utime(), .seq = h->seq++};
    xb_proc_publish(&h->proc, "BENCH_HOP", XB_MSG(clock_t), &m);
    if (--h->left <= 0)
        xb_proc_stop();
}

int main(int argc, char **argv)
{
    static hop_t h;
    double rate = 100, duration = 5;
    const char *url = NULL;
    static const struct option opts[] = {{"rate", required_argument, 0, 'r'}, {"duration", required_argument, 0, 'd'},
                                         {"lcm-url", required_argument, 0, 'u'}, {"help", no_argument, 0, 'h'}, {0}};
    for (int c; (c = getopt_long(argc, argv, "", opts, NULL)) != -1;) {
        if (c == 'r')
            rate = atof(optarg);
        else if (c == 'd')
            duration = atof(optarg);
        else if (c == 'u')
            url = optarg;
        else {
            fprintf(c == 'h' ? stdout : stderr, "usage: xb-lcm-hop [--rate HZ] [--duration S] [--lcm-url URL]\n"
                                                "Publishes BENCH_HOP (clock_t, utime = wall clock at sending).\n");
            return c == 'h' ? 0 : 2;
        }
    }
    if (!(rate > 0) || !(duration > 0)) {
        fprintf(stderr, "xb-lcm-hop: --rate and --duration must be positive\n");
        return 2;
    }
    unsetenv("XB_CLOCK"); /* the hop is measured on the wall clock */
    unsetenv("XB_LOCKSTEP");
    if (xb_proc_init(&h.proc, "xb-lcm-hop", url))
        return 1;
    h.left = (int64_t)(rate * duration);
    xb_proc_add_timer(&h.proc, 1.0 / rate, send_one, &h);
    int rc = xb_proc_run(&h.proc);
    xb_proc_destroy(&h.proc);
    return rc ? 1 : 0;
}
