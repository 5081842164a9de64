/* What the radio knows and owes one robot: the motion command repeated every
 * cycle, and the one-shot commands (path, AUX, timeout STOP) that are sent
 * once when they change and resent until the robot acknowledges them.
 * Pure logic: messages and times in, packets out. */
#ifndef RADIO_ROBOT_H
#define RADIO_ROBOT_H
#include <stdbool.h>
#include <stdint.h>

#include "radio_map.h"

enum radio_slot_state { RADIO_SLOT_IDLE = 0, RADIO_SLOT_DUE, RADIO_SLOT_WAIT };

/* One-shot unit: up to RADIO_MAX_TRACK messages sent together and
 * acknowledged one by one; a retry resends the unacknowledged ones with
 * their original tags. */
typedef struct {
    xb_msg_t msg[RADIO_MAX_TRACK];
    uint8_t tag[RADIO_MAX_TRACK];
    int n;
    uint8_t acked; /* bit i: msg[i] acknowledged */
    int state;     /* radio_slot_state */
    int tries;
    int64_t sent_utime;
} radio_slot_t;

typedef struct {
    uint8_t addr;
    bool known;   /* commanded or heard from: gets status polls */
    bool active;  /* commanded and not timed out */
    int level;    /* last commanded level */
    int64_t last_cmd_utime, last_tx_utime, aux_sent_utime;
    int64_t motion_tx_utime; /* the motion packet last went out */
    bool have_motion, have_aux;
    bool fresh;              /* a motion command arrived since it last went out */
    bool have_sent_motion;
    xb_msg_t motion, want_aux;
    xb_msg_t sent_motion;    /* what the robot last got: "changed" is against it */
    radio_slot_t path, aux, stop;
    uint8_t next_tag;
    bool pose_due;        /* a tracked pose not yet sent (each is sent once) */
    xb_msg_t pose;
    int64_t pose_utime;
    float wheel_speed[3]; /* from the last status page 1 */
} radio_robot_t;

void radio_robot_init(radio_robot_t *r, uint8_t addr);

/* Two messages are the same command when their wire bytes are. */
bool radio_same_wire(const xb_msg_t *a, const xb_msg_t *b);

/* Takes a mapped command received at now. */
void radio_robot_apply(radio_robot_t *r, const radio_want_t *w, int64_t now);

/* Stops commanding the robot: queues an acknowledged STOP. */
void radio_robot_timeout(radio_robot_t *r);

/* Resets the slots whose ACK is overdue: DUE again, or IDLE once the retries
 * are spent.  Returns the messages given up. */
int radio_robot_expire(radio_robot_t *r, int64_t now, double ack_timeout, int retries);

/* Marks the message acknowledged when (code, param) answers a pending
 * one-shot; returns true if it did. */
bool radio_robot_ack(radio_robot_t *r, uint8_t code, uint8_t param);

/* Packets of a due slot (all its messages), marking it WAIT.  Returns the
 * packet count written to out (capacity cap packets), 0 if it does not fit. */
int radio_slot_emit(radio_slot_t *s, radio_robot_t *r, int64_t now, xb_packet_t *out, int cap);

/* The aux slot content to refresh (kicks are events, not state: a refresh
 * never kicks again). */
void radio_robot_refresh_aux(radio_robot_t *r);
#endif
