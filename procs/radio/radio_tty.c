#include "radio_tty.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

static int speed_of(int baud, speed_t *s)
{
    static const struct { int baud; speed_t s; } map[] = {
        {9600, B9600}, {19200, B19200}, {38400, B38400}, {57600, B57600}, {115200, B115200},
        {230400, B230400}, {460800, B460800}, {500000, B500000}, {921600, B921600}, {1000000, B1000000},
    };
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (map[i].baud == baud) {
            *s = map[i].s;
            return 0;
        }
    return -1;
}

int radio_tty_open(const char *path, int baud, char *err, size_t errlen)
{
    speed_t speed;
    if (speed_of(baud, &speed)) {
        snprintf(err, errlen, "%s: unsupported baud rate %d", path, baud);
        return -1;
    }
    int fd = open(path, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    struct termios t;
    if (tcgetattr(fd, &t)) {
        snprintf(err, errlen, "%s: not a tty: %s", path, strerror(errno));
        close(fd);
        return -1;
    }
    cfmakeraw(&t);
    t.c_cflag |= CLOCAL | CREAD;
    t.c_cflag &= ~(tcflag_t)(CSTOPB | CRTSCTS);
    t.c_cc[VMIN] = 0;
    t.c_cc[VTIME] = 0;
    cfsetispeed(&t, speed);
    cfsetospeed(&t, speed);
    if (tcsetattr(fd, TCSANOW, &t)) {
        snprintf(err, errlen, "%s: cannot set raw mode: %s", path, strerror(errno));
        close(fd);
        return -1;
    }
    tcflush(fd, TCIOFLUSH);
    return fd;
}

int radio_fd_hung_up(int fd)
{
    struct pollfd p = {.fd = fd, .events = POLLIN};
    return poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL));
}

ssize_t radio_fd_read(int fd, void *buf, size_t cap)
{
    size_t got = 0;
    while (got < cap) {
        ssize_t k = read(fd, (char *)buf + got, cap - got);
        if (k > 0) {
            got += (size_t)k;
            continue;
        }
        if (k < 0 && errno == EINTR)
            continue;
        /* Raw mode with VMIN = VTIME = 0 reads 0 when nothing is waiting. */
        if (k == 0 || errno == EAGAIN || errno == EWOULDBLOCK)
            break;
        return -1; /* EIO: the other end of the line is gone */
    }
    if (got == 0 && radio_fd_hung_up(fd))
        return -1;
    return (ssize_t)got;
}

static long long mono_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (long long)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

ssize_t radio_fd_write(int fd, const void *buf, size_t n, int timeout_ms)
{
    size_t done = 0;
    long long deadline = mono_ms() + timeout_ms;
    while (done < n) {
        ssize_t k = write(fd, (const char *)buf + done, n - done);
        if (k > 0) {
            done += (size_t)k;
            continue;
        }
        if (k < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)
            return -1;
        long long left = deadline - mono_ms();
        if (left <= 0)
            break;
        struct pollfd p = {.fd = fd, .events = POLLOUT};
        if (poll(&p, 1, (int)left) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)))
            return -1;
    }
    return (ssize_t)done;
}
