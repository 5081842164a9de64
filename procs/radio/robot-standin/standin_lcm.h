/* The stand-in's simulator link: instead of a tty, the radio's PACKETS
 * (radio_packet_t, the framed downlink bytes of a cycle) come in over LCM
 * and the robots' reply bytes go out on PACKETS_REPLY, as `sim` does it. */
#ifndef STANDIN_LCM_H
#define STANDIN_LCM_H
#include <lcm/lcm.h>
#include <stddef.h>
#include <stdint.h>

#include "xb_radio_packet_t.h"

typedef struct {
    lcm_t *lcm;
    lcm_subscription_t *sub;
    uint8_t *fifo;      /* where received bytes are appended */
    size_t *fifo_len, fifo_cap;
    int64_t seq, packets_in, dropped, bad;
} standin_lcm_t;

/* 0, or -1 after a one-line error. */
int standin_lcm_open(standin_lcm_t *l, const char *url, uint8_t *fifo, size_t *fifo_len, size_t cap);
/* Handles whatever PACKETS are waiting, without blocking. */
void standin_lcm_poll(standin_lcm_t *l);
void standin_lcm_reply(standin_lcm_t *l, const uint8_t *bytes, size_t n);
void standin_lcm_close(standin_lcm_t *l);
#endif
