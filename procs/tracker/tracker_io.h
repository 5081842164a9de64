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
#include "xb_msg.hpp"

namespace xbt {

/* Every input is decoded through the schema check of lib/xb_msg.h (one code
 * path for all processes): a negative or absurd count is a false return with
 * the reason in *why, never an exception or a huge allocation. */
template <typename T>
bool decode_input(const void *data, int len, T *out, std::string *why)
{
    return xb::checked_decode(data, len, out, why);
}

/* COMMANDS_YELLOW commands yellow robots only, COMMANDS_BLUE blue ones: a
 * message naming the other team is not taken as a hint (ownership is by
 * channel; radio enforces the same). */
inline bool command_channel_ok(const char *channel, const xb::robot_cmd_t &c, std::string *why)
{
    int team = strcmp(channel, "COMMANDS_YELLOW") == 0 ? 0 : strcmp(channel, "COMMANDS_BLUE") == 0 ? 1 : -1;
    if (team >= 0 && c.team == team)
        return true;
    *why = std::string(channel) + ": team " + std::to_string(c.team) + " does not belong on this channel";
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
