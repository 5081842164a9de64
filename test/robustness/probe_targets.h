/* What the probe suite knows about each process it probes: the channels it
 * subscribes to (each probed), a valid message of each (the probes' base),
 * and one valid input it answers with a message that identifies it (so
 * "still answering after the probe" is a fact in the answer, not a guess). */
#ifndef PROBE_TARGETS_H
#define PROBE_TARGETS_H
#include <stdbool.h>
#include <stdint.h>

#include "xb_msg.h"

#define PROBE_MAX_INPUTS 12

typedef struct {
    const char *channel;
    const xb_msg_type_t *type;
} probe_input_t;

typedef struct {
    const char *name; /* the process's PROC_STATUS name */
    int num_inputs;
    probe_input_t inputs[PROBE_MAX_INPUTS];
    /* A valid message of input k, now = the wall clock; returns its length. */
    int (*base)(int k, int64_t now, uint8_t *buf, int cap);
    /* The i-th valid follow-up: what to publish on *channel. NULL = the process
     * publishes nothing that answers an input (then only counting and
     * survival are checked). */
    int (*follow)(int64_t i, int64_t now, uint8_t *buf, int cap, const char **channel);
    const char *answer_channel;
    const xb_msg_type_t *answer_type;
    /* Whether a decoded answer_type message answers follow-up i. */
    bool (*answers)(const void *msg, int64_t i);
    /* Value probe v (1, 2, ...) of input k: well-formed, a value out of
     * range; its length, 0 after the last.  NULL = none. */
    int (*value)(int k, int v, int64_t now, uint8_t *buf, int cap, const char **what);
    /* Follow-ups closer than this are one input to the process (the
     * tracker's frame_tolerance): the driver waits, us. */
    int64_t min_gap_us;
    /* Bits (1 << probe_kind) of probes sent but not required to be counted,
     * each with its reason at the target (the viewer's time probes). */
    unsigned uncounted_kinds;
} probe_target_t;

const probe_target_t *probe_target(const char *name);
/* "tracker radio sim vision control xb-monitor" */
const char *probe_target_names(void);
#endif
