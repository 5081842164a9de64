/* DETECTIONS (detections_t, SI units) <-> SSL_DetectionFrame (ssl-vision:
 * mm, seconds).  One DETECTIONS message is one camera's frame either way.
 *
 * Out: frame_number = seq, t_capture = frame_utime, t_sent = utime, robots
 * split by team, every robot with its height.  In: the pattern id is the
 * robot id (0..15 only); a robot with an orientation counts as fully seen
 * (markers_seen 0x1F), one without gets phi 0 and only the team marker (the
 * tracker then ignores its angle); a ball without z lies on the floor (z =
 * ball radius).  The receive time is the message utime. */
#ifndef SSL_VISION_MAP_H
#define SSL_VISION_MAP_H
#include "ssl_map.h"
#include "ssl_vision.pb.h"
#include "xb/detections_t.hpp"

namespace sslb {

struct VisionParams {
    double robot_height = 0.15;   // m, SSL_DetectionRobot.height (robot config)
    double ball_radius = 0.0215;  // m, z of a ball reported without one
    int max_robots = 64;          // per frame and team, more are dropped (counted)
    int max_balls = 16;
};

/* Entries with a bad team or non-finite numbers are left out (counted). */
void detections_to_ssl(const xb::detections_t &d, const VisionParams &p, ssl::SSL_DetectionFrame *f, Problems *pr);

/* false (reason in pr) when the frame itself is unusable: bad times or
 * camera id.  Bad entries are dropped and counted. */
bool ssl_to_detections(const ssl::SSL_DetectionFrame &f, const VisionParams &p, int64_t recv_utime, int64_t seq,
                       xb::detections_t *d, Problems *pr);

} // namespace sslb
#endif
