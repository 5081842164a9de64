/* The radio's logic, free of I/O (§3.5.1, §4.1): commands from agent
 * channels in (ownership checked), framed bytes out — a frame's push as soon
 * as its commands are complete (radio_frames.h), and the periodic keep-alive
 * cycle for whatever no push carried (push mode: motion packets that changed
 * first, then the one-shot commands, the rest as the line allows, then the
 * round-robin status polls) — reply bytes in (deframed and decoded exactly as
 * on the serial line), robot_status_t out.  A velocity older than max_age is
 * never pushed: STOP instead.  Times are passed in by the caller (µs, the
 * set's clock); nothing here reads a clock. */
#ifndef RADIO_CORE_H
#define RADIO_CORE_H
#include <stddef.h>
#include <stdint.h>

#include "radio_config.h"
#include "radio_robot.h"
#include "xb_robot_cmd_t.h"
#include "xb_robot_status_t.h"

#define RADIO_CYCLE_MAX_PACKETS 512
#define RADIO_CYCLE_MAX_BYTES (RADIO_CYCLE_MAX_PACKETS * XB_FRAME_LEN)
#define RADIO_CODES (XB_CMD_LAST_MASTER + 1)

typedef struct {
    int64_t cycles, pushes, bytes_out, packets_out, max_cycle_bytes;
    int64_t sent[RADIO_CODES];  /* packets per command code */
    int64_t acked[RADIO_CODES]; /* ACKs per command code */
    int64_t nacked;             /* ACKs saying "not accepted" */
    int64_t ack_lost;           /* one-shot messages given up after the retries */
    int64_t resent;             /* one-shot emissions after the first */
    int64_t refused;            /* commands refused by the ownership table */
    int64_t invalid;            /* commands with values the wire cannot hold */
    int64_t clamped;            /* commands with values beyond the robot's limits, clamped (radio_limits.h) */
    int64_t timeouts;           /* robots stopped because their agent went quiet (max_age, command_timeout) */
    int64_t polls, status_out, replies, replies_bad, unexpected;
    int64_t deferred;           /* packets left for a later push: the line was full (or the cycle buffer) */
    int64_t path_restarts;      /* paths resent because the firmware watchdog had stopped them */
    int64_t poses_stale;        /* tracked poses not sent: older than a POSE can say (255 ms) */
} radio_stats_t;

/* Report sink: count bad-input events described by msg (0: a notice, not bad input). */
typedef void (*radio_report_fn)(void *ctx, int count, const char *msg);

typedef struct {
    const radio_config_t *cfg;
    radio_robot_t robot[RADIO_ROBOTS];
    int poll_next;
    xb_deframer_t rx;
    xb_assembler_t rx_asm;
    uint32_t rx_rejected_seen;
    int64_t status_seq;
    radio_stats_t st;
    radio_report_fn report;
    void *report_ctx;
    int64_t line_bps;           /* bytes per second the line carries, 0 = no limit (PACKETS) */
    int64_t line_free_utime;    /* when what was written has left the line */
    int64_t last_poll_utime;
} radio_core_t;

void radio_core_init(radio_core_t *c, const radio_config_t *cfg, radio_report_fn report, void *ctx);

/* One robot_cmd_t received on channel at now.  Values beyond the robot's
 * limits (cfg->limits) are clamped and counted; returns the commands refused
 * (ownership or values), each reported. */
int radio_core_commands(radio_core_t *c, const char *channel, const xb_robot_cmd_t *m, int64_t now);

/* The keep-alive cycle at now into buf (RADIO_CYCLE_MAX_BYTES): what no
 * push carried (motion commanded since, or unsent for a cycle; due one-shots;
 * keep-alives; polls).  Returns the byte count (a multiple of XB_FRAME_LEN). */
size_t radio_core_cycle(radio_core_t *c, int64_t now, uint8_t *buf);
/* A frame's push at now: the motion commanded since the last push (changed
 * first), due one-shots, keep-alives and polls as the line allows. */
size_t radio_core_push(radio_core_t *c, int64_t now, uint8_t *buf);
/* A serial line of baud (8N1): pushes keep within what it carries per cycle. */
void radio_core_set_line(radio_core_t *c, int baud);

/* Reply bytes from the line.  Writes up to max decoded statuses to out and
 * returns how many. */
int radio_core_rx(radio_core_t *c, const uint8_t *bytes, size_t n, int64_t now, xb_robot_status_t *out, int max);

/* Reports count bad-input events through the report sink. */
void radio_core_report(radio_core_t *c, int count, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* The line was reopened: a half-received reply is gone. */
void radio_core_link_reset(radio_core_t *c);

/* Line time of n bytes at baud (8N1: 10 bits a byte), seconds. */
double radio_airtime(size_t bytes, int baud);

/* One line "key=value ..." of the counters, for logs and tests. */
void radio_stats_format(const radio_stats_t *s, char *buf, size_t len);
#endif
