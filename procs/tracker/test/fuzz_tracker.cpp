/* libFuzzer target: arbitrary bytes as a sequence of records (kind byte,
 * 16-bit length, payload) into a fresh tracker: even kinds are encoded
 * DETECTIONS (through the checked decoder), odd kinds one robot's command
 * built field by field from the payload (the nested arrays of robot_cmd_t
 * would let the decoder allocate without bound).  Everything that would be
 * published is encoded; no crash, no sanitizer report, no non-finite pose. */
#include <cmath>
#include <cstdint>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "../tracker_io.h"

namespace {

void check_states(const xb::objects_t &o)
{
    for (const xb::robot_state_t &r : o.robots)
        if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.phi))
            abort();
    if (o.ball.valid && (!std::isfinite(o.ball.x) || !std::isfinite(o.ball.y)))
        abort();
}

void check_states(const xb::paths_t &) {}

/* What would be published must encode, and hold finite poses. */
template <typename T>
void check(const T &msg)
{
    check_states(msg);
    std::vector<uint8_t> buf(msg.getEncodedSize());
    if (msg.encode(buf.data(), 0, (int)buf.size()) < 0)
        abort();
}

} // namespace

/* A command from payload bytes: team, id, level, then vx, vy, omega. */
xb::robot_cmd_t command_from(const uint8_t *p, size_t len)
{
    xb::robot_cmd_t c{};
    uint8_t raw[3 + 3 * sizeof(double)] = {};
    memcpy(raw, p, std::min(len, sizeof raw));
    c.utime = 1700000000000000LL + (int64_t)raw[2] * 20000;
    c.team = (int8_t)(raw[0] % 3);
    xb::robot_command_t rc{};
    rc.id = (int8_t)raw[1];
    rc.level = (int8_t)(raw[2] % 9);
    memcpy(&rc.vx, raw + 3, 8);
    memcpy(&rc.vy, raw + 11, 8);
    memcpy(&rc.omega, raw + 19, 8);
    c.commands.push_back(rc);
    c.num_commands = 1;
    return c;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    xbt::Tracker t(xbt::tracker_config_defaults());
    std::vector<std::string> problems;
    size_t i = 0;
    while (i + 3 <= size) {
        int kind = data[i];
        size_t len = (size_t)data[i + 1] | (size_t)data[i + 2] << 8;
        i += 3;
        if (len > size - i)
            len = size - i;
        if (kind & 1) {
            std::string why;
            t.add_commands(command_from(data + i, len), &why);
        } else {
            xb::detections_t d;
            std::string why;
            if (xbt::decode_input(data + i, (int)len, &d, &why))
                xbt::tracker_feed(&t, d, d.utime, &problems, [](const char *, const auto &msg) { check(msg); });
        }
        i += len;
    }
    return 0;
}
