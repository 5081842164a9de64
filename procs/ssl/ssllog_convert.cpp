/* LCM log files <-> SSL log files: see ssllog_convert.h. */
#include "ssllog_convert.h"

#include <cstring>
#include <vector>

#include "lcm_input.h"

namespace sslb {

namespace {

constexpr int64_t kDayNs = INT64_C(86400) * 1000000000;

bool put(ssl_log_file_t *out, int64_t utime, int type, const std::string &bytes, std::string *err)
{
    if (ssl_log_write(out, utime * 1000, type, bytes.data(), (int32_t)bytes.size()) == 0)
        return true;
    *err = "cannot write the SSL log";
    return false;
}

/* The message's own time (the set's clock) when it has one: in lockstep the
 * logger's receive times are the wall clock, unrelated to the capture times
 * inside the messages, and a replay of the SSL log runs on the record times. */
int64_t record_utime(int64_t msg_utime, const lcm_eventlog_event_t *ev)
{
    return msg_utime > 0 ? msg_utime : ev->timestamp;
}

void bad(ConvertCounts *n, const std::string &why)
{
    n->bad++;
    n->last_bad = why;
}

} // namespace

int lcm_to_ssl_log(lcm_eventlog_t *in, ssl_log_file_t *out, const ToSslOptions &o, ConvertCounts *n,
                   std::string *err)
{
    int64_t frames = 0;
    for (lcm_eventlog_event_t *ev; (ev = lcm_eventlog_read_next_event(in)); lcm_eventlog_free_event(ev)) {
        std::string why;
        Problems pr;
        bool ok = true;
        if (strcmp(ev->channel, "DETECTIONS") == 0) {
            xb::detections_t d;
            if (!lcm_decode(ev->data, ev->datalen, &d, &why)) {
                bad(n, "DETECTIONS: " + why);
                continue;
            }
            const int64_t t = record_utime(d.utime, ev);
            if (frames++ % o.geometry_every == 0) {
                ok = put(out, t, SSL_LOG_VISION_2014, encode_geometry(o.field, o.robot_radius, o.cameras),
                         err);
                n->geometry++;
            }
            ok = ok && put(out, t, SSL_LOG_VISION_2014, encode_detections(d, o.vision, &pr), err);
            n->detections++;
        } else if (strcmp(ev->channel, "OBJECTS") == 0) {
            xb::objects_t obj;
            if (!lcm_decode(ev->data, ev->datalen, &obj, &why)) {
                bad(n, "OBJECTS: " + why);
                continue;
            }
            ok = put(out, record_utime(obj.utime, ev), SSL_LOG_TRACKER_2020, encode_objects(obj, o.tracked, &pr), err);
            n->objects++;
        } else if (strcmp(ev->channel, "REFEREE") == 0) {
            xb::referee_t r;
            if (!lcm_decode(ev->data, ev->datalen, &r, &why)) {
                bad(n, "REFEREE: " + why);
                continue;
            }
            ok = put(out, record_utime(r.utime, ev), SSL_LOG_REFBOX_2013, encode_referee(r, o.referee, &pr), err);
            n->referee++;
        } else {
            n->skipped++;
        }
        if (pr.count)
            bad(n, pr.last);
        if (!ok) {
            lcm_eventlog_free_event(ev);
            return -1;
        }
    }
    return 0;
}

namespace {

struct Seqs {
    int64_t det = 0, obj = 0, ref = 0;
};

template <typename T>
bool emit(const LcmOut &out, const char *channel, int64_t utime, T &msg)
{
    int len = msg.getEncodedSize();
    std::vector<uint8_t> buf((size_t)len);
    return msg.encode(buf.data(), 0, len) == len && out(channel, utime, buf.data(), len);
}

/* One record; false stops the conversion (the writer failed). */
bool convert(const ssl_log_record_t &rec, int type, const ToLcmOptions &o, const LcmOut &out, Seqs *s,
             ConvertCounts *n, Problems *pr)
{
    const int64_t utime = rec.timestamp_ns / 1000;
    if (type == SSL_LOG_VISION_2014) {
        VisionDecoded v;
        if (!decode_vision(rec.data, (size_t)rec.size, o.vision, utime, s->det, &v, pr))
            return true;
        n->geometry += v.has_geometry;
        if (!v.has_detections)
            return true;
        s->det++;
        n->detections++;
        return emit(out, "DETECTIONS", utime, v.detections);
    }
    if (type == SSL_LOG_TRACKER_2020) {
        xb::objects_t obj;
        if (o.tracked_channel.empty() ||
            !decode_tracked(rec.data, (size_t)rec.size, o.tracked, utime, s->obj, &obj, pr))
            return true;
        s->obj++;
        n->objects++;
        return emit(out, o.tracked_channel.c_str(), utime, obj);
    }
    if (type == SSL_LOG_REFBOX_2013) {
        xb::referee_t r;
        if (!decode_referee(rec.data, (size_t)rec.size, s->ref, &r, pr))
            return true;
        s->ref++;
        n->referee++;
        return emit(out, "REFEREE", utime, r);
    }
    return true;
}

/* An "unknown" record: the first type it parses as. */
int guess_type(const ssl_log_record_t &rec)
{
    Problems quiet;
    ssl::SSL_WrapperPacket w;
    ssl::Referee r;
    ssl::TrackerWrapperPacket t;
    if (parse_packet(rec.data, (size_t)rec.size, &w, "", &quiet) && (w.has_detection() || w.has_geometry()))
        return SSL_LOG_VISION_2014;
    if (parse_packet(rec.data, (size_t)rec.size, &r, "", &quiet))
        return SSL_LOG_REFBOX_2013;
    if (parse_packet(rec.data, (size_t)rec.size, &t, "", &quiet))
        return SSL_LOG_TRACKER_2020;
    return -1;
}

} // namespace

int ssl_log_to_lcm(ssl_log_reader_t *r, const ToLcmOptions &o, const LcmOut &out, ConvertCounts *n)
{
    Seqs s;
    int64_t prev_ns = -1;
    ssl_log_record_t rec;
    int rc;
    while ((rc = ssl_log_reader_next(r, &rec)) == 1) {
        int type = rec.type;
        if (type == SSL_LOG_BLANK || type == SSL_LOG_INDEX_2021 || type == SSL_LOG_VISION_2010) {
            n->skipped++;
            continue;
        }
        /* both times are >= 0 here, so their difference cannot overflow (a sum could) */
        if (rec.timestamp_ns < 0 || (prev_ns >= 0 && (rec.timestamp_ns - prev_ns > kDayNs ||
                                                      prev_ns - rec.timestamp_ns > kDayNs))) {
            bad(n, "record " + std::to_string(r->records) + ": time " + std::to_string(rec.timestamp_ns) +
                       " ns is not within a day of the previous record");
            continue;
        }
        prev_ns = rec.timestamp_ns;
        if (type == SSL_LOG_UNKNOWN)
            type = guess_type(rec);
        if (type != SSL_LOG_VISION_2014 && type != SSL_LOG_TRACKER_2020 && type != SSL_LOG_REFBOX_2013) {
            bad(n, "record " + std::to_string(r->records) + " of type " + std::to_string(rec.type) + " not known");
            continue;
        }
        Problems pr;
        if (!convert(rec, type, o, out, &s, n, &pr)) {
            bad(n, "cannot write the LCM log");
            return 1;
        }
        if (pr.count)
            bad(n, "record " + std::to_string(r->records) + ": " + pr.last);
    }
    if (rc < 0) {
        bad(n, r->error);
        return 1;
    }
    return 0;
}

} // namespace sslb
