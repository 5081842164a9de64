/* libFuzzer target: any bytes as each kind of SSL datagram we receive
 * (vision, tracked, referee, simulator command, robot control), through the
 * same decoders as ssl-bridge.  Whatever they accept must be sane: ids
 * 0..15, finite coordinates, counts that match the arrays. */
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "ssl_packets.h"

static void check(bool ok)
{
    if (!ok)
        abort();
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t len)
{
    sslb::Problems pr;
    sslb::VisionParams vp;
    sslb::VisionDecoded v;
    if (sslb::decode_vision(data, len, vp, 1, 0, &v, &pr) && v.has_detections) {
        const xb::detections_t &d = v.detections;
        check(d.num_robots == (int)d.robots.size() && d.num_balls == (int)d.balls.size());
        for (const auto &r : d.robots)
            check(sslb::valid_id(r.id) && sslb::valid_team(r.team) && sslb::finite_coord(r.x) &&
                  sslb::finite_coord(r.y) && std::isfinite(r.phi) && r.confidence >= 0 && r.confidence <= 1);
        for (const auto &b : d.balls)
            check(sslb::finite_coord(b.x) && sslb::finite_coord(b.y) && sslb::finite_coord(b.z));
    }
    xb::objects_t o;
    if (sslb::decode_tracked(data, len, sslb::TrackedParams{}, 1, 0, &o, &pr)) {
        check(o.num_robots == (int)o.robots.size());
        for (const auto &r : o.robots)
            check(sslb::valid_id(r.id) && sslb::valid_team(r.team) && sslb::finite_coord(r.x) &&
                  std::isfinite(r.vx));
    }
    xb::referee_t r;
    if (sslb::decode_referee(data, len, 0, &r, &pr))
        check(r.stage >= 0 && r.stage <= 13 && r.command >= 0 && r.command <= 17);
    ssl::SimulatorCommand sc;
    if (sslb::parse_packet(data, len, &sc, "sim", &pr)) {
        ssl::SimulatorResponse resp;
        xb::sim_control_t c;
        sslb::ssl_to_sim_control(sc, 1, 0, &c, &resp, &pr);
        check(c.num_robots == (int)c.robots.size());
        for (const auto &t : c.robots)
            check(sslb::valid_id(t.id) && sslb::finite_coord(t.x) && std::isfinite(t.phi));
    }
    ssl::RobotControl rc;
    if (sslb::parse_packet(data, len, &rc, "rc", &pr)) {
        ssl::RobotControlResponse resp;
        xb::robot_cmd_t c;
        auto pose = [](int, int id, double *phi) {
            *phi = id * 0.3;
            return id % 2 == 0;
        };
        sslb::ssl_to_commands(rc, 1, sslb::SimParams{}, pose, 1, 0, &c, &resp, &pr);
        check(c.num_commands == (int)c.commands.size());
        for (const auto &k : c.commands)
            check(sslb::valid_id(k.id) && std::isfinite(k.vx) && std::fabs(k.vx) <= 10.0 && std::isfinite(k.omega));
    }
    return 0;
}
