/* ssl-bridge's parameters: addresses of the SSL protocols and the mapping
 * numbers (procs/ssl/ssl-bridge.cfg holds the same defaults as
 * bridge_config_defaults()). */
#ifndef BRIDGE_CONFIG_H
#define BRIDGE_CONFIG_H
#include <string>

namespace sslb {

struct BridgeConfig {
    std::string vision_address, tracked_address, referee_address, sim_host, sim_bind;
    int sim_control_port, blue_port, yellow_port, multicast_ttl, geometry_every;
    double dribbler_rpm, max_speed, max_omega, max_kick, yellow_card_time;
};

BridgeConfig bridge_config_defaults();
/* Every setting of group ssl_bridge is required and checked; 0, or -1 with
 * a reason naming the file and the setting. */
int bridge_config_load(const char *path, BridgeConfig *c, std::string *err);

} // namespace sslb
#endif
