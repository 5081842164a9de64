/* The harness every process shares (DESIGN.md §7): one LCM handle, an event
 * loop over the LCM file descriptor and periodic timers, clean exit on
 * SIGINT/SIGTERM, counters for bad input and sequence gaps, and the 1 Hz
 * PROC_STATUS report.  Host only; C11, usable from C++. */
#ifndef XB_PROC_H
#define XB_PROC_H
#include <lcm/lcm.h>
#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#include "xb_msg.h"

#define XB_MAX_TIMERS 8
#define XB_MAX_SUBS 16
#define XB_MAX_SEQ_KEYS 64
#define XB_SEQ_MAX_GAP 1000000 /* a larger seq jump is not counted as missed messages */

typedef void (*xb_timer_fn)(void *ctx, int64_t now_utime);

typedef struct {
    int64_t period_us;
    int64_t next_utime;
    xb_timer_fn fn;
    void *ctx;
} xb_timer_t;

typedef void (*xb_fd_fn)(void *ctx, int fd);

/* A decoded message (a const xb_<type> *, freed after the call), or the
 * checked bytes of one for processes that decode with the C++ bindings. */
typedef void (*xb_msg_fn)(void *ctx, const char *channel, const void *msg, int64_t recv_utime);
typedef void (*xb_raw_fn)(void *ctx, const char *channel, const void *data, int len, int64_t recv_utime);

typedef struct xb_proc xb_proc_t;
struct xb_auth;
typedef struct {
    xb_proc_t *proc;
    const xb_msg_type_t *type;
    xb_msg_fn fn;
    xb_raw_fn raw;
    void *ctx;
    lcm_subscription_t *lcm_sub;
} xb_proc_sub_t;

/* Per-channel sequence tracking: counts messages missed between seq values. */
typedef struct {
    int64_t last;
    bool seen;
} xb_seq_t;

/* One sender on one channel ("COMMANDS_YELLOW/actions-YELLOW"). */
typedef struct {
    char key[96];
    xb_seq_t seq;
} xb_seq_key_t;

struct xb_proc {
    char name[64];
    lcm_t *lcm;
    int64_t messages_in, messages_out, bad_input, seq_gaps;
    char last_error[256];
    /* handler time statistics over the current 1 s window */
    double busy_sum, busy_max;
    int64_t window_in, status_seq;
    int64_t last_status_utime;
    xb_timer_t timers[XB_MAX_TIMERS];
    int num_timers;
    int extra_fd;         /* one more descriptor to watch (stdin, a serial port), -1 = none */
    xb_fd_fn extra_fn;
    void *extra_ctx;
    xb_proc_sub_t subs[XB_MAX_SUBS];
    int num_subs;
    xb_seq_key_t seqs[XB_MAX_SEQ_KEYS];
    int num_seqs, next_seq_evict;
    int64_t max_skew_us;  /* reject messages whose utime is further from xb_proc_now (0 = off);
                           * default $XB_MAX_SKEW s, else 2 s on the sim clock, off on the wall clock */
    bool lockstep;        /* publish LOCKSTEP answers (--lockstep, XB_LOCKSTEP=1) */
    struct xb_auth *auth; /* team keys (XB_AUTH_KEYS=DIR, lib/xb_auth.h): sign and check commands; NULL = off */
    int64_t lockstep_seq;
};

int64_t xb_now_utime(void);

/* Opens LCM on url (NULL = LCM_DEFAULT_URL) and installs signal handlers;
 * with XB_AUTH_KEYS=DIR loads the team keys (lib/xb_auth.h): every
 * robot_cmd_t / action_cmd_t published on a keyed COMMANDS_ / ACTIONS_
 * channel is then signed, and one received there unsigned, wrongly signed,
 * outside the time window or replayed is counted as bad input and dropped.
 * Returns 0, or -1 after printing a one-line error. */
int xb_proc_init(xb_proc_t *p, const char *name, const char *lcm_url);
void xb_proc_destroy(xb_proc_t *p);

/* Counts and reports one bad input on stderr and in the next PROC_STATUS. */
void xb_proc_bad_input(xb_proc_t *p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Records one received message on a channel; returns messages missed. */
int64_t xb_proc_seq(xb_proc_t *p, xb_seq_t *s, int64_t seq);

/* Subscribes to CHANNEL (an LCM regex) through the checked decoder: a message
 * that is not a well-formed `type` is counted as bad input with the channel
 * and the reason, and never reaches fn.  Seq gaps are counted per channel
 * and sender.  Returns 0, or -1 (too many subscriptions, LCM refused). */
int xb_proc_subscribe(xb_proc_t *p, const char *channel, const xb_msg_type_t *type, xb_msg_fn fn, void *ctx);
int xb_proc_subscribe_raw(xb_proc_t *p, const char *channel, const xb_msg_type_t *type, xb_raw_fn fn, void *ctx);
/* Queue of the latest subscription: 1-2 for frames, so the newest wins. */
void xb_proc_queue_capacity(xb_proc_t *p, int n);
/* Encodes msg (a const xb_<type> *) and publishes it; counts it in messages_out. */
int xb_proc_publish(xb_proc_t *p, const char *channel, const xb_msg_type_t *type, const void *msg);

/* The process set's clock (docs/DEVELOPING.md "Time"), microseconds. */
int64_t xb_proc_now(const xb_proc_t *p);
/* Lockstep: this process has published everything frame frame_utime causes. */
void xb_proc_answered(xb_proc_t *p, int64_t frame_utime);

int xb_proc_add_timer(xb_proc_t *p, double period_s, xb_timer_fn fn, void *ctx);
/* Calls fn when fd is readable (one descriptor besides LCM; -1 removes it). */
void xb_proc_watch_fd(xb_proc_t *p, int fd, xb_fd_fn fn, void *ctx);
/* Runs until SIGINT/SIGTERM or xb_proc_stop(); returns 0 on a clean stop. */
int xb_proc_run(xb_proc_t *p);
void xb_proc_stop(void);
bool xb_proc_stopping(void);

/* Publishes PROC_STATUS now (the loop also does it once a second). */
void xb_proc_publish_status(xb_proc_t *p, int64_t now_utime);

#ifdef __cplusplus
}
#endif
#endif
