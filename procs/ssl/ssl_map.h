/* Shared pieces of the LCM <-> SSL protobuf mappings (ssl_*_map.h): team
 * numbers, unit and time conversions, and the problem list every decoder
 * fills instead of failing on the first bad entry.
 *
 * Contract of every mapping: pure functions of their inputs (message times
 * come in as arguments, never from a clock), no global state.  A decoder
 * (SSL -> LCM) validates every number before it uses it: a non-finite or
 * out-of-range value drops that entry (or the whole message where nothing
 * would remain meaningful) and adds one line to the Problems. */
#ifndef SSL_MAP_H
#define SSL_MAP_H
#include <cmath>
#include <cstdint>
#include <string>

#include "ssl_common.pb.h"
#include "xb_sane.h"

namespace sslb {

struct Problems {
    int64_t count = 0;
    std::string last;
    void add(const std::string &why)
    {
        count++;
        last = why;
    }
};

constexpr int kYellow = 0, kBlue = 1;   // our team numbers (DESIGN.md §2)
constexpr int kMaxRobotId = 15;          // eq. 4.2: 16 ids per team
constexpr double kMaxCoord = XB_SANE_MAX_COORD; // m: anything farther is not on a field (xb_sane.h)
constexpr int64_t kMaxUtime = INT64_C(1) << 53;  // exact in a double of seconds * 1e6

inline ssl::Team team_to_ssl(int team) { return team == kBlue ? ssl::BLUE : ssl::YELLOW; }
/* -1 for UNKNOWN or a value outside the enum. */
inline int team_from_ssl(int t) { return t == ssl::YELLOW ? kYellow : t == ssl::BLUE ? kBlue : -1; }
inline bool valid_team(int team) { return team == kYellow || team == kBlue; }
inline bool valid_id(int64_t id) { return id >= 0 && id <= kMaxRobotId; }

inline bool finite_coord(double v) { return std::isfinite(v) && std::fabs(v) <= kMaxCoord; }

/* Unix seconds (double) <-> microseconds; false for a time that is not one. */
inline double utime_to_s(int64_t utime) { return (double)utime * 1e-6; }
inline bool s_to_utime(double s, int64_t *utime)
{
    if (!std::isfinite(s) || s < 0 || s * 1e6 >= (double)kMaxUtime)
        return false;
    *utime = std::llround(s * 1e6);
    return true;
}

/* Clamps to the int32 / uint32 range the SSL fields hold. */
inline int32_t clamp_i32(int64_t v) { return v > INT32_MAX ? INT32_MAX : v < INT32_MIN ? INT32_MIN : (int32_t)v; }
inline uint32_t clamp_u32(int64_t v) { return v < 0 ? 0 : v > (int64_t)UINT32_MAX ? UINT32_MAX : (uint32_t)v; }

} // namespace sslb
#endif
