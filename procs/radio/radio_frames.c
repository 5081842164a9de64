#include "radio_frames.h"

#include <stdio.h>
#include <string.h>

void radio_frames_init(radio_frames_t *f, bool lockstep, double deadline_s, double forget_s)
{
    memset(f, 0, sizeof *f);
    f->lockstep = lockstep;
    f->deadline_us = (int64_t)(deadline_s * 1e6);
    f->forget_us = (int64_t)(forget_s * 1e6);
    xb_ls_init(&f->members);
}

static radio_agent_t *agent(radio_frames_t *f, const char *source)
{
    for (int i = 0; i < f->num_agents; i++)
        if (!strcmp(f->agent[i].source, source))
            return &f->agent[i];
    radio_agent_t *a;
    if (f->num_agents < RADIO_MAX_AGENTS) {
        a = &f->agent[f->num_agents++];
    } else { /* a flood of invented names recycles the table */
        a = &f->agent[f->next_evict];
        f->next_evict = (f->next_evict + 1) % RADIO_MAX_AGENTS;
    }
    memset(a, 0, sizeof *a);
    snprintf(a->source, sizeof a->source, "%s", source);
    return a;
}

/* A frame newer than any pushed is now the one to complete. */
static void note_frame(radio_frames_t *f, int64_t frame, int64_t now)
{
    if (frame <= f->pushed || frame <= f->pending)
        return;
    if (!f->pending)
        f->pending_since = now;
    f->pending = frame;
}

void radio_frames_command(radio_frames_t *f, const char *source, int64_t frame, int64_t now)
{
    if (frame <= 0)
        return;
    radio_agent_t *a = agent(f, source);
    if (frame > a->frame)
        a->frame = frame;
    a->heard = now;
    note_frame(f, frame, now);
}

void radio_frames_lockstep(radio_frames_t *f, const xb_lockstep_t *m)
{
    xb_ls_take(&f->members, m, f->pending, 0);
    if (m->kind == XB_LOCKSTEP_T_KIND_ANSWER)
        note_frame(f, m->frame_utime, 0);
}

static bool complete(const radio_frames_t *f, int64_t now)
{
    if (f->lockstep)
        return xb_ls_owing(&f->members, f->pending, "COMMANDS_", NULL, 0) == 0;
    for (int i = 0; i < f->num_agents; i++) {
        const radio_agent_t *a = &f->agent[i];
        if (now - a->heard <= f->forget_us && a->frame < f->pending)
            return false;
    }
    return true;
}

int64_t radio_frames_due(radio_frames_t *f, int64_t now)
{
    if (!f->pending)
        return 0;
    bool done = complete(f, now);
    if (!done && (f->lockstep || now < radio_frames_deadline(f)))
        return 0;
    f->late += !done;
    f->pushed = f->pending;
    f->pending = 0;
    return f->pushed;
}

int64_t radio_frames_deadline(const radio_frames_t *f)
{
    return f->pending && !f->lockstep ? f->pending_since + f->deadline_us : 0;
}
