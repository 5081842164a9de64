#include "standin_lcm.h"

#include <stdio.h>
#include <string.h>
#include <sys/time.h>

#include "xb_msg_types.h"
#include "xb_radio_packet_t.h"

/* Checked decoding (lib/xb_msg.h): a malformed PACKETS message is dropped. */
static void on_packets(const lcm_recv_buf_t *rb, const char *ch, void *ctx)
{
    standin_lcm_t *l = ctx;
    xb_radio_packet_t msg;
    char why[256];
    if (xb_msg_decode(XB_MSG(radio_packet_t), rb->data, (int)rb->data_size, &msg, why, sizeof why) < 0) {
        fprintf(stderr, "robocon-tty: %s: %s\n", ch, why);
        l->bad++;
        return;
    }
    const xb_radio_packet_t *m = &msg;
    size_t n = (size_t)m->num_bytes, room = l->fifo_cap - *l->fifo_len;
    if (n > room) {
        l->dropped += (int64_t)(n - room);
        n = room;
    }
    memcpy(l->fifo + *l->fifo_len, m->bytes, n);
    *l->fifo_len += n;
    l->packets_in++;
    xb_msg_free(XB_MSG(radio_packet_t), &msg);
}

int standin_lcm_open(standin_lcm_t *l, const char *url, uint8_t *fifo, size_t *fifo_len, size_t cap)
{
    memset(l, 0, sizeof *l);
    l->lcm = lcm_create(url);
    if (!l->lcm) {
        fprintf(stderr, "robocon-tty: cannot open LCM at '%s'\n", url ? url : "(LCM_DEFAULT_URL)");
        return -1;
    }
    l->fifo = fifo;
    l->fifo_len = fifo_len;
    l->fifo_cap = cap;
    l->sub = lcm_subscribe(l->lcm, "PACKETS", on_packets, l);
    return 0;
}

void standin_lcm_poll(standin_lcm_t *l)
{
    while (lcm_handle_timeout(l->lcm, 0) > 0) {
    }
}

void standin_lcm_reply(standin_lcm_t *l, const uint8_t *bytes, size_t n)
{
    struct timeval tv;
    gettimeofday(&tv, NULL);
    xb_radio_packet_t m = {.utime = (int64_t)tv.tv_sec * 1000000 + tv.tv_usec, .seq = l->seq++,
                           .num_bytes = (int32_t)n, .bytes = (uint8_t *)bytes};
    xb_radio_packet_t_publish(l->lcm, "PACKETS_REPLY", &m);
}

void standin_lcm_close(standin_lcm_t *l)
{
    if (l->lcm) {
        lcm_unsubscribe(l->lcm, l->sub);
        lcm_destroy(l->lcm);
    }
    l->lcm = NULL;
}
