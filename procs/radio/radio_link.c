#include "radio_link.h"

#include <libserialport.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "radio_tty.h"

#define BACKOFF_MIN 0.05
#define BACKOFF_MAX 0.4

void radio_link_init(radio_link_t *l, int kind, const char *path, int baud)
{
    memset(l, 0, sizeof *l);
    l->kind = kind;
    snprintf(l->path, sizeof l->path, "%s", path);
    l->baud = baud;
    l->fd = -1;
    l->backoff = BACKOFF_MIN;
}

static int sp_fail(radio_link_t *l, const char *what)
{
    char *msg = sp_last_error_message();
    snprintf(l->last_error, sizeof l->last_error, "%s: %s: %s", l->path, what, msg ? msg : "failed");
    sp_free_error_message(msg);
    if (l->port) {
        sp_close(l->port);
        sp_free_port(l->port);
        l->port = NULL;
    }
    return -1;
}

static int open_serial(radio_link_t *l)
{
    if (sp_get_port_by_name(l->path, &l->port) != SP_OK) {
        /* libserialport finds ports through /sys: a missing device or a pty lands here. */
        snprintf(l->last_error, sizeof l->last_error,
                 "%s: no such serial port (libserialport does not know it; a pty needs --tty-raw)", l->path);
        l->port = NULL;
        return -1;
    }
    if (sp_open(l->port, SP_MODE_READ_WRITE) != SP_OK)
        return sp_fail(l, "cannot open");
    if (sp_set_baudrate(l->port, l->baud) != SP_OK || sp_set_bits(l->port, 8) != SP_OK ||
        sp_set_parity(l->port, SP_PARITY_NONE) != SP_OK || sp_set_stopbits(l->port, 1) != SP_OK ||
        sp_set_flowcontrol(l->port, SP_FLOWCONTROL_NONE) != SP_OK)
        return sp_fail(l, "cannot configure 8N1 without flow control");
    if (sp_get_port_handle(l->port, &l->fd) != SP_OK)
        return sp_fail(l, "no file descriptor");
    return 0;
}

static int open_line(radio_link_t *l)
{
    if (l->kind == RADIO_LINK_SERIAL)
        return open_serial(l);
    l->fd = radio_tty_open(l->path, l->baud, l->last_error, sizeof l->last_error);
    return l->fd < 0 ? -1 : 0;
}

int radio_link_open(radio_link_t *l, int64_t now)
{
    if (open_line(l)) {
        l->fd = -1;
        return -1;
    }
    l->opens++;
    l->backoff = BACKOFF_MIN;
    if (l->down_since_utime)
        l->last_outage = (double)(now - l->down_since_utime) * 1e-6;
    l->down_since_utime = 0;
    return 0;
}

void radio_link_close(radio_link_t *l)
{
    if (l->port) {
        sp_close(l->port);
        sp_free_port(l->port);
        l->port = NULL;
    } else if (l->fd >= 0) {
        close(l->fd);
    }
    l->fd = -1;
}

static void lose(radio_link_t *l, int64_t now, const char *why)
{
    snprintf(l->last_error, sizeof l->last_error, "%s: line lost (%s)", l->path, why);
    radio_link_close(l);
    l->losses++;
    l->down_since_utime = now;
    l->backoff = BACKOFF_MIN;
    l->next_try_utime = now + (int64_t)(l->backoff * 1e6);
}

bool radio_link_ensure(radio_link_t *l, int64_t now)
{
    if (l->fd >= 0)
        return true;
    if (now < l->next_try_utime)
        return false;
    if (radio_link_open(l, now) == 0)
        return true;
    l->fd = -1;
    l->next_try_utime = now + (int64_t)(l->backoff * 1e6);
    l->backoff = l->backoff * 2 > BACKOFF_MAX ? BACKOFF_MAX : l->backoff * 2;
    return false;
}

ssize_t radio_link_read(radio_link_t *l, uint8_t *buf, size_t cap, int64_t now)
{
    if (l->fd < 0)
        return 0;
    ssize_t k;
    if (l->port) {
        k = sp_nonblocking_read(l->port, buf, cap);
        /* libserialport reads "nothing" from a vanished device: poll tells. */
        if (k == 0 && radio_fd_hung_up(l->fd))
            k = -1;
    } else {
        k = radio_fd_read(l->fd, buf, cap);
    }
    if (k < 0) {
        lose(l, now, "read failed or hung up");
        return 0;
    }
    return k;
}

size_t radio_link_write(radio_link_t *l, const uint8_t *buf, size_t n, int timeout_ms, int64_t now)
{
    if (l->fd < 0) {
        l->bytes_dropped += (int64_t)n;
        return 0;
    }
    ssize_t k = l->port ? sp_blocking_write(l->port, buf, n, (unsigned)timeout_ms)
                        : radio_fd_write(l->fd, buf, n, timeout_ms);
    if (k < 0) {
        lose(l, now, "write failed");
        l->bytes_dropped += (int64_t)n;
        return 0;
    }
    if ((size_t)k < n) {
        l->short_writes++;
        l->bytes_dropped += (int64_t)(n - (size_t)k);
    }
    return (size_t)k;
}
