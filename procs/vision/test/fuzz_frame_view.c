/* libFuzzer target: the in-place FRAME decoder (xbv_frame_view.h) on
 * arbitrary bytes.  When it accepts, the data must lie inside the buffer
 * and the generated decoder must accept too and give the same fields and
 * bytes.  (The generated decoder is only run then, and not for empty data:
 * on a negative size it mallocs and copies "negative" bytes, on size 0 it
 * calls memcpy with NULL, both undefined behaviour.) */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "xbv_frame_view.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > (1u << 24))
        return 0;
    xb_frame_t v, d;
    memset(&d, 0, sizeof d);
    const char *why;
    if (xbv_frame_view(data, (int)size, &v, &why) != 0)
        return 0;
    if (v.data < data || v.data + v.size > data + size)
        abort();
    if (v.size == 0)
        return 0;
    if (xb_frame_t_decode(data, 0, (int)size, &d) < 0)
        abort();
    if (v.utime != d.utime || v.seq != d.seq || v.camera_id != d.camera_id || v.width != d.width ||
        v.height != d.height || v.stride != d.stride || v.pixel_format != d.pixel_format || v.size != d.size ||
        (v.size && memcmp(v.data, d.data, (size_t)v.size) != 0))
        abort();
    xb_frame_t_decode_cleanup(&d);
    return 0;
}
