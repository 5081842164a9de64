/* ssl-bridge's directions between LCM and the SSL protocols, each on when
 * its flag is set (docs/ssl.md):
 *   vision_out    DETECTIONS -> SSL_WrapperPacket (+ geometry every N frames)
 *   vision_in     SSL_WrapperPacket -> DETECTIONS
 *   tracked_out   OBJECTS -> TrackerWrapperPacket
 *   referee_out   REFEREE -> Referee;  referee_in  Referee -> REFEREE
 *   commands_out  COMMANDS_<team> -> RobotControl to an SSL simulator
 *   sim_control_out  SIM_CONTROL -> SimulatorCommand to an SSL simulator
 *   sim_in        an SSL AI drives our sim: SimulatorCommand -> SIM_CONTROL,
 *                 RobotControl -> COMMANDS_<team> (answered with responses)
 * Every socket is non-blocking and watched through one epoll descriptor, so
 * the process harness's event loop serves them all.  A malformed packet or
 * message is counted (PROC_STATUS.bad_input) and skipped. */
#ifndef BRIDGE_H
#define BRIDGE_H
#include <netinet/in.h>

#include <lcm/lcm-cpp.hpp>
#include <map>
#include <string>
#include <vector>

#include "bridge_config.h"
#include "ssl_packets.h"
#include "xb_proc.h"

namespace sslb {

struct BridgeOptions {
    bool vision_out = false, vision_in = false, tracked_out = false, referee_out = false, referee_in = false,
         commands_out = false, sim_control_out = false, sim_in = false;
    BridgeConfig cfg = bridge_config_defaults();
    VisionParams vision;
    TrackedParams tracked;
    RefereeParams referee;
    SimParams sim;
    xb_field_params_t field{};
    double robot_radius = 0.09;
    std::vector<CameraGeometry> cameras;
};

struct BridgeCounts {
    int64_t packets_in = 0, packets_out = 0, bad = 0, geometry_in = 0, responses_in = 0, peer_errors = 0;
};

class Bridge {
public:
    Bridge(xb_proc_t *proc, lcm::LCM *lcm, const BridgeOptions &o);
    ~Bridge();
    /* Opens the sockets and subscriptions; 0, or -1 with the reason. */
    int open(std::string *err);
    int epoll_fd() const { return epfd_; }
    /* Reads every datagram waiting on any socket. */
    void drain();
    const BridgeCounts &counts() const { return n_; }

private:
    enum Kind { VISION_IN, REFEREE_IN, SIM_CONTROL_IN, BLUE_IN, YELLOW_IN, SIM_REPLY };
    struct Sock {
        int fd;
        Kind kind;
    };
    struct Tx {
        int fd = -1;
        sockaddr_in dst{};
    };

    int add_rx(const std::string &addr, Kind kind, std::string *err);
    int open_tx(const std::string &addr, Tx *tx, std::string *err);
    void send(const Tx &tx, const std::string &bytes);
    void bad(const Problems &pr, int64_t before);
    int64_t now() const;

    void on_packet(const Sock &s, const uint8_t *data, size_t len, const sockaddr_in &from);
    void vision_packet(const uint8_t *data, size_t len);
    void referee_packet(const uint8_t *data, size_t len);
    void sim_control_packet(int fd, const uint8_t *data, size_t len, const sockaddr_in &from);
    void robot_control_packet(int fd, int team, const uint8_t *data, size_t len, const sockaddr_in &from);
    void reply_packet(const uint8_t *data, size_t len);

    template <void (Bridge::*M)(const void *, int, const std::string &)>
    int subscribe(const char *channel, const xb_msg_type_t *type);
    void on_detections(const void *data, int len, const std::string &chan);
    void on_objects(const void *data, int len, const std::string &chan);
    void on_referee(const void *data, int len, const std::string &chan);
    void on_commands(const void *data, int len, const std::string &chan);
    void on_sim_control(const void *data, int len, const std::string &chan);

    xb_proc_t *proc_;
    lcm::LCM *lcm_;
    BridgeOptions o_;
    int epfd_ = -1;
    std::vector<Sock> rx_;
    Tx vision_tx_, tracked_tx_, referee_tx_, blue_tx_, yellow_tx_, control_tx_;
    Problems pr_;
    BridgeCounts n_;
    int64_t frames_out_ = 0;
    std::map<std::string, int64_t> seq_;     // published seq per channel
    std::map<int, double> phi_;               // tracked orientation per team * 16 + id (sim_in)
};

} // namespace sslb
#endif
