/* Helpers of the radio unit tests: decode a cycle's bytes back into
 * messages with lib/xb_protocol.h, exactly as a robot would. */
#ifndef RADIO_TEST_UTIL_H
#define RADIO_TEST_UTIL_H
#include <stddef.h>
#include <stdint.h>

#include "xb_protocol.h"
#include "xb_robot_cmd_t.h"

#define RT_MAX_MSGS 600

typedef struct {
    xb_msg_t msg[RT_MAX_MSGS];
    uint8_t cmd_byte[RT_MAX_MSGS]; /* of the last packet of each message */
    uint8_t param[RT_MAX_MSGS];
    int n, packets, bad;
    xb_assembler_t as[256]; /* one per destination address */
} rt_decoded_t;

/* Deframes and decodes bytes (one assembler per destination). */
void rt_decode(const uint8_t *bytes, size_t n, rt_decoded_t *out);

/* Messages in d with the given code (and destination, or -1 for any). */
int rt_count(const rt_decoded_t *d, int code, int dst);
/* Index of the first message with the given code and destination, or -1. */
int rt_find(const rt_decoded_t *d, int code, int dst);

/* A robot_cmd_t of one team with n zeroed commands (ids 0..n-1 at level). */
void rt_cmd_init(xb_robot_cmd_t *m, xb_robot_command_t *cmds, int n, int team, int level);
/* A robot -> master reply of the given code, fields zero. */
xb_msg_t rt_reply_msg(int code, uint8_t robot);

/* Runs the NULL-terminated tests as one Check suite with an optional
 * fixture; returns the process exit status. */
struct TTest;
int rt_run_tests(const char *name, void (*setup)(void), void (*teardown)(void), const struct TTest *tests[]);
#endif
