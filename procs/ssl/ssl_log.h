/* The official SSL log file format (the league's ssl-log-recorder and
 * ssl-log-player): the 12 bytes "SSL_LOG_FILE", a big-endian int32 version
 * (1), then records of big-endian int64 receive time (ns since the epoch),
 * int32 message type, int32 size and that many bytes of one UDP payload.
 * The whole file may be gzip-compressed (written so when the name ends in
 * ".gz"; read either way).
 *
 * Contract: the reader never trusts a size — a negative size, one above
 * SSL_LOG_MAX_RECORD or one beyond the end of the data ends reading with a
 * reason, never an allocation of that size.  Host C11, zlib. */
#ifndef SSL_LOG_H
#define SSL_LOG_H
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
    SSL_LOG_BLANK = 0,            /* ignore */
    SSL_LOG_UNKNOWN = 1,          /* guess the type by parsing */
    SSL_LOG_VISION_2010 = 2,      /* legacy vision protocol */
    SSL_LOG_REFBOX_2013 = 3,      /* Referee */
    SSL_LOG_VISION_2014 = 4,      /* SSL_WrapperPacket */
    SSL_LOG_TRACKER_2020 = 5,     /* TrackerWrapperPacket */
    SSL_LOG_INDEX_2021 = 6        /* offsets index at the end of a file */
};

/* An index record holds 8 bytes per message: a long log has a long one. */
#define SSL_LOG_MAX_RECORD (16 * 1024 * 1024)

typedef struct {
    int64_t timestamp_ns;
    int32_t type;
    int32_t size;
    uint8_t *data;      /* owned by the reader, valid until the next read */
} ssl_log_record_t;

/* Bytes come from read(ctx, buf, n): returns bytes read (< n only at the end
 * of the data), or -1 on an error. */
typedef long (*ssl_log_read_fn)(void *ctx, void *buf, size_t n);

typedef struct {
    ssl_log_read_fn read;
    void *ctx;
    uint8_t *buf;
    size_t cap;
    int64_t records;
    char error[160];
} ssl_log_reader_t;

/* Checks the header; 0, or -1 with the reason in r->error. */
int ssl_log_reader_init(ssl_log_reader_t *r, ssl_log_read_fn read, void *ctx);
/* 1: *rec holds the next record; 0: clean end of the data; -1: bad or
 * truncated record, reason in r->error (reading stops there). */
int ssl_log_reader_next(ssl_log_reader_t *r, ssl_log_record_t *rec);
void ssl_log_reader_free(ssl_log_reader_t *r);

/* A file reader (plain or gzip).  NULL with the reason (naming the file) in err. */
typedef struct ssl_log_file ssl_log_file_t;
ssl_log_file_t *ssl_log_open_read(const char *path, ssl_log_reader_t *r, char *err, size_t errlen);
/* The writer: gzip when path ends in ".gz". */
ssl_log_file_t *ssl_log_open_write(const char *path, char *err, size_t errlen);
int ssl_log_write(ssl_log_file_t *f, int64_t timestamp_ns, int32_t type, const void *data, int32_t size);
/* Flushes and closes; 0, or -1 if anything written was lost. */
int ssl_log_close(ssl_log_file_t *f);

#ifdef __cplusplus
}
#endif
#endif
