/* A restarted simulator resumes the match (docs/robustness.md,
 * "Supervision"): the last SIM_TRUTH in the set's log gives every robot's
 * pose and the ball's position and velocity, and its utime the time from
 * which the simulated clock continues.  The robots' controllers start
 * afresh, as after a power cycle; robots at rest.  The log is read with the
 * checked reader, every robot state is checked (xb_sane.h). */
#ifndef SIM_RESUME_H
#define SIM_RESUME_H
#include <cstdint>
#include <string>

#include "scenario.h"

namespace sim {

/* Moves the scenario's robots (matched by team and id) and ball to the last
 * SIM_TRUTH of log; *utime = its time, *first_utime = the first SIM_TRUTH's
 * (where the match began: a --duration counts from there).  0, or -1 with
 * the reason (no readable log, no SIM_TRUTH in it). */
int resume_from_log(const std::string &log, Scenario *sc, int64_t *utime, int64_t *first_utime, std::string *err);

}  // namespace sim
#endif
