/* OBJECTS (objects_t) <-> TrackerWrapperPacket (the league's tracked
 * protocol; SI units both sides).
 *
 * Out: frame_number = seq, timestamp = predict_utime (the time our states
 * are predicted to; frame_utime when there is none), every robot with its
 * pose, velocity and a visibility of 1 (seen in the frame: NEW, CONFIRMED),
 * 0.5 (COASTING) or 0 (INVISIBLE), the ball (when valid) as the one tracked
 * ball with visibility 1 or 0.  A kick is not sent as KickedBall: we keep
 * the time and speed of a kick but not where it happened (docs/ssl.md).
 * In: the same fields back; robots with ids outside 0..15 or non-finite
 * numbers are dropped (counted); the first ball is ours. */
#ifndef SSL_TRACKED_MAP_H
#define SSL_TRACKED_MAP_H
#include <string>

#include "ssl_map.h"
#include "ssl_tracked.pb.h"
#include "xb/objects_t.hpp"

namespace sslb {

struct TrackedParams {
    std::string uuid;                    // constant while the process runs
    std::string source_name = "xbase-tracker";
    int max_robots = 64;
};

void objects_to_ssl(const xb::objects_t &o, const TrackedParams &p, ssl::TrackerWrapperPacket *w, Problems *pr);

/* false (reason in pr) without a tracked frame or with a bad timestamp. */
bool ssl_to_objects(const ssl::TrackerWrapperPacket &w, const TrackedParams &p, int64_t recv_utime, int64_t seq,
                    xb::objects_t *o, Problems *pr);

/* A random RFC 4122 version-4 UUID (std::random_device). */
/* A random RFC 4122 version-4 UUID (std::random_device). */
std::string random_uuid();

} // namespace sslb
#endif
