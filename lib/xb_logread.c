/* The checked LCM log reader (xb_logread.h). */
#define _FILE_OFFSET_BITS 64
#include "xb_logread.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* A header, the shortest channel and no data. */
#define MIN_EVENT (XB_LOG_HEADER + 1)
#define SCAN_CHUNK 65536
#define XB_LOG_RESTART_NUM 100

static int64_t be64(const uint8_t *p)
{
    uint64_t v = 0;
    for (int i = 0; i < 8; i++)
        v = v << 8 | p[i];
    return (int64_t)v;
}

static uint32_t be32(const uint8_t *p) { return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3]; }

static int read_at(xb_logread_t *r, int64_t at, void *dst, size_t n)
{
    if (at < 0 || at + (int64_t)n > r->size || fseeko(r->f, at, SEEK_SET) != 0)
        return -1;
    return fread(dst, 1, n, r->f) == n ? 0 : -1;
}

/* Offset of the first sync word starting in [from, limit), or -1. */
static int64_t find_sync(xb_logread_t *r, int64_t from, int64_t limit)
{
    uint8_t chunk[SCAN_CHUNK];
    if (limit > r->size - 3)
        limit = r->size - 3;
    for (int64_t at = from; at < limit; at += SCAN_CHUNK - 3) {
        size_t n = (size_t)(r->size - at < SCAN_CHUNK ? r->size - at : SCAN_CHUNK);
        if (read_at(r, at, chunk, n))
            return -1;
        for (size_t i = 0; i + 4 <= n && at + (int64_t)i < limit; i++)
            if (chunk[i] == 0xED && be32(chunk + i) == XB_LOG_SYNC)
                return at + (int64_t)i;
        if ((int64_t)n < SCAN_CHUNK)
            break;
    }
    return -1;
}

int xb_logread_open(xb_logread_t *r, const char *path, char *err, size_t errlen)
{
    memset(r, 0, sizeof *r);
    struct stat st;
    r->f = fopen(path, "rb");
    if (!r->f || fstat(fileno(r->f), &st) != 0 || !S_ISREG(st.st_mode)) {
        snprintf(err, errlen, "cannot read log %s: %s", path, r->f ? "not a regular file" : strerror(errno));
        if (r->f)
            fclose(r->f);
        r->f = NULL;
        return -1;
    }
    r->size = (int64_t)st.st_size;
    return 0;
}

void xb_logread_close(xb_logread_t *r)
{
    if (r->f)
        fclose(r->f);
    free(r->buf);
    r->f = NULL;
    r->buf = NULL;
}

static void note_damage(xb_logread_t *r, int64_t at, const char *what)
{
    if (!r->in_damage) {
        r->in_damage = true;
        r->damage_start = at;
        r->damaged++;
        if (!r->first_damage[0])
            snprintf(r->first_damage, sizeof r->first_damage, "at byte %lld: %s", (long long)at, what);
    }
}

/* The damage before a good event ends: how much was lost. */
static void close_damage(xb_logread_t *r, int64_t end, const int64_t *next_eventnum)
{
    if (!r->in_damage)
        return;
    int64_t bytes = end - r->damage_start;
    int64_t lost = 1;
    /* Event numbers around the damage give the count when the bytes could hold that many. */
    if (next_eventnum && r->have_last && *next_eventnum > r->last_eventnum &&
        *next_eventnum - r->last_eventnum - 1 <= bytes / MIN_EVENT + 1)
        lost = *next_eventnum - r->last_eventnum - 1;
    else if (!next_eventnum && bytes == 0)
        lost = 0;
    r->bytes_lost += bytes;
    r->events_lost += lost;
    r->in_damage = false;
}

static bool channel_ok(const uint8_t *c, int32_t n)
{
    for (int32_t i = 0; i < n; i++)
        if (c[i] < 0x21 || c[i] > 0x7e)
            return false;
    return true;
}

static int grow(xb_logread_t *r, size_t n)
{
    if (n <= r->cap)
        return 0;
    uint8_t *b = realloc(r->buf, n);
    if (!b)
        return -1;
    r->buf = b;
    r->cap = n;
    return 0;
}

/* The end of the file, or the next sync word (its beginning, if the file
 * ends inside it) at end. */
static bool sync_follows(xb_logread_t *r, int64_t end)
{
    static const uint8_t sync[4] = {0xED, 0xA1, 0xDA, 0x01};
    uint8_t next[4];
    size_t n = r->size - end < 4 ? (size_t)(r->size - end) : 4;
    return n == 0 || (read_at(r, end, next, n) == 0 && memcmp(next, sync, n) == 0);
}

/* Skips to the next sync word after r->pos; false at the end of the file. */
static bool resync(xb_logread_t *r, const char *what)
{
    note_damage(r, r->pos, what);
    int64_t q = find_sync(r, r->pos + 1, r->size);
    r->pos = q < 0 ? r->size : q;
    return q >= 0;
}

int xb_logread_next(xb_logread_t *r, xb_log_event_t *ev)
{
    uint8_t h[XB_LOG_HEADER];
    while (r->pos < r->size) {
        if (r->size - r->pos < XB_LOG_HEADER) {
            note_damage(r, r->pos, "cut-off event header at the end");
            break;
        }
        if (read_at(r, r->pos, h, sizeof h))
            return -1;
        if (be32(h) != XB_LOG_SYNC) {
            resync(r, "no sync word");
            continue;
        }
        int64_t cl = (int32_t)be32(h + 20), dl = (int32_t)be32(h + 24);
        int64_t end = r->pos + XB_LOG_HEADER + cl + dl;
        if (cl < 1 || cl > XB_LOG_MAX_CHANNEL || dl < 0 || dl > XB_LOG_MAX_DATA || end > r->size) {
            resync(r, end > r->size && cl >= 1 && dl >= 0 ? "event longer than the rest of the file"
                                                          : "impossible channel or data length");
            continue;
        }
        /* Only an event that the next sync word (or the end) confirms: a
         * length changed by damage would otherwise hand out shifted bytes. */
        if (!sync_follows(r, end)) {
            resync(r, "event lengths do not meet the next event");
            continue;
        }
        if (grow(r, (size_t)dl + 1) || read_at(r, r->pos + XB_LOG_HEADER, r->channel, (size_t)cl) ||
            read_at(r, r->pos + XB_LOG_HEADER + cl, r->buf, (size_t)dl))
            return -1;
        if (!channel_ok((const uint8_t *)r->channel, (int32_t)cl)) {
            resync(r, "channel name not printable");
            continue;
        }
        r->channel[cl] = 0;
        int64_t num = be64(h + 4), ts = be64(h + 12);
        bool was_damaged = r->in_damage;
        close_damage(r, r->pos, &num);
        /* a logger appending again numbers from 0; a damaged number is no restart */
        if (r->have_last && num <= r->last_eventnum && num < XB_LOG_RESTART_NUM) {
            r->restarts++;
            was_damaged = true;
        }
        if (was_damaged && r->have_last && ts - r->last_timestamp > r->max_restart_gap_us)
            r->max_restart_gap_us = ts - r->last_timestamp;
        *ev = (xb_log_event_t){num, ts, r->channel, r->buf, (int32_t)dl, r->pos};
        r->have_last = true;
        r->last_eventnum = num;
        r->last_timestamp = ts;
        r->events++;
        r->pos = end;
        return 1;
    }
    r->pos = r->size;
    close_damage(r, r->size, NULL);
    return 0;
}

bool xb_logread_lost(const xb_logread_t *r) { return r->events_lost > 0 || r->bytes_lost > 0; }

void xb_logread_summary(const xb_logread_t *r, char *out, size_t len)
{
    int n = snprintf(out, len, "%lld events", (long long)r->events);
    if (r->damaged && n >= 0 && (size_t)n < len)
        n += snprintf(out + n, len - (size_t)n, "; %lld damaged region%s (first %s), %lld event%s and %lld bytes lost",
                      (long long)r->damaged, r->damaged == 1 ? "" : "s", r->first_damage, (long long)r->events_lost,
                      r->events_lost == 1 ? "" : "s", (long long)r->bytes_lost);
    if (r->restarts && n >= 0 && (size_t)n < len)
        snprintf(out + n, len - (size_t)n, "; %lld logger restart%s", (long long)r->restarts,
                 r->restarts == 1 ? "" : "s");
    if (r->max_restart_gap_us >= 100000 && n >= 0 && (size_t)n < len) { /* a pause worth saying */
        size_t m = strlen(out);
        snprintf(out + m, len - m, " (largest time gap %.3f s)", (double)r->max_restart_gap_us * 1e-6);
    }
}
