/* Retransmission filter for multi-part commands (Lissajous, track element).
 * The master resends a path command whose ACK was lost; executing it again
 * would replay a relative path from where the robot is now.  A command equal
 * in code, tag and content to one of the last four executed within 500 ms is
 * taken as such a resend.  With 2-bit tags this only works if the master
 * resends under the original tags, and a new identical element under a
 * recycled tag within 500 ms looks the same (it is dropped). */
#ifndef RC_RECENT_H
#define RC_RECENT_H
#include <stdbool.h>
#include <stdint.h>

#include "xb_protocol.h"

#define RC_RECENT_PATHS 4 /* one per 2-bit tag */
#define RC_RECENT_MS 500u

typedef struct {
    struct {
        uint8_t code, tag;
        uint32_t ms;
        xb_msg_t msg;
    } e[RC_RECENT_PATHS];
    uint8_t next;
} rc_recent_t;

/* True if m (any code) is a resend of a recently executed multi-part command. */
bool rc_recent_seen(const rc_recent_t *r, const xb_msg_t *m, uint8_t tag, uint32_t now_ms);
/* Remember an executed command (other codes are ignored). */
void rc_recent_add(rc_recent_t *r, const xb_msg_t *m, uint8_t tag, uint32_t now_ms);
#endif
