/* The harness every process shares (DESIGN.md §7, §8): one LCM handle, an
 * event loop over the LCM file descriptor and timers, clean exit on
 * SIGINT/SIGTERM, counters for bad input and sequence gaps, the PROC_STATUS
 * report once a second — all on the process set's clock: the wall clock, or
 * with XB_CLOCK=sim the simulator's CLOCK (xb_proc_clock.c).  With
 * XB_LOCKSTEP=1 the process takes part in the lockstep protocol
 * (xb_proc_lockstep.c), and it can record the inputs it consumed for an exact
 * replay (xb_proc_inputs.c).  docs/DEVELOPING.md "Stage 2 contracts" is the
 * contract.  Host only; C11, usable from C++. */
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
#define XB_QUEUE_DEFAULT 1000 /* messages a subscription holds before LCM drops (LCM's own: 30) */
#define XB_SEQ_MAX_GAP 1000000 /* a larger seq jump is not counted as missed messages */

typedef void (*xb_timer_fn)(void *ctx, int64_t now_utime);

/* A periodic timer (period_us > 0) or a one-shot alarm (period_us = 0,
 * armed by xb_proc_alarm).  next_utime is on the timer clock: CLOCK_MONOTONIC
 * with the wall clock, the set's clock otherwise. */
typedef struct {
    int64_t period_us;
    int64_t next_utime;
    bool armed;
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
    bool internal; /* the harness's own (CLOCK): not in the input rate */
    bool record;   /* consumed messages go into INPUTS (xb_proc_record_inputs) */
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

enum xb_clock_mode {
    XB_CLOCK_WALL = 0, /* CLOCK_REALTIME; timers on CLOCK_MONOTONIC */
    XB_CLOCK_SIM,      /* follows CLOCK (XB_CLOCK=sim, --clock sim) */
    XB_CLOCK_SOURCE    /* this process is the clock (the simulator: xb_proc_drive_clock) */
};

/* The set's clock as this process sees it (xb_proc_clock.c). */
typedef struct {
    int mode;              /* enum xb_clock_mode */
    bool have;             /* a CLOCK arrived (SIM) or was driven (SOURCE) */
    int64_t utime;         /* the newest CLOCK's time */
    int64_t mono;          /* CLOCK_MONOTONIC when it arrived */
    int64_t seq;           /* its seq: a smaller one is a restarted simulator */
    double speed;          /* its speed: > 0 and not lockstep lets the time run on between CLOCKs */
    bool lockstep, paused;
    int64_t floor;         /* xb_proc_now never goes back */
    int64_t restarts;      /* CLOCK started again (simulator restarted) */
} xb_set_clock_t;

/* Lockstep participation (xb_proc_lockstep.c). */
typedef struct {
    bool on;               /* XB_LOCKSTEP=1 or --lockstep */
    bool declared;         /* xb_proc_lockstep_join called: answers frames */
    char answers[64];      /* channel whose frames it answers, "" = observer */
    char publishes[128];   /* what its answers publish */
    int64_t seq;
    int64_t joins;         /* JOIN messages sent */
    int64_t tick_due;      /* a lockstep CLOCK's time: TICK once its timers ran, 0 = none */
} xb_proc_lockstep_t;

/* Consumed-input record (xb_proc_inputs.c). */
#define XB_INPUTS_MAX 256
typedef struct {
    char channel[48];
    int64_t hash;
} xb_input_ref_t;

struct xb_proc {
    char name[64];
    lcm_t *lcm;
    int64_t messages_in, messages_out, bad_input, seq_gaps;
    char last_error[256];
    /* handler time statistics over the current status window */
    double busy_sum, busy_max;
    int64_t window_in, status_seq;
    int64_t last_status_utime;
    xb_timer_t timers[XB_MAX_TIMERS];
    int num_timers;
    int status_timer;     /* index of the PROC_STATUS timer */
    int extra_fd;         /* one more descriptor to watch (stdin, a serial port), -1 = none */
    xb_fd_fn extra_fn;
    void *extra_ctx;
    xb_proc_sub_t subs[XB_MAX_SUBS];
    int num_subs;
    xb_seq_key_t seqs[XB_MAX_SEQ_KEYS];
    int num_seqs, next_seq_evict;
    int64_t max_skew_us;  /* reject messages whose utime is further from xb_proc_now (0 = off);
                           * default $XB_MAX_SKEW s, else 2 s on the sim clock, off on the wall clock */
    struct xb_auth *auth; /* team keys (XB_AUTH_KEYS=DIR, lib/xb_auth.h): sign and check commands; NULL = off */
    xb_set_clock_t clock;
    xb_proc_lockstep_t ls;
    bool started;         /* the loop ran once (JOIN sent) */
    xb_input_ref_t *inputs; /* XB_INPUTS_MAX entries once recording */
    int num_inputs;
    int64_t inputs_seq;
};

int64_t xb_now_utime(void);

/* Opens LCM on url (NULL = LCM_DEFAULT_URL), installs signal handlers, and
 * takes the clock (XB_CLOCK=wall|sim) and lockstep (XB_LOCKSTEP=1) settings
 * from the environment; with XB_AUTH_KEYS=DIR loads the team keys
 * (lib/xb_auth.h): every robot_cmd_t / action_cmd_t published on a keyed
 * COMMANDS_ / ACTIONS_ channel is then signed, and one received there
 * unsigned, wrongly signed, outside the time window or replayed is counted
 * as bad input and dropped.  Returns 0, or -1 after printing a one-line
 * error. */
int xb_proc_init(xb_proc_t *p, const char *name, const char *lcm_url);
/* Publishes LEAVE (lockstep), releases the subscriptions and LCM. */
void xb_proc_destroy(xb_proc_t *p);

/* Options every process accepts: "--clock wall|sim" and "--lockstep" set
 * XB_CLOCK / XB_LOCKSTEP for the xb_proc_init that follows.  Put
 * XB_PROC_TIME_LONGOPTS in the getopt_long table and call
 * xb_proc_time_option(c, optarg) in the default branch: 1 = handled,
 * 0 = not one of these, -1 = bad value (message printed). */
#define XB_OPT_CLOCK 0x7f01
#define XB_OPT_LOCKSTEP 0x7f02
#define XB_PROC_TIME_LONGOPTS {"clock", required_argument, 0, XB_OPT_CLOCK}, {"lockstep", no_argument, 0, XB_OPT_LOCKSTEP}
#define XB_PROC_TIME_USAGE                                                                                   \
    "  --clock wall|sim     the set's clock: wall, or the simulator's CLOCK (default $XB_CLOCK, else wall)\n" \
    "  --lockstep           answer frames for sim --lockstep (default: $XB_LOCKSTEP=1)\n"
int xb_proc_time_option(int c, const char *arg);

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
/* Queue of the latest subscription (default XB_QUEUE_DEFAULT): 1-2 for
 * frames, so the newest wins. */
void xb_proc_queue_capacity(xb_proc_t *p, int n);
/* Encodes msg (a const xb_<type> *) and publishes it; counts it in messages_out. */
int xb_proc_publish(xb_proc_t *p, const char *channel, const xb_msg_type_t *type, const void *msg);
/* Publishes bytes encoded elsewhere (the C++ bindings); counts them.  With
 * keys on, a robot_cmd_t / action_cmd_t on a keyed channel is signed first. */
int xb_proc_publish_raw(xb_proc_t *p, const char *channel, const void *data, int len);

/* ---- time (xb_proc_clock.c) ---- */

/* The process set's clock, microseconds since the epoch: the wall clock, or
 * the simulator's CLOCK (0 until the first CLOCK arrives).  Between CLOCKs of
 * a real-time simulator it runs on with the wall clock times CLOCK.speed, at
 * most 25 ms beyond the newest CLOCK; in lockstep it moves only with CLOCK.
 * It never goes back (a restarted simulator re-phases the timers). */
int64_t xb_proc_now(const xb_proc_t *p);
/* True once the set's clock runs (always with the wall clock). */
bool xb_proc_clock_running(const xb_proc_t *p);
/* The simulator: this process is the clock; utime is its time now. */
void xb_proc_drive_clock(xb_proc_t *p, int64_t utime);

/* A periodic timer on the set's clock (before the first CLOCK nothing runs).
 * Returns its index (>= 0), or -1 (too many timers, period <= 0). */
int xb_proc_add_timer(xb_proc_t *p, double period_s, xb_timer_fn fn, void *ctx);
/* A one-shot alarm, disarmed until xb_proc_alarm; returns its index or -1. */
int xb_proc_add_alarm(xb_proc_t *p, xb_timer_fn fn, void *ctx);
/* Arms alarm idx to fire once at utime on the set's clock (0 disarms it). */
void xb_proc_alarm(xb_proc_t *p, int idx, int64_t utime);

/* ---- lockstep (xb_proc_lockstep.c; docs/DEVELOPING.md "Lockstep") ---- */

/* This process answers the frames arriving on `answers` (FRAME, DETECTIONS,
 * OBJECTS, COMMANDS_.*) and its answers publish on `publishes` (comma
 * separated).  Call before xb_proc_run; without it a lockstep process joins
 * as an observer (answers nothing, never waited for). */
void xb_proc_lockstep_join(xb_proc_t *p, const char *answers, const char *publishes);
/* Lockstep: this process has published everything frame frame_utime
 * causes.  Call once per input frame, also when it causes nothing. */
void xb_proc_answered(xb_proc_t *p, int64_t frame_utime);
bool xb_proc_lockstep(const xb_proc_t *p);

/* ---- consumed inputs (xb_proc_inputs.c; docs/DEVELOPING.md "Replay") ---- */

/* Messages of the latest subscription are recorded, in the order consumed. */
int xb_proc_record_inputs(xb_proc_t *p);
/* Publishes INPUTS with what was consumed since the last call (if anything). */
void xb_proc_inputs_flush(xb_proc_t *p);
/* FNV-1a 64 of bytes: the identity of a message in INPUTS. */
int64_t xb_input_hash(const void *data, int len);

/* ---- the loop ---- */

/* Calls fn when fd is readable (one descriptor besides LCM; -1 removes it). */
void xb_proc_watch_fd(xb_proc_t *p, int fd, xb_fd_fn fn, void *ctx);
/* One round of the loop: waits for input up to max_wait_us of wall time
 * (-1: until the next timer), handles one message, runs the due timers.
 * Returns 1 if it handled a message, 0 if not, -1 on a failed select. */
int xb_proc_poll(xb_proc_t *p, int64_t max_wait_us);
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
