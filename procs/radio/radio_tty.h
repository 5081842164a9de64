/* A tty opened with termios directly: raw 8N1, no modem control, non-blocking.
 * This is the test-only way onto a Linux pty (socat, the test relay), which
 * libserialport 0.1.1 refuses: it looks the port up in /sys and asks for
 * modem-control bits a pty lacks.  Real serial ports go through
 * libserialport (radio_link.c); the robot stand-in uses this for its end. */
#ifndef RADIO_TTY_H
#define RADIO_TTY_H
#include <stddef.h>
#include <sys/types.h>

/* Returns the fd, or -1 with a one-line reason naming path in err. */
int radio_tty_open(const char *path, int baud, char *err, size_t errlen);

/* Reads what is waiting (up to cap).  Returns the count (0: nothing), or -1
 * when the line is gone (hang-up, EOF or an error). */
ssize_t radio_fd_read(int fd, void *buf, size_t cap);

/* Writes all n bytes, waiting for the line at most timeout_ms in all.
 * Returns bytes written (short on timeout), or -1 when the line is gone. */
ssize_t radio_fd_write(int fd, const void *buf, size_t n, int timeout_ms);

/* True when poll() reports a hang-up or error on fd. */
int radio_fd_hung_up(int fd);
#endif
