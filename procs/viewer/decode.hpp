/* The one place where the viewer turns LCM bytes into messages.  Every
 * message, live or from a log, passes through decode() before anything reads
 * it: xb::checked_decode (lib/xb_msg.hpp) walks the bytes against the schema
 * first, so a generated decoder never sees a negative length or an absurd count;
 * then every double and float must be finite (xb_msg_check_values). */
#ifndef VIEWER_DECODE_HPP
#define VIEWER_DECODE_HPP
#include <cstddef>
#include <string>

#include "xb_msg.hpp"

namespace viewer {

/* true with *out filled, or false with the reason in *why. */
template <class T> bool decode(const void *data, size_t len, T *out, std::string *why)
{
    if (!data || len > 0x7fffffff) {
        *why = "no data or over 2 GiB";
        return false;
    }
    if (!xb::checked_decode(data, (int)len, out, why)) {
        *why = std::string(T::getTypeName()) + ": " + *why;
        return false;
    }
    /* NaN and infinities refused as by every process's harness (docs/robustness.md):
     * a NaN position would be drawn nowhere and poison the stage latencies. */
    char reason[256];
    if (xb_msg_check_values(xb::msg_type<T>(), data, (int)len, reason, sizeof reason) < 0) {
        *why = std::string(T::getTypeName()) + ": " + reason;
        return false;
    }
    return true;
}

} // namespace viewer
#endif
