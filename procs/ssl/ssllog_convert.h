/* LCM log files <-> SSL log files (the league's format, ssl_log.h).
 *
 * LCM -> SSL: DETECTIONS become vision 2014 records (with a geometry record
 * before the first frame and every geometry_every frames after), OBJECTS
 * tracker 2020 records, REFEREE refbox 2013 records; the record time is the
 * message's utime (the set's clock; the LCM event time if it has none),
 * us -> ns.  Other channels are not in the SSL format.
 * SSL -> LCM: the reverse, each message's utime = the record time; records
 * of the legacy 2010 vision protocol, blank and index records are skipped;
 * "unknown" records are tried as vision, referee, tracked in that order.  A
 * record time before the previous one by more than a day, after it by more
 * than a day, or negative is refused (counted), as is every malformed record. */
#ifndef SSLLOG_CONVERT_H
#define SSLLOG_CONVERT_H
#include <lcm/eventlog.h>

#include <string>

#include "ssl_log.h"
#include "ssl_packets.h"

namespace sslb {

struct ConvertCounts {
    int64_t detections = 0, geometry = 0, objects = 0, referee = 0, skipped = 0, bad = 0;
    std::string last_bad;
};

struct ToSslOptions {
    VisionParams vision;
    TrackedParams tracked;
    RefereeParams referee;
    xb_field_params_t field{};
    double robot_radius = 0.09;
    std::vector<CameraGeometry> cameras;
    int geometry_every = 50;
};

/* 0, or -1 with the reason (naming the file) in err. */
int lcm_to_ssl_log(lcm_eventlog_t *in, ssl_log_file_t *out, const ToSslOptions &o, ConvertCounts *n,
                   std::string *err);

struct ToLcmOptions {
    VisionParams vision;
    TrackedParams tracked;
    std::string tracked_channel = "OBJECTS";  // "" = leave tracked records out
};

/* Writes one event: (channel, utime, bytes); false stops the conversion. */
using LcmOut = std::function<bool(const char *channel, int64_t utime, const void *data, int len)>;

/* Feeds every record of r to out; returns 0 when the input ended cleanly,
 * 1 when it ended in a bad or truncated record (reason in n->last_bad). */
int ssl_log_to_lcm(ssl_log_reader_t *r, const ToLcmOptions &o, const LcmOut &out, ConvertCounts *n);

} // namespace sslb
#endif
