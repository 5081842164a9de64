/* Whole payloads <-> LCM messages: see ssl_packets.h. */
#include "ssl_packets.h"

namespace sslb {

bool parse_packet(const void *data, size_t len, google::protobuf::MessageLite *m, const char *what, Problems *pr)
{
    if (len > kMaxPacket) {
        pr->add(std::string(what) + ": " + std::to_string(len) + " bytes, more than any SSL packet");
        return false;
    }
    /* Partial parse, then our own check: the full parse would log every
     * malformed packet through protobuf's logger. */
    if (!m->ParsePartialFromArray(data, (int)len)) {
        pr->add(std::string(what) + ": " + std::to_string(len) + " bytes that are not a " + m->GetTypeName());
        return false;
    }
    if (!m->IsInitialized()) {
        pr->add(std::string(what) + ": " + m->GetTypeName() + " missing " + m->InitializationErrorString());
        return false;
    }
    return true;
}

bool decode_vision(const void *data, size_t len, const VisionParams &p, int64_t recv_utime, int64_t seq,
                   VisionDecoded *out, Problems *pr)
{
    ssl::SSL_WrapperPacket w;
    out->has_detections = out->has_geometry = false;
    if (!parse_packet(data, len, &w, "vision packet", pr))
        return false;
    if (w.has_detection())
        out->has_detections = ssl_to_detections(w.detection(), p, recv_utime, seq, &out->detections, pr);
    if (w.has_geometry()) {
        out->has_geometry = ssl_to_field(w.geometry().field(), &out->field, pr);
        out->cameras = w.geometry().calib_size();
    }
    if (!w.has_detection() && !w.has_geometry())
        pr->add("vision packet with neither detection nor geometry");
    return out->has_detections || out->has_geometry;
}

bool decode_tracked(const void *data, size_t len, const TrackedParams &p, int64_t recv_utime, int64_t seq,
                    xb::objects_t *out, Problems *pr)
{
    ssl::TrackerWrapperPacket w;
    return parse_packet(data, len, &w, "tracker packet", pr) && ssl_to_objects(w, p, recv_utime, seq, out, pr);
}

bool decode_referee(const void *data, size_t len, int64_t seq, xb::referee_t *out, Problems *pr)
{
    ssl::Referee m;
    return parse_packet(data, len, &m, "referee packet", pr) && ssl_to_referee(m, seq, out, pr);
}

std::string encode_detections(const xb::detections_t &d, const VisionParams &p, Problems *pr)
{
    ssl::SSL_WrapperPacket w;
    detections_to_ssl(d, p, w.mutable_detection(), pr);
    return w.SerializeAsString();
}

std::string encode_geometry(const xb_field_params_t &field, double robot_radius,
                            const std::vector<CameraGeometry> &cams)
{
    ssl::SSL_WrapperPacket w;
    geometry_to_ssl(field, robot_radius, cams, w.mutable_geometry());
    return w.SerializeAsString();
}

std::string encode_objects(const xb::objects_t &o, const TrackedParams &p, Problems *pr)
{
    ssl::TrackerWrapperPacket w;
    objects_to_ssl(o, p, &w, pr);
    return w.SerializeAsString();
}

std::string encode_referee(const xb::referee_t &r, const RefereeParams &p, Problems *pr)
{
    ssl::Referee m;
    referee_to_ssl(r, p, &m, pr);
    return m.SerializeAsString();
}

} // namespace sslb
