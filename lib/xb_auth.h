/* Authenticated commands (docs/robustness.md "Keys").  Ownership by channel
 * name alone lets any process on the network publish on COMMANDS_YELLOW; the
 * SSL game controller signs team messages, and so do we.
 *
 * A team's key is a file NAME.key (NAME = YELLOW, BLUE, or the suffix of a
 * group channel such as YELLOW_A) holding 32 to 64 bytes as hex digits, not
 * readable by group or others.  With XB_AUTH_KEYS=DIR every process of the
 * harness (lib/xb_proc.h) loads DIR/\*.key and
 *  - signs each robot_cmd_t it publishes on COMMANDS_<NAME> and each
 *    action_cmd_t on ACTIONS_<NAME> (auth_len = 32, auth = the MAC);
 *  - accepts such a message only when it carries the right MAC, its utime
 *    lies within the window of the process's clock, and it is newer than the
 *    last one accepted from its source (utime, then seq): a recorded
 *    message played again is a replay and is dropped.
 * The MAC is HMAC-SHA-256 (OpenSSL libcrypto) under NAME's key over the
 * channel name, one NUL byte, and the message encoded with auth_len = 0.
 * A channel whose NAME has no key is not signed or checked (keys off: the
 * simulator's default).  Host only, C11. */
#ifndef XB_AUTH_H
#define XB_AUTH_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "xb_msg.h"

#ifdef __cplusplus
extern "C" {
#endif

#define XB_AUTH_MAC_LEN 32
#define XB_AUTH_MAX_KEYS 8
#define XB_AUTH_MAX_SOURCES 64
#define XB_AUTH_WINDOW_US 2000000 /* default: a signed message older or newer than 2 s is refused */

typedef struct {
    char name[32];
    uint8_t key[64];
    int key_len;
} xb_auth_key_t;

typedef struct {
    char key[96]; /* channel/source */
    int64_t utime, seq;
} xb_auth_seen_t;

typedef struct xb_auth {
    xb_auth_key_t keys[XB_AUTH_MAX_KEYS];
    int num_keys;
    int64_t window_us;
    xb_auth_seen_t seen[XB_AUTH_MAX_SOURCES];
    int num_seen, next_evict;
} xb_auth_t;

/* Loads every DIR/NAME.key; 0, or -1 with a reason naming the file (none
 * found, not hex, too short or long, readable by others). */
int xb_auth_load_dir(xb_auth_t *a, const char *dir, char *err, size_t errlen);
int xb_auth_load_key(xb_auth_t *a, const char *name, const char *path, char *err, size_t errlen);

/* The key that covers channel (COMMANDS_<NAME>, ACTIONS_<NAME>; a group
 * channel COMMANDS_YELLOW_A falls back to YELLOW), or NULL. */
const xb_auth_key_t *xb_auth_key_for(const xb_auth_t *a, const char *channel);
/* robot_cmd_t and action_cmd_t carry auth fields. */
bool xb_auth_type(const xb_msg_type_t *t);

/* Signs msg (a robot_cmd_t or action_cmd_t) for channel: sets auth_len and
 * points auth at mac.  0, or -1 if the type has no auth fields. */
int xb_auth_sign(const xb_auth_key_t *k, const char *channel, const xb_msg_type_t *t, void *msg,
                 uint8_t mac[XB_AUTH_MAC_LEN]);
/* Checks a decoded message received on channel; now = the process's clock
 * (0 = unknown: the window is not checked).  0, or -1 with the reason. */
int xb_auth_verify(xb_auth_t *a, const xb_auth_key_t *k, const char *channel, const xb_msg_type_t *t,
                   const void *msg, int64_t now, char *why, size_t why_len);

#ifdef __cplusplus
}
#endif
#endif
