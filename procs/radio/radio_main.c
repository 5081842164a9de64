/* radio: COMMANDS_<team> of any number of agents -> RoboCon packets on the
 * serial modem (libserialport) or on PACKETS for the simulator; robots'
 * replies (serial line or PACKETS_REPLY) -> STATUS.  A frame's commands are
 * pushed as soon as they are complete (radio_frames), the periodic cycle is
 * the keep-alive.  Thin wiring around radio_core; see docs/radio.md. */
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "radio_core.h"
#include "radio_frames.h"
#include "radio_link.h"
#include "radio_noise.h"
#include "xb_params.h"
#include "xb_msg_types.h"
#include "xb_opt.h"
#include "xb_proc.h"
#include "xb_radio_packet_t.h"

#define REPORT_LINES_PER_S 10

typedef struct {
    xb_proc_t proc;
    radio_config_t cfg;
    radio_core_t core;
    radio_frames_t frames;
    int deadline_alarm;
    bool sim;
    radio_link_t link;
    bool link_was_up;
    int64_t packets_seq;
    radio_noise_t noise;      /* --line-noise: SIGUSR1 switches it on and off */
    sig_atomic_t noise_seen;  /* the SIGUSR1 count the noise state answers */
    uint8_t reply_buf[65536]; /* a PACKETS_REPLY's bytes, copied to be corrupted */
    double stats_every;
    int64_t next_stats_utime, report_window_utime;
    int report_lines;
    uint8_t cycle_buf[RADIO_CYCLE_MAX_BYTES];
} radio_app_t;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: radio (--serial PORT [--baud N] | --sim | --tty-raw PATH) [options]\n"
            "  --serial PORT    serial modem through libserialport (e.g. /dev/ttyUSB0)\n"
            "  --baud N         line speed, default 115200\n"
            "  --sim            publish PACKETS, read PACKETS_REPLY (the simulator)\n"
            "  --tty-raw PATH   TEST ONLY: open a tty (a socat pty) with termios, bypassing\n"
            "                   libserialport, which cannot open a Linux pty\n"
            "  --config FILE    ownership and timing, default $XB_CONFIG_DIR/radio.cfg\n"
            "  --lcm-url URL    LCM provider, default $LCM_DEFAULT_URL\n"
            "  --stats-every S  print the counters to stderr every S seconds (0: at exit only)\n"
            "  --line-noise P   FAULT INJECTION (--sim only): each SIGUSR1 switches on or off (off at\n"
            "                   start) a noise replacing each byte of PACKETS and PACKETS_REPLY with\n"
            "                   probability P (make soak: 0.01)\n"
            XB_PROC_TIME_USAGE
            "  --help\n");
}

/* Bad input is always counted; stderr gets the first few lines each second. */
static void on_report(void *ctx, int count, const char *msg)
{
    radio_app_t *a = ctx;
    int64_t now = xb_proc_now(&a->proc);
    if (now - a->report_window_utime >= 1000000) {
        a->report_window_utime = now;
        a->report_lines = 0;
    }
    bool loud = a->report_lines++ < REPORT_LINES_PER_S;
    if (count == 0) {
        if (loud)
            fprintf(stderr, "radio: %s\n", msg);
        return;
    }
    if (loud) {
        xb_proc_bad_input(&a->proc, "%s", msg);
        count--;
    } else {
        snprintf(a->proc.last_error, sizeof a->proc.last_error, "%s", msg);
    }
    a->proc.bad_input += count;
}

static void publish_statuses(radio_app_t *a, const uint8_t *bytes, size_t n, int64_t now)
{
    xb_robot_status_t st[64];
    int k = radio_core_rx(&a->core, bytes, n, now, st, 64);
    for (int i = 0; i < k; i++) {
        xb_proc_publish(&a->proc, "STATUS", XB_MSG(robot_status_t), &st[i]);
    }
}

static void on_reply(void *ctx, const char *channel, const void *msg, int64_t recv_utime)
{
    (void)channel;
    (void)recv_utime;
    radio_app_t *a = ctx;
    const xb_radio_packet_t *m = msg;
    if (m->num_bytes % XB_FRAME_LEN)
        xb_proc_bad_input(&a->proc, "PACKETS_REPLY: %d bytes, not a multiple of %d (decoding them anyway)",
                          m->num_bytes, XB_FRAME_LEN);
    const uint8_t *bytes = m->bytes;
    if (a->noise.on) { /* [max 65536] in the type: the buffer holds every reply */
        memcpy(a->reply_buf, m->bytes, (size_t)m->num_bytes);
        radio_noise_apply(&a->noise, a->reply_buf, (size_t)m->num_bytes);
        bytes = a->reply_buf;
    }
    publish_statuses(a, bytes, (size_t)m->num_bytes, xb_proc_now(&a->proc));
}

static void serial_cycle(radio_app_t *a, const uint8_t *buf, size_t n, int64_t now)
{
    bool up = radio_link_ensure(&a->link, now);
    if (up && !a->link_was_up) {
        fprintf(stderr, "radio: %s reopened after %.3f s (open #%lld)\n", a->link.path, a->link.last_outage,
                (long long)a->link.opens);
        radio_core_link_reset(&a->core);
    }
    uint8_t rx[4096];
    ssize_t k;
    while (up && (k = radio_link_read(&a->link, rx, sizeof rx, now)) > 0)
        publish_statuses(a, rx, (size_t)k, now);
    /* Half a cycle at most on the line: stale commands are dropped, not queued. */
    radio_link_write(&a->link, buf, n, (int)(a->cfg.cycle * 500), now);
    if (a->link_was_up && a->link.fd < 0)
        fprintf(stderr, "radio: %s; reconnecting\n", a->link.last_error);
    a->link_was_up = a->link.fd >= 0;
}

/* SIGUSR1 only sets a flag; the cycle timer switches the noise (and says so). */
static volatile sig_atomic_t noise_toggles;
static void on_usr1(int sig)
{
    (void)sig;
    noise_toggles++;
}

static void switch_noise(radio_app_t *a, int64_t now)
{
    const sig_atomic_t toggles = noise_toggles; /* read once: a signal may come meanwhile */
    if (toggles == a->noise_seen || !(a->noise.p > 0))
        return;
    if ((toggles - a->noise_seen) % 2)
        a->noise.on = !a->noise.on;
    a->noise_seen = toggles;
    fprintf(stderr, "radio: line noise %s at utime %lld (p=%g per byte; %lld of %lld bytes corrupted so far)\n",
            a->noise.on ? "on" : "off", (long long)now, a->noise.p, (long long)a->noise.corrupted,
            (long long)a->noise.bytes);
}

static void print_stats(radio_app_t *a)
{
    char line[2048];
    radio_stats_format(&a->core.st, line, sizeof line);
    fprintf(stderr, "radio: stats %s frames_late=%lld", line, (long long)a->frames.late);
    if (a->noise.p > 0)
        fprintf(stderr, " noise_bytes=%lld noise_corrupted=%lld", (long long)a->noise.bytes,
                (long long)a->noise.corrupted);
    if (!a->sim)
        fprintf(stderr, " link_opens=%lld link_losses=%lld bytes_dropped=%lld", (long long)a->link.opens,
                (long long)a->link.losses, (long long)a->link.bytes_dropped);
    fprintf(stderr, "\n");
}

/* Bytes of a push or cycle onto the line (frame 0: the keep-alive cycle). */
static void send_bytes(radio_app_t *a, uint8_t *buf, size_t n, int64_t now, int64_t frame)
{
    if (a->sim) {
        if (n) {
            radio_noise_apply(&a->noise, buf, n);
            xb_radio_packet_t m = {.utime = now, .seq = a->packets_seq++, .frame_utime = frame,
                                   .num_bytes = (int32_t)n, .bytes = (uint8_t *)buf};
            xb_proc_publish(&a->proc, "PACKETS", XB_MSG(radio_packet_t), &m);
        }
    } else {
        serial_cycle(a, buf, n, now);
    }
}

/* Pushes the frame whose commands are complete (if one is), then answers it. */
static void push_if_due(radio_app_t *a)
{
    int64_t now = xb_proc_now(&a->proc);
    int64_t frame = radio_frames_due(&a->frames, now);
    if (frame) {
        size_t n = radio_core_push(&a->core, now, a->cycle_buf);
        send_bytes(a, a->cycle_buf, n, now, frame);
        xb_proc_answered(&a->proc, frame);
    }
    xb_proc_alarm(&a->proc, a->deadline_alarm, radio_frames_deadline(&a->frames));
}

static void on_deadline(void *ctx, int64_t now)
{
    (void)now;
    push_if_due(ctx);
}

static void on_commands(void *ctx, const char *channel, const void *msg, int64_t recv_utime)
{
    (void)recv_utime;
    radio_app_t *a = ctx;
    const xb_robot_cmd_t *m = msg;
    int64_t now = xb_proc_now(&a->proc);
    radio_core_commands(&a->core, channel, m, now);
    radio_frames_command(&a->frames, m->source, m->frame_utime, now);
    push_if_due(a);
}

static void on_lockstep(void *ctx, const char *channel, const void *msg, int64_t recv_utime)
{
    (void)channel, (void)recv_utime;
    radio_app_t *a = ctx;
    radio_frames_lockstep(&a->frames, msg);
    push_if_due(a);
}

static void on_cycle(void *ctx, int64_t now)
{
    radio_app_t *a = ctx;
    switch_noise(a, now);
    size_t n = radio_core_cycle(&a->core, now, a->cycle_buf);
    send_bytes(a, a->cycle_buf, n, now, 0);
    if (a->stats_every > 0 && now >= a->next_stats_utime) {
        print_stats(a);
        a->next_stats_utime = now + (int64_t)(a->stats_every * 1e6);
    }
}

/* §4.1: the thesis pushes the whole team in about 3 ms. */
static void report_airtime(const radio_app_t *a, int baud)
{
    int all = 0;
    for (int i = 0; i < a->cfg.num_owners; i++)
        all += __builtin_popcount(a->cfg.owners[i].ids);
    /* Every robot's motion packet plus one poll (two requests) each cycle. */
    double line = radio_airtime((size_t)(all + 2 * a->cfg.polls_per_cycle) * XB_FRAME_LEN, baud);
    if (line > a->cfg.cycle)
        fprintf(stderr, "radio: warning: a cycle for all %d owned robots takes %.1f ms of line time at %d baud, "
                "more than the %.0f ms cycle\n", all, line * 1e3, baud, a->cfg.cycle * 1e3);
    for (int t = 0; t < RADIO_TEAMS; t++) {
        int robots = 0;
        for (int i = 0; i < a->cfg.num_owners; i++)
            if (a->cfg.owners[i].team == t)
                robots += __builtin_popcount(a->cfg.owners[i].ids);
        if (!robots)
            continue;
        size_t bytes = (size_t)robots * XB_FRAME_LEN;
        fprintf(stderr, "radio: push of %d %s robots = %zu bytes = %.2f ms at %d baud (3 ms needs >= %.0f baud)\n",
                robots, radio_team_name(t), bytes, radio_airtime(bytes, baud) * 1e3, baud,
                (double)bytes * 10.0 / 0.003);
    }
}

typedef struct {
    const char *serial, *tty_raw, *config, *lcm_url;
    int baud;
    bool sim;
    double stats_every, line_noise;
} radio_opts_t;

static int parse_opts(int argc, char **argv, radio_opts_t *o)
{
    static const struct option longopts[] = {
        {"serial", required_argument, 0, 's'},  {"baud", required_argument, 0, 'b'},
        {"sim", no_argument, 0, 'S'},           {"tty-raw", required_argument, 0, 't'},
        {"config", required_argument, 0, 'c'},  {"lcm-url", required_argument, 0, 'l'},
        {"stats-every", required_argument, 0, 'e'}, {"line-noise", required_argument, 0, 'n'},
        {"help", no_argument, 0, 'h'},          XB_PROC_TIME_LONGOPTS,
        {0, 0, 0, 0},
    };
    memset(o, 0, sizeof *o);
    o->baud = 115200;
    int c;
    while ((c = getopt_long(argc, argv, "", longopts, NULL)) != -1) {
        switch (c) {
        case 's': o->serial = optarg; break;
        case 'b':
            if (xb_opt_int("radio", "--baud", optarg, 1, 4000000, &o->baud))
                return 1;
            break;
        case 'S': o->sim = true; break;
        case 't': o->tty_raw = optarg; break;
        case 'c': o->config = optarg; break;
        case 'l': o->lcm_url = optarg; break;
        case 'e':
            if (xb_opt_double("radio", "--stats-every", optarg, 0, 86400, &o->stats_every))
                return 1;
            break;
        case 'n':
            if (xb_opt_double("radio", "--line-noise", optarg, 0, 1, &o->line_noise))
                return 1;
            break;
        case 'h': usage(stdout); exit(0);
        default: {
            int t = xb_proc_time_option(c, optarg);
            if (t > 0)
                break;
            if (t == 0)
                usage(stderr);
            return t < 0 ? 1 : 2;
        }
        }
    }
    int backends = (o->serial != NULL) + (o->tty_raw != NULL) + o->sim;
    if (optind != argc || backends != 1 || o->baud <= 0) {
        fprintf(stderr, "radio: give exactly one of --serial PORT, --sim, --tty-raw PATH (and a positive --baud)\n");
        usage(stderr);
        return 2;
    }
    if (o->line_noise > 0 && !o->sim) {
        fprintf(stderr, "radio: --line-noise is for the simulator link (--sim); a serial line has pty-relay\n");
        return 2;
    }
    return 0;
}

static int setup(radio_app_t *a, const radio_opts_t *o)
{
    char path[1024], err[512];
    if (!o->config)
        snprintf(path, sizeof path, "%s/radio.cfg", xb_config_dir());
    if (radio_config_load(o->config ? o->config : path, &a->cfg, err, sizeof err)) {
        fprintf(stderr, "radio: %s\n", err);
        return -1;
    }
    a->sim = o->sim;
    a->stats_every = o->stats_every;
    radio_noise_init(&a->noise, o->line_noise, (uint64_t)xb_now_utime());
    if (o->line_noise > 0)
        signal(SIGUSR1, on_usr1);
    radio_core_init(&a->core, &a->cfg, on_report, a);
    if (!a->sim) {
        radio_core_set_line(&a->core, o->baud);
        radio_link_init(&a->link, o->serial ? RADIO_LINK_SERIAL : RADIO_LINK_TTY_RAW, o->serial ? o->serial : o->tty_raw,
                        o->baud);
        if (radio_link_open(&a->link, xb_now_utime())) {
            fprintf(stderr, "radio: %s\n", a->link.last_error);
            return -1;
        }
        a->link_was_up = true;
        report_airtime(a, o->baud);
    }
    if (xb_proc_init(&a->proc, "radio", o->lcm_url))
        return -1;
    radio_frames_init(&a->frames, xb_proc_lockstep(&a->proc), a->cfg.frame_deadline, a->cfg.max_age);
    if (xb_proc_subscribe(&a->proc, "COMMANDS_.*", XB_MSG(robot_cmd_t), on_commands, a) ||
        (a->sim && xb_proc_subscribe(&a->proc, "PACKETS_REPLY", XB_MSG(radio_packet_t), on_reply, a)) ||
        (xb_proc_lockstep(&a->proc) && xb_proc_subscribe(&a->proc, "LOCKSTEP", XB_MSG(lockstep_t), on_lockstep, a)))
        return -1;
    xb_proc_lockstep_join(&a->proc, "COMMANDS_.*", a->sim ? "PACKETS" : "");
    a->deadline_alarm = xb_proc_add_alarm(&a->proc, on_deadline, a);
    return xb_proc_add_timer(&a->proc, a->cfg.cycle, on_cycle, a) < 0 || a->deadline_alarm < 0 ? -1 : 0;
}

int main(int argc, char **argv)
{
    radio_opts_t o;
    int bad = parse_opts(argc, argv, &o);
    if (bad)
        return bad;
    static radio_app_t app;
    if (setup(&app, &o))
        return 1;
    int rc = xb_proc_run(&app.proc);
    print_stats(&app);
    if (!app.sim)
        radio_link_close(&app.link);
    xb_proc_destroy(&app.proc);
    return rc ? 1 : 0;
}
