/* The radio's serial line: a real port through libserialport, or (tests
 * only) a tty opened with termios (radio_tty.h).  When the port disappears
 * or fails, the link closes and reopens with exponential back-off
 * (50 ms doubling to 400 ms), so it is back within 0.5 s of the port; the
 * caller's command state is untouched by all of this. */
#ifndef RADIO_LINK_H
#define RADIO_LINK_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <sys/types.h>

enum radio_link_kind { RADIO_LINK_SERIAL = 0, RADIO_LINK_TTY_RAW = 1 };

struct sp_port;

typedef struct {
    int kind;
    char path[200];
    int baud;
    struct sp_port *port; /* RADIO_LINK_SERIAL */
    int fd;               /* -1 while down */
    int64_t next_try_utime, down_since_utime;
    double backoff;       /* s */
    int64_t opens, losses, short_writes, bytes_dropped;
    double last_outage;   /* s from loss to reopen */
    char last_error[512];
} radio_link_t;

void radio_link_init(radio_link_t *l, int kind, const char *path, int baud);

/* First open: 0, or -1 with the reason in l->last_error. */
int radio_link_open(radio_link_t *l, int64_t now);
void radio_link_close(radio_link_t *l);

/* True when the line is up; while down, tries to reopen once the back-off
 * has passed (returns true if that worked). */
bool radio_link_ensure(radio_link_t *l, int64_t now);

/* What is waiting on the line, up to cap; 0 if nothing or down.  A failure
 * takes the link down (reason in last_error). */
ssize_t radio_link_read(radio_link_t *l, uint8_t *buf, size_t cap, int64_t now);

/* Writes n bytes within timeout_ms; unsent bytes are counted as dropped.
 * Returns bytes written; a failure takes the link down. */
size_t radio_link_write(radio_link_t *l, const uint8_t *buf, size_t n, int timeout_ms, int64_t now);
#endif
