/* Decoding an LCM message from bytes we did not write (subscriptions, log
 * files): through the schema check of lib/xb_msg.h, the one code path of
 * every process, so a malformed count or length is a refusal with its
 * reason, never an exception or a huge allocation. */
#ifndef SSL_LCM_INPUT_H
#define SSL_LCM_INPUT_H
#include <string>

#include "xb_msg.hpp"

namespace sslb {

template <typename T>
bool lcm_decode(const void *data, int len, T *out, std::string *why)
{
    return xb::checked_decode(data, len, out, why);
}

} // namespace sslb
#endif
