/* Checked decoding for the C++ bindings (see xb_msg.h): the bytes are
 * validated against the schema of T before T::decode runs, so a malformed
 * message is a false return with the reason, never an exception, a crash or
 * a huge allocation. */
#ifndef XB_MSG_HPP
#define XB_MSG_HPP
#include <string>

#include "xb_msg.h"

namespace xb {

template <typename T>
const xb_msg_type_t *msg_type()
{
    static const xb_msg_type_t *t = xb_msg_type_by_hash(T::getHash());
    return t;
}

template <typename T>
bool checked_decode(const void *data, int len, T *out, std::string *why)
{
    char reason[256];
    const xb_msg_type_t *t = msg_type<T>();
    if (!t) {
        *why = std::string(T::getTypeName()) + ": not in the schema";
        return false;
    }
    if (xb_msg_check(t, data, len, reason, sizeof reason) < 0) {
        *why = reason;
        return false;
    }
    if (out->decode(data, 0, len) != len) {
        *why = std::string(t->name) + ": decoder disagrees with the schema";
        return false;
    }
    return true;
}

} // namespace xb
#endif
