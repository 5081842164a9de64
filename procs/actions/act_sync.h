/* Frame order between a frame-driven regie and actions (docs/DEVELOPING.md
 * "Lockstep"): regie answers OBJECTS(F) with ACTIONS_<team> carrying
 * frame_utime F; the commands actions sends for F must come from those
 * actions, never from whichever message arrived first.  So while a regie is
 * answering frames (an ACTIONS with frame_utime set came within the last
 * 0.5 s of the set's clock), OBJECTS(F) waits until ACTIONS for F (or a later
 * frame) is in; a regie that skips a frame costs one frame's wait, since the
 * next OBJECTS lets the held one go.  Without such a regie (actions-cmd, a
 * person, tests) every OBJECTS is answered at once.  Pure. */
#ifndef ACT_SYNC_H
#define ACT_SYNC_H
#include <stdbool.h>
#include <stdint.h>

typedef struct {
    int64_t regie_utime;   /* set clock of the last frame-driven ACTIONS (0: none yet) */
    int64_t actions_frame; /* newest frame_utime of ACTIONS */
} act_sync_t;

/* An ACTIONS message arrived at now (frame_utime 0: not frame-driven). */
void act_sync_actions(act_sync_t *s, int64_t frame_utime, int64_t now);
/* May OBJECTS of frame objects_frame be answered now? */
bool act_sync_ready(const act_sync_t *s, int64_t objects_frame, int64_t now);
#endif
