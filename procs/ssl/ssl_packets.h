/* Whole UDP payloads (or SSL log records) <-> LCM messages: parse with the
 * protobuf classes of our .proto files, refuse what is not a complete
 * message, then map (ssl_*_map.h).  Shared by ssl-bridge, the log converters
 * and the fuzz targets, so every byte from the network or a file goes
 * through these. */
#ifndef SSL_PACKETS_H
#define SSL_PACKETS_H
#include <cstddef>
#include <string>

#include "ssl_geometry.h"
#include "ssl_referee_map.h"
#include "ssl_sim_map.h"
#include "ssl_tracked_map.h"
#include "ssl_vision_map.h"

namespace sslb {

/* Datagrams and log records larger than this are refused before parsing. */
constexpr size_t kMaxPacket = 65536;

/* Parses bytes into m; false with the reason in pr for bytes that are not
 * a protobuf message of that type or lack a required field. */
bool parse_packet(const void *data, size_t len, google::protobuf::MessageLite *m, const char *what, Problems *pr);

struct VisionDecoded {
    bool has_detections = false, has_geometry = false;
    xb::detections_t detections;
    xb_field_params_t field{};   // valid when has_geometry
    int cameras = 0;             // calibrations in the geometry
};

/* false when nothing usable was in the packet (reason in pr). */
bool decode_vision(const void *data, size_t len, const VisionParams &p, int64_t recv_utime, int64_t seq,
                   VisionDecoded *out, Problems *pr);
bool decode_tracked(const void *data, size_t len, const TrackedParams &p, int64_t recv_utime, int64_t seq,
                    xb::objects_t *out, Problems *pr);
bool decode_referee(const void *data, size_t len, int64_t seq, xb::referee_t *out, Problems *pr);

std::string encode_detections(const xb::detections_t &d, const VisionParams &p, Problems *pr);
std::string encode_geometry(const xb_field_params_t &field, double robot_radius,
                            const std::vector<CameraGeometry> &cams);
std::string encode_objects(const xb::objects_t &o, const TrackedParams &p, Problems *pr);
std::string encode_referee(const xb::referee_t &r, const RefereeParams &p, Problems *pr);

} // namespace sslb
#endif
