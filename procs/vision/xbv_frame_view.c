/* The in-place decoding of xbv_frame_view.h, field by field as the generated xb_frame_t_decode does. */
#include "xbv_frame_view.h"

int xbv_frame_view(const void *buf, int len, xb_frame_t *f, const char **why)
{
    int64_t hash;
    int pos = 0, n;
    *why = "truncated header";
    if (!buf || len < 8 || __int64_t_decode_array(buf, 0, len, &hash, 1) != 8)
        return -1;
    if (hash != __xb_frame_t_get_hash()) {
        *why = "not an xb.frame_t (fingerprint)";
        return -1;
    }
    pos = 8;
#define FIELD(type, member)                                                   \
    if ((n = __##type##_decode_array(buf, pos, len - pos, &f->member, 1)) < 0) \
        return -1;                                                            \
    pos += n;
    FIELD(int64_t, utime)
    FIELD(int64_t, seq)
    FIELD(int16_t, camera_id)
    FIELD(int32_t, width)
    FIELD(int32_t, height)
    FIELD(int32_t, stride)
    FIELD(int8_t, pixel_format)
    FIELD(int32_t, size)
#undef FIELD
    if (f->size < 0 || f->size > len - pos) {
        *why = f->size < 0 ? "negative data size" : "data size beyond the message";
        return -1;
    }
    f->data = (uint8_t *)buf + pos;
    *why = "";
    return 0;
}
