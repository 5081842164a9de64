/* The frame protocol around tracker_core, shared by the live process and the
 * offline replay: decode an input message without trusting it, feed one
 * DETECTIONS message, publish every frame it completes (and the one it shows
 * was left incomplete) through out(channel, message), OBJECTS always, PATHS
 * when due.  Also the one way a message is written to an LCM log file. */
#ifndef TRACKER_IO_H
#define TRACKER_IO_H
#include <lcm/eventlog.h>

#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "tracker_core.h"

namespace xbt {

/* The counts of an encoded detections_t against its length (every robot
 * and ball entry takes 52 bytes), before the decoder allocates for them. */
inline bool counts_fit(const xb::detections_t *, const void *data, int len)
{
    const uint8_t *b = static_cast<const uint8_t *>(data);
    auto i32 = [b](int at) { return (int32_t)((uint32_t)b[at] << 24 | b[at + 1] << 16 | b[at + 2] << 8 | b[at + 3]); };
    const int64_t entry = 52, robots_at = 34;
    if (len < robots_at + 4)
        return false;
    int64_t nr = i32(robots_at), balls_at = robots_at + 4 + entry * nr;
    if (nr < 0 || balls_at + 4 > len)
        return false;
    int64_t nb = i32((int)balls_at);
    return nb >= 0 && balls_at + 4 + entry * nb <= len;
}

template <typename T>
bool counts_fit(const T *, const void *, int) { return true; }

/* The generated decoders size their arrays from the counts in the message:
 * a negative or absurd count throws (length_error, bad_alloc).  Returns
 * false with the reason in *why instead. */
template <typename T>
bool decode_input(const void *data, int len, T *out, std::string *why)
{
    if (!counts_fit(out, data, len)) {
        *why = "counts do not fit the message length";
        return false;
    }
    try {
        if (out->decode(data, 0, len) >= 0)
            return true;
        *why = "cannot decode (wrong type, truncated or bad counts)";
    } catch (const std::exception &e) {
        *why = std::string("cannot decode: ") + e.what();
    }
    return false;
}

template <typename Out>
void tracker_publish(Tracker *t, int64_t utime, Out &&out)
{
    xb::objects_t obj;
    t->objects(utime, &obj);
    out("OBJECTS", obj);
    if (t->paths_due()) {
        xb::paths_t paths;
        t->paths(utime, &paths);
        out("PATHS", paths);
    }
}

/* publish_utime is the time stamped on what this message lets out. */
template <typename Out>
void tracker_feed(Tracker *t, const xb::detections_t &d, int64_t publish_utime, std::vector<std::string> *problems,
                  Out &&out)
{
    if (t->pending_before(d))
        tracker_publish(t, publish_utime, out);
    t->add_detections(d, problems);
    if (t->frame_complete())
        tracker_publish(t, publish_utime, out);
}

/* Appends msg to log as event *n (then incremented), stamped msg.utime. */
template <typename T>
bool log_write(lcm_eventlog_t *log, int64_t *n, const char *channel, const T &msg)
{
    std::vector<uint8_t> buf(msg.getEncodedSize());
    msg.encode(buf.data(), 0, (int)buf.size());
    lcm_eventlog_event_t ev{};
    ev.eventnum = (*n)++;
    ev.timestamp = msg.utime;
    ev.channellen = (int32_t)strlen(channel);
    ev.datalen = (int32_t)buf.size();
    ev.channel = const_cast<char *>(channel);
    ev.data = buf.data();
    return lcm_eventlog_write_event(log, &ev) == 0;
}

} // namespace xbt
#endif
