/* Decoding an LCM message from bytes we did not write (subscriptions, log
 * files).  Until the checked decoder of lib/xb_msg.h is on this branch, the
 * generated C++ decoder runs inside a try block: a negative or absurd count
 * makes it throw (length_error, bad_alloc), which becomes a refusal here. */
#ifndef SSL_LCM_INPUT_H
#define SSL_LCM_INPUT_H
#include <exception>
#include <string>

namespace sslb {

template <typename T>
bool lcm_decode(const void *data, int len, T *out, std::string *why)
{
    try {
        if (out->decode(data, 0, len) == len)
            return true;
        *why = "cannot decode (wrong type, truncated or trailing bytes)";
    } catch (const std::exception &e) {
        *why = std::string("cannot decode: ") + e.what();
    }
    return false;
}

} // namespace sslb
#endif
