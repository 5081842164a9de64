/* UDP sockets of the SSL protocols: see ssl_udp.h. */
#include "ssl_udp.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

int ssl_udp_parse(const char *addr, struct sockaddr_in *out, char *err, size_t errlen)
{
    char host[64];
    const char *colon = strrchr(addr, ':');
    size_t hl = colon ? (size_t)(colon - addr) : 0;
    char *end = NULL;
    long port = colon ? strtol(colon + 1, &end, 10) : 0;
    memset(out, 0, sizeof *out);
    out->sin_family = AF_INET;
    if (!colon || hl == 0 || hl >= sizeof host || *end != '\0' || end == colon + 1 || port < 1 || port > 65535) {
        snprintf(err, errlen, "address '%s' is not A.B.C.D:PORT", addr);
        return -1;
    }
    memcpy(host, addr, hl);
    host[hl] = '\0';
    if (inet_pton(AF_INET, host, &out->sin_addr) != 1) {
        snprintf(err, errlen, "address '%s': '%s' is not an IPv4 address", addr, host);
        return -1;
    }
    out->sin_port = htons((uint16_t)port);
    return 0;
}

static int is_multicast(const struct sockaddr_in *a) { return IN_MULTICAST(ntohl(a->sin_addr.s_addr)); }

static int fail(int fd, char *err, size_t errlen, const char *what, const char *addr)
{
    snprintf(err, errlen, "%s %s: %s", what, addr, strerror(errno));
    if (fd >= 0)
        close(fd);
    return -1;
}

int ssl_udp_open_rx(const char *addr, char *err, size_t errlen)
{
    struct sockaddr_in a;
    if (ssl_udp_parse(addr, &a, err, errlen) != 0)
        return -1;
    int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0)
        return fail(fd, err, errlen, "socket for", addr);
    int one = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (is_multicast(&a))
        setsockopt(fd, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one);
    /* A multicast receiver binds the group itself, so it gets that group's
     * datagrams only, not every group's on the same port. */
    if (bind(fd, (struct sockaddr *)&a, sizeof a) != 0)
        return fail(fd, err, errlen, "cannot bind", addr);
    if (is_multicast(&a)) {
        struct ip_mreqn m;
        memset(&m, 0, sizeof m);
        m.imr_multiaddr = a.sin_addr;
        if (setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0)
            return fail(fd, err, errlen, "cannot join multicast group", addr);
    }
    return fd;
}

int ssl_udp_open_tx(const char *addr, int ttl, struct sockaddr_in *dst, char *err, size_t errlen)
{
    if (ssl_udp_parse(addr, dst, err, errlen) != 0)
        return -1;
    int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0)
        return fail(fd, err, errlen, "socket for", addr);
    if (is_multicast(dst)) {
        unsigned char t = (unsigned char)(ttl < 0 ? 0 : ttl > 255 ? 255 : ttl), loop = 1;
        if (setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &t, sizeof t) != 0 ||
            setsockopt(fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop) != 0)
            return fail(fd, err, errlen, "cannot set multicast options for", addr);
    }
    return fd;
}

int ssl_udp_send(int fd, const struct sockaddr_in *dst, const void *data, size_t len)
{
    ssize_t n = sendto(fd, data, len, 0, (const struct sockaddr *)dst, sizeof *dst);
    return n == (ssize_t)len ? 0 : -1;
}

long ssl_udp_recv(int fd, void *buf, size_t cap, int *truncated, struct sockaddr_in *from)
{
    struct sockaddr_in src;
    socklen_t sl = sizeof src;
    /* MSG_TRUNC: the return value is the datagram's real length. */
    ssize_t n = recvfrom(fd, buf, cap, MSG_TRUNC, (struct sockaddr *)&src, &sl);
    if (n < 0)
        return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR ? SSL_UDP_NONE : SSL_UDP_ERROR;
    *truncated = (size_t)n > cap;
    if (from)
        *from = src;
    return *truncated ? (long)cap : (long)n;
}
