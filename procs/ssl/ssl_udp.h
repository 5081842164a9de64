/* UDP sockets of the SSL protocols: multicast receivers and senders (vision,
 * tracked, referee) and unicast ports (simulation protocol).  Addresses are
 * "A.B.C.D:PORT"; a receiver of a multicast group joins it on the interface
 * the kernel routes the group to (in scripts/netns-run: lo).  Every socket is
 * non-blocking.  Host C11. */
#ifndef SSL_UDP_H
#define SSL_UDP_H
#include <netinet/in.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Parses "A.B.C.D:PORT" (port 1..65535); 0, or -1 with the reason in err. */
int ssl_udp_parse(const char *addr, struct sockaddr_in *out, char *err, size_t errlen);

/* Receives on addr: a multicast group is joined, any other address is bound
 * as a unicast port.  Several processes may receive one group (SO_REUSEPORT).
 * Returns the descriptor, or -1 with the reason in err. */
int ssl_udp_open_rx(const char *addr, char *err, size_t errlen);

/* A sender to addr (multicast with loopback on and the given TTL); *dst gets
 * the destination for ssl_udp_send.  -1 with the reason in err. */
int ssl_udp_open_tx(const char *addr, int ttl, struct sockaddr_in *dst, char *err, size_t errlen);

/* One datagram; 0, or -1 (errno set). */
#define SSL_UDP_NONE (-1)
#define SSL_UDP_ERROR (-2)
int ssl_udp_send(int fd, const struct sockaddr_in *dst, const void *data, size_t len);

/* One datagram into buf: its length (0 for an empty one), SSL_UDP_NONE if
 * none is waiting, SSL_UDP_ERROR on a socket error.
 * *truncated is set when the datagram was longer than cap; from (may be
 * NULL) gets the sender. */
long ssl_udp_recv(int fd, void *buf, size_t cap, int *truncated, struct sockaddr_in *from);

#ifdef __cplusplus
}
#endif
#endif
