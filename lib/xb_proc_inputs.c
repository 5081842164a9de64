/* The record of consumed inputs (xb_proc.h, docs/DEVELOPING.md "Replay"):
 * every message of a recording subscription that passed the checks is noted
 * as (channel, FNV-1a 64 of its bytes) in the order it was handed to the
 * handler; xb_proc_inputs_flush publishes the notes as one INPUTS message.
 * A full record is flushed by itself, so nothing is ever left out. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "xb_inputs_t.h"
#include "xb_msg_types.h"
#include "xb_proc_internal.h"

int64_t xb_input_hash(const void *data, int len)
{
    const uint8_t *b = data;
    uint64_t h = 14695981039346656037ull;
    for (int i = 0; i < len; i++) {
        h ^= b[i];
        h *= 1099511628211ull;
    }
    return (int64_t)h;
}

int xb_proc_record_inputs(xb_proc_t *p)
{
    if (p->num_subs == 0)
        return -1;
    if (!p->inputs && !(p->inputs = calloc(XB_INPUTS_MAX, sizeof *p->inputs)))
        return -1;
    p->subs[p->num_subs - 1].record = true;
    return 0;
}

void xb_proc_inputs_note(xb_proc_t *p, const char *channel, const void *data, int len)
{
    if (p->num_inputs == XB_INPUTS_MAX)
        xb_proc_inputs_flush(p);
    xb_input_ref_t *r = &p->inputs[p->num_inputs++];
    strncpy(r->channel, channel, sizeof r->channel - 1);
    r->channel[sizeof r->channel - 1] = 0;
    r->hash = xb_input_hash(data, len);
}

void xb_proc_inputs_flush(xb_proc_t *p)
{
    if (!p->num_inputs)
        return;
    char *channels[XB_INPUTS_MAX];
    int64_t hashes[XB_INPUTS_MAX];
    for (int i = 0; i < p->num_inputs; i++) {
        channels[i] = p->inputs[i].channel;
        hashes[i] = p->inputs[i].hash;
    }
    xb_inputs_t m = {.utime = xb_proc_now(p), .seq = p->inputs_seq++, .source = p->name, .pid = (int32_t)getpid(),
                     .num_inputs = p->num_inputs, .channel = channels, .hash = hashes};
    xb_proc_publish(p, "INPUTS", XB_MSG(inputs_t), &m);
    p->num_inputs = 0;
}

void xb_proc_inputs_free(xb_proc_t *p)
{
    free(p->inputs);
    p->inputs = NULL;
    p->num_inputs = 0;
}
