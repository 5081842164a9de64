/* The one checked reader of LCM log files, for every log reader of ours
 * (tracker --replay, vision's teach_load, xb-logplay behind scripts/replay,
 * the test helpers; lcm-dump's Java reader follows the same rules).
 *
 * LCM 1.3.1's lcm_eventlog_read_next_event trusts the lengths in an event
 * header: a data length of 0x7fffffff makes it allocate 2 GB and read past
 * the end, and one flipped byte ends the log at the damage.  This reader:
 *  - checks every header against the file: the sync word 0xEDA1DA01, a
 *    channel length of 1..XB_LOG_MAX_CHANNEL printable characters, a data
 *    length of 0..XB_LOG_MAX_DATA that ends inside the file;
 *  - takes an event as good only when the next event's sync word (or the
 *    end of the file) follows it, so no event with a damaged length is
 *    handed out (damage in a sync word costs the event before it too);
 *  - otherwise resynchronises on the next sync word and counts the damaged
 *    region, the bytes skipped and the events lost (from the event numbers
 *    around the damage when they are consistent with its size, else one);
 *  - counts a cut-off last event (a logger killed while writing) as lost.
 * Event format (LCM): sync u32, eventnum i64, timestamp i64, channel length
 * i32, data length i32, channel bytes, data bytes; big-endian.  A logger
 * restarted with --append numbers its events from 0 again: counted in
 * restarts, with the largest jump of the event timestamps across one.
 *
 * A reader reports at the end (xb_logread_summary) and exits non-zero when
 * events_lost or bytes_lost is non-zero.  Host only, C11, no LCM needed. */
#ifndef XB_LOGREAD_H
#define XB_LOGREAD_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

#define XB_LOG_SYNC 0xEDA1DA01u
#define XB_LOG_HEADER 28
#define XB_LOG_MAX_CHANNEL 255
#define XB_LOG_MAX_DATA (64 << 20) /* 64 MB: a 4K RGB frame is 25 MB */

typedef struct {
    int64_t eventnum, timestamp; /* as written by the logger; timestamp in us */
    const char *channel;         /* NUL-terminated, valid until the next call */
    const uint8_t *data;
    int32_t datalen;
    int64_t offset;              /* of the event in the file */
} xb_log_event_t;

typedef struct {
    FILE *f;
    int64_t size, pos;
    int64_t events;       /* good events returned */
    int64_t damaged;      /* damaged regions skipped */
    int64_t events_lost;  /* events estimated lost in them (and a cut-off tail) */
    int64_t bytes_lost;   /* bytes skipped */
    int64_t restarts;     /* event numbers starting again (a logger restarted with --append) */
    int64_t max_restart_gap_us; /* largest timestamp jump across a restart or a damaged region */
    char first_damage[160];     /* where and what, "" if none */
    /* private */
    bool have_last, in_damage;
    int64_t last_eventnum, last_timestamp, damage_start;
    uint8_t *buf;
    size_t cap;
    char channel[XB_LOG_MAX_CHANNEL + 1];
} xb_logread_t;

/* 0, or -1 with "cannot read log FILE: reason" in err. */
int xb_logread_open(xb_logread_t *r, const char *path, char *err, size_t errlen);
/* 1 with the next good event in ev, 0 at the end, -1 on a read error. */
int xb_logread_next(xb_logread_t *r, xb_log_event_t *ev);
void xb_logread_close(xb_logread_t *r);
/* True when anything was lost: the caller's exit status is then non-zero. */
bool xb_logread_lost(const xb_logread_t *r);
/* "N events; 2 damaged regions (first at byte 1234: bad sync word), 3
 * events and 1234 bytes lost; 1 logger restart (gap 2.3 s)". */
void xb_logread_summary(const xb_logread_t *r, char *out, size_t len);

#ifdef __cplusplus
}
#endif
#endif
