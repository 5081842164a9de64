/* Offline replay: a log through a fresh tracker, OBJECTS and PATHS written
 * to another log file (stamped with their publication utime).  No network,
 * nothing lost: the same input file always gives the same output file.
 *
 * Which messages, in which order: where the log holds the live tracker's
 * INPUTS (docs/DEVELOPING.md "Replay"), exactly the DETECTIONS and COMMANDS
 * it consumed, in the order it consumed them — each live instance (a
 * restarted tracker is a new pid) into a fresh tracker, one after another —
 * so the output is the live OBJECTS even where the live tracker lost or
 * reordered messages the logger saw.  Without INPUTS (or with
 * use_inputs = false): the DETECTIONS and COMMANDS_* events in log order.
 *
 * The log is read with the checked reader (lib/xb_logread.h): damage is
 * skipped and counted.  Time sanity as live: the replay's clock is the
 * log's CLOCK (a simulated set) or else each event's log timestamp; it is
 * the tracker's clock for its time guard, and in log order a message whose
 * utime is further than max_skew from it is refused and counted (from
 * INPUTS, what the live tracker consumed had passed its own check). */
#ifndef TRACKER_LOG_REPLAY_H
#define TRACKER_LOG_REPLAY_H
#include <string>

#include "tracker_config.h"

namespace xbt {

struct ReplayCounts {
    long detections = 0, commands = 0, objects = 0, paths = 0, bad = 0;
    long instances = 0;       // live trackers replayed from their INPUTS (0: log order)
    long missing = 0;         // consumed inputs the log does not hold
    long inputs_lost = 0;     // INPUTS messages missing (seq gaps): the replay may differ there
    long skewed = 0;          // of bad: utime too far from the log's clock
    bool lost = false;        // the log reader lost events or bytes to damage
    std::string log_summary;  // the reader's account (xb_logread_summary)
};

struct ReplayOptions {
    bool use_inputs = true;
    std::string inputs_of = "tracker"; // the INPUTS source to follow
    /* us; -1 = as live: 2 s once the log has shown its CLOCK, off on a
     * wall-clock log (its times need not be this machine's); 0 = off. */
    int64_t max_skew_us = -1;
};

/* Returns 0, or -1 with a one-line reason in err (file not readable or
 * writable).  Malformed events are counted in counts->bad and reported on
 * stderr, as are missing inputs. */
int replay_log(const char *in, const char *out, const Config &cfg, ReplayCounts *counts, std::string *err,
               const ReplayOptions &opt = ReplayOptions());

} // namespace xbt
#endif
