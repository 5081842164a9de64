/* When a frame's commands are complete, so the radio pushes them at once
 * (DESIGN.md §8, docs/radio.md "Frames").  Agents stamp their COMMANDS with
 * the frame_utime of the OBJECTS they answer.
 *   Real time: the agents expected for a frame are those that sent
 *   frame-driven commands within `forget`; a frame is complete when each of
 *   them has sent its commands for it, or `deadline` after its first
 *   commands arrived, or when a later frame's commands arrive.
 *   Lockstep: the agents are the LOCKSTEP members that publish COMMANDS_*; a
 *   frame (learnt from any member's ANSWER) is complete when each of them has
 *   answered it or is gone (LEAVE, MISSING) — no deadline, the simulated time
 *   stands still meanwhile.
 * Pure: messages and times (µs, the set's clock) in, decisions out. */
#ifndef RADIO_FRAMES_H
#define RADIO_FRAMES_H
#include <stdbool.h>
#include <stdint.h>

#include "xb_lockstep.h"

#define RADIO_MAX_AGENTS 16

typedef struct {
    char source[64];
    int64_t frame, heard; /* newest frame it answered; when (set's clock) */
} radio_agent_t;

typedef struct {
    bool lockstep;
    int64_t deadline_us, forget_us;
    radio_agent_t agent[RADIO_MAX_AGENTS];
    int num_agents, next_evict;
    xb_ls_set_t members;   /* lockstep */
    int64_t pending;       /* newest frame with commands (or answers) not pushed yet, 0 = none */
    int64_t pending_since; /* when its first commands arrived */
    int64_t pushed;        /* newest frame pushed */
    int64_t late;          /* frames pushed at the deadline, an agent still missing */
} radio_frames_t;

void radio_frames_init(radio_frames_t *f, bool lockstep, double deadline_s, double forget_s);
/* An agent's commands for frame (0 = not frame-driven), received at now. */
void radio_frames_command(radio_frames_t *f, const char *source, int64_t frame, int64_t now);
/* Lockstep: one LOCKSTEP message. */
void radio_frames_lockstep(radio_frames_t *f, const xb_lockstep_t *m);
/* The frame to push now, or 0.  A returned frame counts as pushed. */
int64_t radio_frames_due(radio_frames_t *f, int64_t now);
/* Real time: when the pending frame is due at the latest (0: none). */
int64_t radio_frames_deadline(const radio_frames_t *f);
#endif
