/* Offline replay: DETECTIONS and COMMANDS_* events of an LCM log file
 * through a fresh tracker, OBJECTS and PATHS written to another log file
 * (stamped with their publication utime).  No network, nothing lost: the
 * same input file always gives the same output file.  The log is read with
 * the checked reader (lib/xb_logread.h): damage is skipped and counted.
 * Time sanity as live: the replay's clock is the log's CLOCK (a simulated
 * set) or else each event's log timestamp; a message whose utime is further
 * than max_skew from it is rejected and counted. */
#ifndef TRACKER_LOG_REPLAY_H
#define TRACKER_LOG_REPLAY_H
#include <cstdint>
#include <string>

#include "tracker_config.h"

namespace xbt {

struct ReplayCounts {
    long detections = 0, commands = 0, objects = 0, paths = 0, bad = 0;
    long skewed = 0;          // of bad: utime too far from the log's clock
    bool lost = false;        // the log reader lost events or bytes to damage
    std::string log_summary;  // the reader's account (xb_logread_summary)
};

struct ReplayOptions {
    /* us; -1 = as live: 2 s once the log has shown its CLOCK, off on a
     * wall-clock log (its times need not be this machine's); 0 = off. */
    int64_t max_skew_us = -1;
};

/* Returns 0, or -1 with a one-line reason in err (file not readable or
 * writable).  Malformed events are counted in counts->bad and reported on
 * stderr. */
int replay_log(const char *in, const char *out, const Config &cfg, ReplayCounts *counts, std::string *err,
               const ReplayOptions &opt = ReplayOptions());

} // namespace xbt
#endif
