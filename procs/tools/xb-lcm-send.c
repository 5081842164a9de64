/* xb-lcm-send: publishes encoded messages read from files.
 *   xb-lcm-send [--lcm-url URL] CHANNEL=FILE...
 * Each file holds one encoded message of a project type (fingerprint
 * first).  It is checked against the schema (lib/xb_msg.h), decoded and
 * re-encoded with the generated C bindings and published only if the bytes
 * come out identical, so the tool both injects messages and checks the C
 * bindings against whoever wrote the file.  (Malformed messages for probes
 * are sent with --raw.) */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lcm/lcm.h>

#include "xb_msg.h"

static void usage(FILE *f)
{
    fprintf(f, "usage: xb-lcm-send [--lcm-url URL] [--raw] CHANNEL=FILE...\n"
               "Publishes each FILE (one encoded xb message) on CHANNEL after checking that\n"
               "it is well-formed and the C bindings decode and re-encode it to the same bytes.\n"
               "  --raw   publish the bytes unchecked (robustness probes)\n");
}

static unsigned char *read_file(const char *path, long *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    *len = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *buf = malloc((size_t)*len + 1);
    if (buf && fread(buf, 1, (size_t)*len, f) != (size_t)*len) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    return buf;
}

/* 0 when buf is a well-formed message whose C decode + encode gives the same bytes. */
static int roundtrip_check(const void *buf, int len, char *why, size_t why_len)
{
    const xb_msg_type_t *t = xb_msg_type_of(buf, len);
    if (!t) {
        snprintf(why, why_len, "unknown type fingerprint");
        return -1;
    }
    void *m = calloc(1, t->c_size);
    if (!m || xb_msg_decode(t, buf, len, m, why, why_len) < 0) {
        free(m);
        return -1;
    }
    void *out = malloc((size_t)len);
    int same = out && t->c_encoded_size(m) == len && t->c_encode(out, 0, len, m) == len && !memcmp(out, buf, (size_t)len);
    if (!same)
        snprintf(why, why_len, "C bindings do not reproduce the bytes of the %s", t->name);
    free(out);
    xb_msg_free(t, m);
    free(m);
    return same ? 0 : -1;
}

static int send_one(lcm_t *lcm, const char *arg, int raw)
{
    const char *eq = strchr(arg, '=');
    if (!eq || eq == arg) {
        fprintf(stderr, "xb-lcm-send: expected CHANNEL=FILE, got '%s'\n", arg);
        return -1;
    }
    char channel[256];
    snprintf(channel, sizeof channel, "%.*s", (int)(eq - arg), arg);
    long len = 0;
    unsigned char *buf = read_file(eq + 1, &len);
    if (!buf) {
        fprintf(stderr, "xb-lcm-send: cannot read %s\n", eq + 1);
        return -1;
    }
    char why[256] = "";
    int rc = raw ? 0 : roundtrip_check(buf, (int)len, why, sizeof why);
    if (rc == 0)
        rc = lcm_publish(lcm, channel, buf, (unsigned)len);
    else
        fprintf(stderr, "xb-lcm-send: %s: %s\n", eq + 1, why);
    free(buf);
    return rc;
}

int main(int argc, char **argv)
{
    const char *url = NULL;
    int raw = 0;
    static const struct option opts[] = {
        {"lcm-url", required_argument, 0, 'u'}, {"raw", no_argument, 0, 'r'}, {"help", no_argument, 0, 'h'}, {0}};
    int c;
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        if (c == 'u')
            url = optarg;
        else if (c == 'r')
            raw = 1;
        else {
            usage(c == 'h' ? stdout : stderr);
            return c == 'h' ? 0 : 2;
        }
    }
    if (optind >= argc) {
        usage(stderr);
        return 2;
    }
    lcm_t *lcm = lcm_create(url);
    if (!lcm) {
        fprintf(stderr, "xb-lcm-send: cannot open LCM at '%s'\n", url ? url : "(LCM_DEFAULT_URL)");
        return 1;
    }
    int failed = 0;
    for (int i = optind; i < argc; i++)
        failed |= send_one(lcm, argv[i], raw) != 0;
    lcm_destroy(lcm);
    return failed ? 1 : 0;
}
