/* Authenticated commands (xb_auth.h). */
#include "xb_auth.h"

#include <ctype.h>
#include <dirent.h>
#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "xb_action_cmd_t.h"
#include "xb_msg_types.h"
#include "xb_robot_cmd_t.h"

/* The fields both signed types share, wherever their structs keep them. */
typedef struct {
    int64_t *utime, *seq;
    char **source;
    int16_t *auth_len;
    uint8_t **auth;
} auth_fields_t;

static bool fields_of(const xb_msg_type_t *t, void *msg, auth_fields_t *f)
{
    if (t == XB_MSG(robot_cmd_t)) {
        xb_robot_cmd_t *m = msg;
        *f = (auth_fields_t){&m->utime, &m->seq, &m->source, &m->auth_len, &m->auth};
    } else if (t == XB_MSG(action_cmd_t)) {
        xb_action_cmd_t *m = msg;
        *f = (auth_fields_t){&m->utime, &m->seq, &m->source, &m->auth_len, &m->auth};
    } else {
        return false;
    }
    return true;
}

bool xb_auth_type(const xb_msg_type_t *t) { return t == XB_MSG(robot_cmd_t) || t == XB_MSG(action_cmd_t); }

static int hexval(int c) { return isdigit(c) ? c - '0' : isxdigit(c) ? tolower(c) - 'a' + 10 : -1; }

int xb_auth_load_key(xb_auth_t *a, const char *name, const char *path, char *err, size_t errlen)
{
    if (a->num_keys >= XB_AUTH_MAX_KEYS || strlen(name) >= sizeof a->keys[0].name) {
        snprintf(err, errlen, "%s: more than %d keys or name too long", path, XB_AUTH_MAX_KEYS);
        return -1;
    }
    FILE *f = fopen(path, "r");
    struct stat st;
    if (!f || fstat(fileno(f), &st) != 0) {
        snprintf(err, errlen, "cannot read key file %s", path);
        if (f)
            fclose(f);
        return -1;
    }
    if (st.st_mode & 077) {
        fclose(f);
        snprintf(err, errlen, "key file %s is readable by others (chmod 600 it)", path);
        return -1;
    }
    xb_auth_key_t *k = &a->keys[a->num_keys];
    memset(k, 0, sizeof *k);
    int nibbles = 0, c, hi = 0;
    bool bad = false, comment = false;
    while ((c = fgetc(f)) != EOF) {
        if (c == '\n')
            comment = false;
        if (comment || isspace(c))
            continue;
        if (c == '#') {
            comment = true;
            continue;
        }
        int v = hexval(c);
        if (v < 0 || nibbles >= 2 * (int)sizeof k->key) {
            bad = true;
            break;
        }
        if (nibbles % 2)
            k->key[nibbles / 2] = (uint8_t)(hi << 4 | v);
        hi = v;
        nibbles++;
    }
    fclose(f);
    if (bad || nibbles % 2 || nibbles < 2 * XB_AUTH_MAC_LEN) {
        snprintf(err, errlen, "key file %s: want 64 to 128 hex digits (32 to 64 bytes, e.g. openssl rand -hex 32)",
                 path);
        return -1;
    }
    k->key_len = nibbles / 2;
    snprintf(k->name, sizeof k->name, "%s", name);
    a->num_keys++;
    return 0;
}

int xb_auth_load_dir(xb_auth_t *a, const char *dir, char *err, size_t errlen)
{
    memset(a, 0, sizeof *a);
    a->window_us = XB_AUTH_WINDOW_US;
    DIR *d = opendir(dir);
    if (!d) {
        snprintf(err, errlen, "cannot read key directory %s", dir);
        return -1;
    }
    int rc = 0;
    for (struct dirent *e; rc == 0 && (e = readdir(d));) {
        size_t n = strlen(e->d_name);
        if (n <= 4 || strcmp(e->d_name + n - 4, ".key"))
            continue;
        char name[64], path[4096];
        snprintf(name, sizeof name, "%.*s", (int)(n - 4), e->d_name);
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        rc = xb_auth_load_key(a, name, path, err, errlen);
    }
    closedir(d);
    if (rc == 0 && a->num_keys == 0) {
        snprintf(err, errlen, "key directory %s holds no NAME.key file", dir);
        rc = -1;
    }
    return rc;
}

static const xb_auth_key_t *find_key(const xb_auth_t *a, const char *name, size_t n)
{
    for (int i = 0; i < a->num_keys; i++)
        if (strlen(a->keys[i].name) == n && !strncmp(a->keys[i].name, name, n))
            return &a->keys[i];
    return NULL;
}

const xb_auth_key_t *xb_auth_key_for(const xb_auth_t *a, const char *channel)
{
    const char *name = !strncmp(channel, "COMMANDS_", 9) ? channel + 9
                       : !strncmp(channel, "ACTIONS_", 8) ? channel + 8
                                                          : NULL;
    if (!a || !name || !*name)
        return NULL;
    const xb_auth_key_t *k = find_key(a, name, strlen(name));
    const char *us = strchr(name, '_');
    return k ? k : us ? find_key(a, name, (size_t)(us - name)) : NULL;
}

/* HMAC over channel, NUL, and msg encoded with auth_len = 0 (msg's auth
 * fields are restored before returning). */
static int compute_mac(const xb_auth_key_t *k, const char *channel, const xb_msg_type_t *t, void *msg,
                       uint8_t mac[XB_AUTH_MAC_LEN])
{
    auth_fields_t f;
    if (!fields_of(t, msg, &f))
        return -1;
    int16_t len = *f.auth_len;
    uint8_t *auth = *f.auth;
    *f.auth_len = 0;
    *f.auth = NULL;
    size_t cl = strlen(channel) + 1;
    int n = t->c_encoded_size(msg);
    uint8_t *buf = malloc(cl + (size_t)n);
    int rc = -1;
    if (buf && t->c_encode(buf + cl, 0, n, msg) == n) {
        memcpy(buf, channel, cl);
        unsigned out = 0;
        rc = HMAC(EVP_sha256(), k->key, k->key_len, buf, cl + (size_t)n, mac, &out) && out == XB_AUTH_MAC_LEN ? 0 : -1;
    }
    free(buf);
    *f.auth_len = len;
    *f.auth = auth;
    return rc;
}

int xb_auth_sign(const xb_auth_key_t *k, const char *channel, const xb_msg_type_t *t, void *msg,
                 uint8_t mac[XB_AUTH_MAC_LEN])
{
    auth_fields_t f;
    if (!fields_of(t, msg, &f) || compute_mac(k, channel, t, msg, mac))
        return -1;
    *f.auth_len = XB_AUTH_MAC_LEN;
    *f.auth = mac;
    return 0;
}

/* The newest (utime, seq) accepted from one source on one channel. */
static xb_auth_seen_t *seen_of(xb_auth_t *a, const char *channel, const char *source)
{
    char key[sizeof a->seen[0].key];
    snprintf(key, sizeof key, "%s/%s", channel, source);
    for (int i = 0; i < a->num_seen; i++)
        if (!strcmp(a->seen[i].key, key))
            return &a->seen[i];
    xb_auth_seen_t *s;
    if (a->num_seen < XB_AUTH_MAX_SOURCES) {
        s = &a->seen[a->num_seen++];
    } else { /* only key holders can make sources: recycling is safe */
        s = &a->seen[a->next_evict];
        a->next_evict = (a->next_evict + 1) % XB_AUTH_MAX_SOURCES;
    }
    snprintf(s->key, sizeof s->key, "%s", key);
    s->utime = INT64_MIN;
    s->seq = INT64_MIN;
    return s;
}

int xb_auth_verify(xb_auth_t *a, const xb_auth_key_t *k, const char *channel, const xb_msg_type_t *t,
                   const void *msg, int64_t now, char *why, size_t why_len)
{
    auth_fields_t f;
    if (!fields_of(t, (void *)msg, &f)) {
        snprintf(why, why_len, "%s: %s carries no signature fields", channel, t->name);
        return -1;
    }
    if (*f.auth_len != XB_AUTH_MAC_LEN) {
        snprintf(why, why_len, "%s: %s from '%s' is not signed (auth_len %d), key %s is on", channel, t->name,
                 *f.source, *f.auth_len, k->name);
        return -1;
    }
    uint8_t mac[XB_AUTH_MAC_LEN];
    if (compute_mac(k, channel, t, (void *)msg, mac) || CRYPTO_memcmp(mac, *f.auth, XB_AUTH_MAC_LEN) != 0) {
        snprintf(why, why_len, "%s: %s from '%s' has a wrong signature (key %s)", channel, t->name, *f.source,
                 k->name);
        return -1;
    }
    if (now > 0 && (*f.utime > now + a->window_us || *f.utime < now - a->window_us)) {
        snprintf(why, why_len, "%s: signed %s from '%s' stamped %.3f s from the clock (window %.3f s): a replay?",
                 channel, t->name, *f.source, ((double)*f.utime - (double)now) * 1e-6, (double)a->window_us * 1e-6);
        return -1;
    }
    xb_auth_seen_t *s = seen_of(a, channel, *f.source);
    if (*f.utime < s->utime || (*f.utime == s->utime && *f.seq <= s->seq)) {
        snprintf(why, why_len, "%s: signed %s from '%s' (seq %lld) is not newer than the last one: a replay", channel,
                 t->name, *f.source, (long long)*f.seq);
        return -1;
    }
    s->utime = *f.utime;
    s->seq = *f.seq;
    return 0;
}
