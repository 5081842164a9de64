/* Offline replay: DETECTIONS and COMMANDS_* events of an LCM log file
 * through a fresh tracker, OBJECTS and PATHS written to another log file
 * (stamped with their publication utime).  No network, nothing lost: the
 * same input file always gives the same output file. */
#ifndef TRACKER_LOG_REPLAY_H
#define TRACKER_LOG_REPLAY_H
#include <string>

#include "tracker_config.h"

namespace xbt {

struct ReplayCounts {
    long detections = 0, commands = 0, objects = 0, paths = 0, bad = 0;
};

/* Returns 0, or -1 with a one-line reason in err (file not readable or
 * writable).  Malformed events are counted in counts->bad and reported on
 * stderr. */
int replay_log(const char *in, const char *out, const Config &cfg, ReplayCounts *counts, std::string *err);

} // namespace xbt
#endif
