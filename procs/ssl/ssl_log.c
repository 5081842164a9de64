/* SSL log files: see ssl_log.h. */
#include "ssl_log.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

static const char MAGIC[12] = {'S', 'S', 'L', '_', 'L', 'O', 'G', '_', 'F', 'I', 'L', 'E'};

static uint64_t be(const uint8_t *b, int n)
{
    uint64_t v = 0;
    for (int i = 0; i < n; i++)
        v = v << 8 | b[i];
    return v;
}

static void put_be(uint8_t *b, uint64_t v, int n)
{
    for (int i = n - 1; i >= 0; i--, v >>= 8)
        b[i] = (uint8_t)v;
}

/* Exactly n bytes: 1; none at all: 0; some or an error: -1. */
static int read_exact(ssl_log_reader_t *r, void *buf, size_t n)
{
    size_t got = 0;
    while (got < n) {
        long k = r->read(r->ctx, (uint8_t *)buf + got, n - got);
        if (k < 0) {
            snprintf(r->error, sizeof r->error, "read error after %lld records", (long long)r->records);
            return -1;
        }
        if (k == 0)
            break;
        got += (size_t)k;
    }
    if (got == n)
        return 1;
    if (got == 0)
        return 0;
    snprintf(r->error, sizeof r->error, "truncated after %lld records (%zu of %zu bytes)", (long long)r->records, got,
             n);
    return -1;
}

int ssl_log_reader_init(ssl_log_reader_t *r, ssl_log_read_fn read, void *ctx)
{
    memset(r, 0, sizeof *r);
    r->read = read;
    r->ctx = ctx;
    uint8_t h[16];
    int rc = read_exact(r, h, sizeof h);
    if (rc <= 0) {
        snprintf(r->error, sizeof r->error, "no SSL log header (shorter than 16 bytes)");
        return -1;
    }
    if (memcmp(h, MAGIC, sizeof MAGIC) != 0) {
        snprintf(r->error, sizeof r->error, "not an SSL log file (no \"SSL_LOG_FILE\" header)");
        return -1;
    }
    int32_t version = (int32_t)be(h + 12, 4);
    if (version != 1) {
        snprintf(r->error, sizeof r->error, "unsupported SSL log version %d (only 1)", (int)version);
        return -1;
    }
    return 0;
}

int ssl_log_reader_next(ssl_log_reader_t *r, ssl_log_record_t *rec)
{
    uint8_t h[16];
    int rc = read_exact(r, h, sizeof h);
    if (rc <= 0)
        return rc;
    rec->timestamp_ns = (int64_t)be(h, 8);
    rec->type = (int32_t)be(h + 8, 4);
    rec->size = (int32_t)be(h + 12, 4);
    if (rec->size < 0 || rec->size > SSL_LOG_MAX_RECORD) {
        snprintf(r->error, sizeof r->error, "record %lld: size %d outside 0..%d", (long long)r->records,
                 (int)rec->size, SSL_LOG_MAX_RECORD);
        return -1;
    }
    /* Grow by what the data actually delivers, not by what the size claims. */
    size_t need = (size_t)rec->size, got = 0;
    while (got < need) {
        size_t chunk = need - got < 65536 ? need - got : 65536;
        if (got + chunk > r->cap) {
            size_t cap = r->cap ? r->cap : 4096;
            while (cap < got + chunk)
                cap *= 2;
            uint8_t *nb = realloc(r->buf, cap);
            if (!nb) {
                snprintf(r->error, sizeof r->error, "out of memory");
                return -1;
            }
            r->buf = nb;
            r->cap = cap;
        }
        if (read_exact(r, r->buf + got, chunk) != 1) {
            snprintf(r->error, sizeof r->error, "record %lld truncated (%zu of %d bytes)", (long long)r->records,
                     got, (int)rec->size);
            return -1;
        }
        got += chunk;
    }
    rec->data = r->buf;
    r->records++;
    return 1;
}

void ssl_log_reader_free(ssl_log_reader_t *r)
{
    free(r->buf);
    r->buf = NULL;
    r->cap = 0;
}

struct ssl_log_file {
    gzFile gz;
    int failed;
};

static long gz_read(void *ctx, void *buf, size_t n)
{
    int k = gzread(((ssl_log_file_t *)ctx)->gz, buf, (unsigned)n);
    return k;
}

ssl_log_file_t *ssl_log_open_read(const char *path, ssl_log_reader_t *r, char *err, size_t errlen)
{
    ssl_log_file_t *f = calloc(1, sizeof *f);
    /* gzread reads uncompressed files transparently. */
    if (!f || !(f->gz = gzopen(path, "rb"))) {
        snprintf(err, errlen, "cannot read SSL log file '%s'", path);
        free(f);
        return NULL;
    }
    if (ssl_log_reader_init(r, gz_read, f) != 0) {
        snprintf(err, errlen, "'%s': %s", path, r->error);
        gzclose(f->gz);
        free(f);
        return NULL;
    }
    return f;
}

static size_t ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcmp(s + a - b, suffix) == 0;
}

ssl_log_file_t *ssl_log_open_write(const char *path, char *err, size_t errlen)
{
    ssl_log_file_t *f = calloc(1, sizeof *f);
    /* "T" = transparent: a plain file through the same interface. */
    if (!f || !(f->gz = gzopen(path, ends_with(path, ".gz") ? "wb6" : "wbT"))) {
        snprintf(err, errlen, "cannot create SSL log file '%s'", path);
        free(f);
        return NULL;
    }
    uint8_t h[16];
    memcpy(h, MAGIC, sizeof MAGIC);
    put_be(h + 12, 1, 4);
    if (gzwrite(f->gz, h, sizeof h) != (int)sizeof h) {
        snprintf(err, errlen, "cannot write SSL log file '%s'", path);
        gzclose(f->gz);
        free(f);
        return NULL;
    }
    return f;
}

int ssl_log_write(ssl_log_file_t *f, int64_t timestamp_ns, int32_t type, const void *data, int32_t size)
{
    if (size < 0)
        return -1;
    uint8_t h[16];
    put_be(h, (uint64_t)timestamp_ns, 8);
    put_be(h + 8, (uint32_t)type, 4);
    put_be(h + 12, (uint32_t)size, 4);
    if (gzwrite(f->gz, h, sizeof h) != (int)sizeof h || (size > 0 && gzwrite(f->gz, data, (unsigned)size) != size)) {
        f->failed = 1;
        return -1;
    }
    return 0;
}

int ssl_log_close(ssl_log_file_t *f)
{
    if (!f)
        return 0;
    int rc = gzclose(f->gz) == Z_OK && !f->failed ? 0 : -1;
    free(f);
    return rc;
}
