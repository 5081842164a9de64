#include "xb_types_table.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "xb_action_cmd_t.h"
#include "xb_detections_t.h"
#include "xb_formation_t.h"
#include "xb_frame_t.h"
#include "xb_objects_t.h"
#include "xb_paths_t.h"
#include "xb_proc_status_t.h"
#include "xb_radio_packet_t.h"
#include "xb_robot_cmd_t.h"
#include "xb_robot_status_t.h"
#include "xb_segments_t.h"
#include "xb_sim_truth_t.h"
#include "xb_user_cmd_t.h"

/* X(type): every type that is published on a channel (nested types are
 * covered through their parents). */
#define XB_CHANNEL_TYPES(X) \
    X(frame_t) X(segments_t) X(detections_t) X(objects_t) X(paths_t) X(action_cmd_t) X(robot_cmd_t) \
    X(radio_packet_t) X(robot_status_t) X(user_cmd_t) X(formation_t) X(sim_truth_t) X(proc_status_t)

#define ROUNDTRIP(T)                                                            \
    static int roundtrip_##T(const void *buf, int len)                        \
    {                                                                           \
        xb_##T m;                                                               \
        if (xb_##T##_decode(buf, 0, len, &m) != len)                            \
            return XB_TYPES_MISMATCH;                                           \
        int n = xb_##T##_encoded_size(&m);                                      \
        void *out = malloc((size_t)n);                                          \
        int ok = n == len && xb_##T##_encode(out, 0, n, &m) == n && !memcmp(out, buf, (size_t)n); \
        free(out);                                                              \
        xb_##T##_decode_cleanup(&m);                                            \
        return ok ? 0 : XB_TYPES_MISMATCH;                                      \
    }
XB_CHANNEL_TYPES(ROUNDTRIP)

typedef struct {
    int64_t (*hash)(void);
    int (*roundtrip)(const void *, int);
} entry_t;

#define ENTRY(T) {__xb_##T##_get_hash, roundtrip_##T},
static const entry_t table[] = {XB_CHANNEL_TYPES(ENTRY)};

int xb_types_roundtrip_check(const void *buf, int len)
{
    if (len < 8)
        return XB_TYPES_UNKNOWN;
    const uint8_t *b = buf;
    uint64_t fp = 0;
    for (int i = 0; i < 8; i++)
        fp = (fp << 8) | b[i];
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        if ((uint64_t)table[i].hash() == fp)
            return table[i].roundtrip(buf, len);
    return XB_TYPES_UNKNOWN;
}
