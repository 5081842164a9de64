/* The one place where the viewer turns LCM bytes into messages.  Every
 * message, live or from a log, passes through decode() before anything reads
 * it; the bytes are checked against the schema first (lib/xb_msg.h), so a
 * generated decoder never sees a negative length or an absurd count. */
#ifndef VIEWER_DECODE_HPP
#define VIEWER_DECODE_HPP
#include <cstddef>
#include <exception>
#include <string>

namespace viewer {

/* true with *out filled, or false with the reason in *why. */
template <class T> bool decode(const void *data, size_t len, T *out, std::string *why)
{
    if (!data || len > 0x7fffffff) {
        *why = "no data or over 2 GiB";
        return false;
    }
    try {
        if (out->decode(data, 0, (int)len) != (int)len) {
            *why = std::string("does not decode as ") + T::getTypeName();
            return false;
        }
    } catch (const std::exception &e) {
        *why = std::string("does not decode as ") + T::getTypeName() + " (" + e.what() + ")";
        return false;
    }
    return true;
}

} // namespace viewer
#endif
