#include "act_sync.h"

#define REGIE_GONE_US 500000

void act_sync_actions(act_sync_t *s, int64_t frame_utime, int64_t now)
{
    if (frame_utime == 0)
        return;
    s->regie_utime = now;
    if (frame_utime > s->actions_frame)
        s->actions_frame = frame_utime;
}

bool act_sync_ready(const act_sync_t *s, int64_t objects_frame, int64_t now)
{
    const bool regie = s->regie_utime != 0 && now - s->regie_utime <= REGIE_GONE_US;
    return !regie || s->actions_frame >= objects_frame;
}
