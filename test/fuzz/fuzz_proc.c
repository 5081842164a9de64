/* libFuzzer: the harness's receive path (lib/xb_proc.c) as every process
 * has it — checked decoding with finite values, the clock's skew limit,
 * per-sender seq counting, and with team keys on the signature, time
 * window and replay check of COMMANDS/ACTIONS — on the channels of every
 * process: DETECTIONS, COMMANDS_*, ACTIONS_*, OBJECTS, PACKETS,
 * PACKETS_REPLY, FRAME, PROC_STATUS, CLOCK.  Input: a channel byte, a flags
 * byte (bit 0: prefix the type's fingerprint; bit 1: sign a command that
 * decodes, stamped now, so accepted and replayed signed messages are
 * explored), then the message.  A handler must only ever see messages that
 * re-encode to bytes the check accepts; the counters only grow. */
#define _GNU_SOURCE
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "xb_auth.h"
#include "xb_msg_types.h"
#include "xb_proc.h"
#include "xb_robot_cmd_t.h"

static const struct {
    const char *channel;
    const xb_msg_type_t *type;
} chans[] = {
    {"DETECTIONS", &xb_msg_detections_t},   {"COMMANDS_YELLOW", &xb_msg_robot_cmd_t},
    {"COMMANDS_BLUE", &xb_msg_robot_cmd_t}, {"ACTIONS_YELLOW", &xb_msg_action_cmd_t},
    {"OBJECTS", &xb_msg_objects_t},         {"PACKETS", &xb_msg_radio_packet_t},
    {"PACKETS_REPLY", &xb_msg_radio_packet_t}, {"FRAME", &xb_msg_frame_t},
    {"PROC_STATUS", &xb_msg_proc_status_t}, {"CLOCK", &xb_msg_clock_t},
};
#define NCHANS (int)(sizeof chans / sizeof chans[0])

typedef struct {
    const xb_msg_type_t *type;
    int64_t seen;
} sub_t;

static xb_proc_t g_proc;
static sub_t g_subs[NCHANS];

static void on_msg(void *ctx, const char *channel, const void *msg, int64_t recv_utime)
{
    (void)channel, (void)recv_utime;
    sub_t *s = ctx;
    int n = s->type->c_encoded_size(msg);
    uint8_t *b = malloc((size_t)n);
    if (s->type->c_encode(b, 0, n, msg) != n || xb_msg_check_values(s->type, b, n, NULL, 0) != 0)
        abort();
    free(b);
    s->seen++;
}

static void on_raw(void *ctx, const char *channel, const void *data, int len, int64_t recv_utime)
{
    (void)channel, (void)recv_utime;
    sub_t *s = ctx;
    if (xb_msg_check_values(s->type, data, len, NULL, 0) != 0)
        abort();
    s->seen++;
}

static void init(void)
{
    char dir[] = "/tmp/fuzz_proc_keysXXXXXX";
    if (!mkdtemp(dir))
        abort();
    char path[64];
    snprintf(path, sizeof path, "%s/YELLOW.key", dir);
    FILE *f = fopen(path, "w");
    fputs("00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff\n", f);
    fclose(f);
    chmod(path, 0600);
    setenv("XB_AUTH_KEYS", dir, 1);
    setenv("XB_MAX_SKEW", "2", 1);
    if (xb_proc_init(&g_proc, "fuzz-proc", "memq://"))
        abort();
    unlink(path);
    rmdir(dir);
    for (int i = 0; i < NCHANS; i++) {
        g_subs[i].type = chans[i].type;
        /* the C++ processes take the checked bytes, the C ones the decoded message */
        int rc = i % 2 ? xb_proc_subscribe_raw(&g_proc, chans[i].channel, chans[i].type, on_raw, &g_subs[i])
                       : xb_proc_subscribe(&g_proc, chans[i].channel, chans[i].type, on_msg, &g_subs[i]);
        if (rc)
            abort();
    }
}

/* A command that decodes is signed as its agent would, stamped now. */
static int sign(const uint8_t *b, int n, const char *channel, uint8_t *out, int cap)
{
    xb_robot_cmd_t m;
    if (xb_msg_decode(&xb_msg_robot_cmd_t, b, n, &m, NULL, 0) < 0)
        return 0;
    m.utime = xb_now_utime();
    int16_t auth_len = m.auth_len;
    uint8_t *auth = m.auth, mac[XB_AUTH_MAC_LEN];
    int k = 0;
    const xb_auth_key_t *key = xb_auth_key_for(g_proc.auth, channel);
    if (key && xb_auth_sign(key, channel, &xb_msg_robot_cmd_t, &m, mac) == 0 &&
        xb_robot_cmd_t_encoded_size(&m) <= cap)
        k = xb_robot_cmd_t_encode(out, 0, cap, &m);
    m.auth_len = auth_len; /* the decoder's buffer, not our MAC, is freed */
    m.auth = auth;
    xb_robot_cmd_t_decode_cleanup(&m);
    return k > 0 ? k : 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int ready;
    if (!ready++)
        init();
    if (size < 2 || size > (1 << 20))
        return 0;
    int c = data[0] % NCHANS, flags = data[1];
    size_t n = size - 2 + ((flags & 1) ? 8 : 0);
    uint8_t *buf = malloc(n + 1), *signed_buf = NULL;
    if (flags & 1) {
        uint64_t h = (uint64_t)chans[c].type->hash();
        for (int i = 0; i < 8; i++)
            buf[i] = (uint8_t)(h >> (56 - 8 * i));
        memcpy(buf + 8, data + 2, size - 2);
    } else {
        memcpy(buf, data + 2, size - 2);
    }
    if ((flags & 2) && chans[c].type == &xb_msg_robot_cmd_t) {
        signed_buf = malloc(n + 64);
        int k = sign(buf, (int)n, chans[c].channel, signed_buf, (int)n + 64);
        if (k > 0) {
            free(buf);
            buf = signed_buf;
            n = (size_t)k;
            signed_buf = NULL;
        }
    }
    int64_t bad = g_proc.bad_input, in = g_proc.messages_in;
    lcm_publish(g_proc.lcm, chans[c].channel, buf, (unsigned)n);
    lcm_handle(g_proc.lcm);
    if (g_proc.bad_input < bad || g_proc.messages_in < in)
        abort();
    free(buf);
    free(signed_buf);
    return 0;
}
