/* ssl-bridge's parameters: see bridge_config.h. */
#include "bridge_config.h"

#include <libconfig.h>

#include <cmath>

namespace sslb {

BridgeConfig bridge_config_defaults()
{
    BridgeConfig c;
    c.vision_address = "224.5.23.2:10006";
    c.tracked_address = "224.5.23.2:10010";
    c.referee_address = "224.5.23.1:10003";
    c.sim_host = "127.0.0.1";
    c.sim_bind = "0.0.0.0";
    c.sim_control_port = 10300;
    c.blue_port = 10301;
    c.yellow_port = 10302;
    c.multicast_ttl = 1;
    c.geometry_every = 50;
    c.dribbler_rpm = 3000.0;
    c.max_speed = 10.0;
    c.max_omega = 50.0;
    c.max_kick = 20.0;
    c.yellow_card_time = 120.0;
    return c;
}

namespace {

struct Reader {
    config_t cfg;
    const char *path;
    std::string err;
    bool ok = true;

    void fail(const char *key, const char *what)
    {
        if (ok)
            err = std::string(path) + ": ssl_bridge." + key + " " + what;
        ok = false;
    }
    void str(const char *key, std::string *out)
    {
        const char *v = nullptr;
        if (!config_lookup_string(&cfg, (std::string("ssl_bridge.") + key).c_str(), &v))
            return fail(key, "missing or not a string");
        *out = v;
    }
    void integer(const char *key, int lo, int hi, int *out)
    {
        int v = 0;
        if (!config_lookup_int(&cfg, (std::string("ssl_bridge.") + key).c_str(), &v))
            return fail(key, "missing or not an integer");
        if (v < lo || v > hi)
            return fail(key, ("outside " + std::to_string(lo) + ".." + std::to_string(hi)).c_str());
        *out = v;
    }
    void number(const char *key, double *out)
    {
        double v = 0;
        if (!config_lookup_float(&cfg, (std::string("ssl_bridge.") + key).c_str(), &v))
            return fail(key, "missing or not a number (write 3.0, not 3)");
        if (!std::isfinite(v) || v <= 0)
            return fail(key, "must be positive");
        *out = v;
    }
};

} // namespace

int bridge_config_load(const char *path, BridgeConfig *c, std::string *err)
{
    Reader r;
    r.path = path;
    config_init(&r.cfg);
    if (!config_read_file(&r.cfg, path)) {
        *err = config_error_type(&r.cfg) == CONFIG_ERR_FILE_IO
                   ? std::string("cannot read config file ") + path
                   : std::string(path) + ":" + std::to_string(config_error_line(&r.cfg)) + ": " +
                         config_error_text(&r.cfg);
        config_destroy(&r.cfg);
        return -1;
    }
    BridgeConfig n = *c;
    r.str("vision_address", &n.vision_address);
    r.str("tracked_address", &n.tracked_address);
    r.str("referee_address", &n.referee_address);
    r.str("sim_host", &n.sim_host);
    r.str("sim_bind", &n.sim_bind);
    r.integer("sim_control_port", 1, 65535, &n.sim_control_port);
    r.integer("blue_port", 1, 65535, &n.blue_port);
    r.integer("yellow_port", 1, 65535, &n.yellow_port);
    r.integer("multicast_ttl", 0, 255, &n.multicast_ttl);
    r.integer("geometry_every", 1, 1000000, &n.geometry_every);
    r.number("dribbler_rpm", &n.dribbler_rpm);
    r.number("max_speed", &n.max_speed);
    r.number("max_omega", &n.max_omega);
    r.number("max_kick", &n.max_kick);
    r.number("yellow_card_time", &n.yellow_card_time);
    const config_setting_t *g = config_lookup(&r.cfg, "ssl_bridge");
    if (r.ok && g && config_setting_length(g) != 15)
        r.fail("*", "has settings this version does not know");
    config_destroy(&r.cfg);
    if (!r.ok) {
        *err = r.err;
        return -1;
    }
    *c = n;
    return 0;
}

} // namespace sslb
