/* SSL log files: what we write the reader gives back, plain and gzip, and
 * every malformed file ends reading with a reason (bad header, version,
 * negative or oversized size, truncated record), never a crash or a huge
 * allocation. */
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "ssl_log.h"

#include "xb_check.h"

namespace {

std::string tmp(const char *suffix)
{
    char p[] = "/tmp/ssl_log_test_XXXXXX";
    int fd = mkstemp(p);
    close(fd);
    unlink(p);
    return std::string(p) + suffix;
}

void write_file(const std::string &path, const std::string &bytes)
{
    FILE *f = fopen(path.c_str(), "wb");
    fwrite(bytes.data(), 1, bytes.size(), f);
    fclose(f);
}

std::string be(uint64_t v, int n)
{
    std::string s;
    for (int i = n - 1; i >= 0; i--)
        s.push_back((char)(v >> (8 * i)));
    return s;
}

/* Reads path to the end: records read, and whether it ended cleanly. */
int read_all(const std::string &path, bool *clean, std::string *why)
{
    ssl_log_reader_t r;
    char err[256];
    ssl_log_file_t *f = ssl_log_open_read(path.c_str(), &r, err, sizeof err);
    if (!f) {
        *why = err;
        *clean = false;
        return -1;
    }
    ssl_log_record_t rec;
    int n = 0, rc;
    while ((rc = ssl_log_reader_next(&r, &rec)) == 1)
        n++;
    *clean = rc == 0;
    *why = r.error;
    ssl_log_close(f);
    ssl_log_reader_free(&r);
    return n;
}

START_TEST(write_read_plain_and_gzip)
{
    for (const char *suffix : {".log", ".log.gz"}) {
        std::string path = tmp(suffix);
        char err[256];
        ssl_log_file_t *w = ssl_log_open_write(path.c_str(), err, sizeof err);
        ck_assert_ptr_nonnull(w);
        for (int i = 0; i < 1000; i++) {
            std::string payload(i % 300, (char)i);
            ck_assert_int_eq(ssl_log_write(w, INT64_C(1765800000000000000) + i * 20000000LL, 3 + i % 3,
                                           payload.data(), (int32_t)payload.size()),
                             0);
        }
        ck_assert_int_eq(ssl_log_close(w), 0);
        /* The header as the league's reader wants it. */
        FILE *f = fopen(path.c_str(), "rb");
        unsigned char head[2];
        ck_assert_int_eq(fread(head, 1, 2, f), 2);
        fclose(f);
        if (strstr(suffix, ".gz"))
            ck_assert(head[0] == 0x1f && head[1] == 0x8b);
        else
            ck_assert(head[0] == 'S' && head[1] == 'S');
        ssl_log_reader_t r;
        ssl_log_file_t *in = ssl_log_open_read(path.c_str(), &r, err, sizeof err);
        ck_assert_ptr_nonnull(in);
        ssl_log_record_t rec;
        for (int i = 0; i < 1000; i++) {
            ck_assert_int_eq(ssl_log_reader_next(&r, &rec), 1);
            ck_assert_int_eq(rec.timestamp_ns, INT64_C(1765800000000000000) + i * 20000000LL);
            ck_assert_int_eq(rec.type, 3 + i % 3);
            ck_assert_int_eq(rec.size, i % 300);
            for (int k = 0; k < rec.size; k++)
                ck_assert_int_eq(rec.data[k], (uint8_t)(char)i);
        }
        ck_assert_int_eq(ssl_log_reader_next(&r, &rec), 0);
        ssl_log_close(in);
        ssl_log_reader_free(&r);
        unlink(path.c_str());
    }
}
END_TEST

START_TEST(malformed_files)
{
    const std::string head = std::string("SSL_LOG_FILE") + be(1, 4);
    const std::string rec_head = be(1765800000000000000ULL, 8) + be(4, 4);
    struct Case {
        const char *name;
        std::string bytes;
        int records;   // read before the end
        bool opens, clean;
    } cases[] = {
        {"empty", "", 0, false, false},
        {"short header", "SSL_LOG", 0, false, false},
        {"wrong magic", std::string("NOT_A_LOG!!!") + be(1, 4), 0, false, false},
        {"version 2", std::string("SSL_LOG_FILE") + be(2, 4), 0, false, false},
        {"header only", head, 0, true, true},
        {"negative size", head + rec_head + be(0xFFFFFFFFu, 4), 0, true, false},
        {"size 2^31-1", head + rec_head + be(0x7FFFFFFF, 4), 0, true, false},
        {"size beyond the data", head + rec_head + be(1000000, 4) + "abc", 0, true, false},
        {"truncated record header", head + rec_head + be(3, 4) + "abc" + "12345", 1, true, false},
        {"good then truncated", head + rec_head + be(3, 4) + "abc" + rec_head + be(10, 4) + "12", 1, true, false},
    };
    for (const Case &c : cases) {
        std::string path = tmp(".log");
        write_file(path, c.bytes);
        bool clean = false;
        std::string why;
        int n = read_all(path, &clean, &why);
        if (!c.opens) {
            ck_assert_msg(n == -1, "%s: opened", c.name);
        } else {
            ck_assert_msg(n == c.records, "%s: %d records", c.name, n);
            ck_assert_msg(clean == c.clean, "%s: clean %d (%s)", c.name, clean, why.c_str());
            if (!c.clean)
                ck_assert_msg(!why.empty(), "%s: no reason", c.name);
        }
        printf("%-26s -> %s\n", c.name, why.empty() ? "ok" : why.c_str());
        unlink(path.c_str());
    }
    bool clean;
    std::string why;
    ck_assert_int_eq(read_all("/nonexistent/x.log", &clean, &why), -1);
    ck_assert(why.find("/nonexistent/x.log") != std::string::npos);
}
END_TEST

} // namespace

int main(void)
{
    Suite *s = suite_create("ssl_log");
    TCase *tc = tcase_create("files");
    tcase_add_test(tc, write_read_plain_and_gzip);
    tcase_add_test(tc, malformed_files);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
