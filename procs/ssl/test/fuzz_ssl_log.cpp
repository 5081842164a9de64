/* libFuzzer target: any bytes as an SSL log file, through the reader and
 * ssllog-to-lcm's conversion; every LCM message it writes must decode again
 * and the reader must never claim more bytes than it was given. */
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "lcm_input.h"
#include "ssllog_convert.h"

namespace {

struct Mem {
    const uint8_t *data;
    size_t len, pos;
};

long mem_read(void *ctx, void *buf, size_t n)
{
    Mem *m = static_cast<Mem *>(ctx);
    size_t k = m->len - m->pos < n ? m->len - m->pos : n;
    memcpy(buf, m->data + m->pos, k);
    m->pos += k;
    return (long)k;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t len)
{
    Mem m{data, len, 0};
    ssl_log_reader_t r;
    if (ssl_log_reader_init(&r, mem_read, &m) != 0) {
        ssl_log_reader_free(&r);
        return 0;
    }
    sslb::ConvertCounts n;
    int64_t bytes = 16;
    auto out = [&](const char *channel, int64_t, const void *msg, int mlen) {
        std::string why;
        bool ok = true;
        if (strcmp(channel, "DETECTIONS") == 0) {
            xb::detections_t d;
            ok = sslb::lcm_decode(msg, mlen, &d, &why);
        } else if (strcmp(channel, "OBJECTS") == 0) {
            xb::objects_t o;
            ok = sslb::lcm_decode(msg, mlen, &o, &why);
        } else if (strcmp(channel, "REFEREE") == 0) {
            xb::referee_t ref;
            ok = sslb::lcm_decode(msg, mlen, &ref, &why);
        }
        if (!ok)
            abort();
        return true;
    };
    sslb::ssl_log_to_lcm(&r, sslb::ToLcmOptions{}, out, &n);
    bytes += r.records * 16;
    if ((size_t)bytes > len + 16)
        abort();
    ssl_log_reader_free(&r);
    return 0;
}
