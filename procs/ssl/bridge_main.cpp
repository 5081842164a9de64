/* ssl-bridge: our LCM channels <-> the RoboCup SSL protocols, the directions
 * chosen by options (bridge.h, docs/ssl.md).  The thin process: options,
 * configuration, sockets into the harness's event loop. */
#include <getopt.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "bridge.h"
#include "geometry_options.h"

namespace {

void usage(FILE *f)
{
    fprintf(f,
            "usage: ssl-bridge DIRECTION... [options]\n"
            "  Bridges LCM channels and the RoboCup SSL protocols (docs/ssl.md).  Directions:\n"
            "  --vision-out       DETECTIONS -> SSL_WrapperPacket (detections + geometry) to the vision address\n"
            "  --vision-in        SSL_WrapperPacket from the vision address -> DETECTIONS\n"
            "  --tracked-out      OBJECTS -> TrackerWrapperPacket to the tracked address\n"
            "  --referee-out      REFEREE -> SSL Referee to the referee address\n"
            "  --referee-in       SSL Referee from the referee address -> REFEREE\n"
            "  --commands-out     COMMANDS_YELLOW/BLUE -> RobotControl to an SSL simulator (sim host, team ports)\n"
            "  --sim-control-out  SIM_CONTROL -> SimulatorCommand to an SSL simulator (sim host, control port)\n"
            "  --sim-in           an SSL AI drives our sim: SimulatorCommand -> SIM_CONTROL, RobotControl ->\n"
            "                     COMMANDS_BLUE / COMMANDS_YELLOW (global velocities need OBJECTS)\n"
            "Options:\n"
            "  --config FILE      addresses and mapping parameters (default: built in, = procs/ssl/ssl-bridge.cfg)\n"
            "  --vision-address A:P, --tracked-address A:P, --referee-address A:P   override the config\n"
            "  --sim-host IP      the SSL simulator for --commands-out / --sim-control-out\n"
            "  --sim-bind IP      where --sim-in listens (default 0.0.0.0)\n"
            "  --sim-control-port N, --blue-port N, --yellow-port N\n"
            "  --field FILE       field config for the geometry (default config/field-ssl2008.cfg)\n"
            "  --robot FILE       robot config: height and radius (default config/robot-lukas.cfg)\n"
            "  --camera FILE      camera calibration (OpenCV YAML) for the geometry, repeatable: camera 0, 1, ...\n"
            "                     (default: the field config's overhead camera)\n"
            "  --lcm-url URL      LCM provider (default: LCM_DEFAULT_URL)\n"
            "  --help             this text\n");
}

struct Args {
    sslb::BridgeOptions o;
    const char *url = nullptr, *config = nullptr;
    sslb::GeometrySources geo;
    /* command-line overrides, applied after the config file */
    std::vector<std::pair<int, std::string>> overrides;
};

enum {
    VISION_OUT = 1, VISION_IN, TRACKED_OUT, REFEREE_OUT, REFEREE_IN, COMMANDS_OUT, SIM_CONTROL_OUT, SIM_IN, CONFIG,
    VISION_ADDR, TRACKED_ADDR, REFEREE_ADDR, SIM_HOST, SIM_BIND, SIM_CONTROL_PORT, BLUE_PORT, YELLOW_PORT, FIELD,
    ROBOT, CAMERA, URL, HELP
};

int parse(int argc, char **argv, Args *a)
{
    static const struct option opts[] = {
        {"vision-out", no_argument, 0, VISION_OUT}, {"vision-in", no_argument, 0, VISION_IN},
        {"tracked-out", no_argument, 0, TRACKED_OUT}, {"referee-out", no_argument, 0, REFEREE_OUT},
        {"referee-in", no_argument, 0, REFEREE_IN}, {"commands-out", no_argument, 0, COMMANDS_OUT},
        {"sim-control-out", no_argument, 0, SIM_CONTROL_OUT}, {"sim-in", no_argument, 0, SIM_IN},
        {"config", required_argument, 0, CONFIG}, {"vision-address", required_argument, 0, VISION_ADDR},
        {"tracked-address", required_argument, 0, TRACKED_ADDR},
        {"referee-address", required_argument, 0, REFEREE_ADDR}, {"sim-host", required_argument, 0, SIM_HOST},
        {"sim-bind", required_argument, 0, SIM_BIND}, {"sim-control-port", required_argument, 0, SIM_CONTROL_PORT},
        {"blue-port", required_argument, 0, BLUE_PORT}, {"yellow-port", required_argument, 0, YELLOW_PORT},
        {"field", required_argument, 0, FIELD}, {"robot", required_argument, 0, ROBOT},
        {"camera", required_argument, 0, CAMERA}, {"lcm-url", required_argument, 0, URL},
        {"help", no_argument, 0, HELP}, {0, 0, 0, 0}};
    sslb::BridgeOptions &o = a->o;
    for (int c; (c = getopt_long(argc, argv, "", opts, nullptr)) != -1;) {
        switch (c) {
        case VISION_OUT: o.vision_out = true; break;
        case VISION_IN: o.vision_in = true; break;
        case TRACKED_OUT: o.tracked_out = true; break;
        case REFEREE_OUT: o.referee_out = true; break;
        case REFEREE_IN: o.referee_in = true; break;
        case COMMANDS_OUT: o.commands_out = true; break;
        case SIM_CONTROL_OUT: o.sim_control_out = true; break;
        case SIM_IN: o.sim_in = true; break;
        case CONFIG: a->config = optarg; break;
        case FIELD: a->geo.field = optarg; break;
        case ROBOT: a->geo.robot = optarg; break;
        case CAMERA: a->geo.cameras.push_back(optarg); break;
        case URL: a->url = optarg; break;
        case HELP: usage(stdout); exit(0);
        case '?': usage(stderr); return 2;
        default: a->overrides.push_back({c, optarg}); break;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "ssl-bridge: unexpected argument '%s'\n", argv[optind]);
        return 2;
    }
    if (!(o.vision_out || o.vision_in || o.tracked_out || o.referee_out || o.referee_in || o.commands_out ||
          o.sim_control_out || o.sim_in)) {
        fprintf(stderr, "ssl-bridge: no direction given (see --help)\n");
        return 2;
    }
    /* Out and in on one group would feed our own packets back to us. */
    if ((o.vision_out && o.vision_in) || (o.referee_out && o.referee_in) || (o.commands_out && o.sim_in) ||
        (o.sim_control_out && o.sim_in)) {
        fprintf(stderr, "ssl-bridge: a direction and its reverse in one process would loop; use two bridges\n");
        return 2;
    }
    return 0;
}

int port(const std::string &s)
{
    char *end = nullptr;
    long v = strtol(s.c_str(), &end, 10);
    return *end == '\0' && v >= 1 && v <= 65535 ? (int)v : -1;
}

int apply_overrides(Args *a)
{
    sslb::BridgeConfig &c = a->o.cfg;
    for (const auto &[opt, val] : a->overrides) {
        int *p = opt == SIM_CONTROL_PORT ? &c.sim_control_port : opt == BLUE_PORT ? &c.blue_port
                                         : opt == YELLOW_PORT    ? &c.yellow_port
                                                                 : nullptr;
        if (p) {
            if ((*p = port(val)) < 0) {
                fprintf(stderr, "ssl-bridge: port '%s' is not 1..65535\n", val.c_str());
                return 2;
            }
            continue;
        }
        std::string &s = opt == VISION_ADDR ? c.vision_address : opt == TRACKED_ADDR ? c.tracked_address
                         : opt == REFEREE_ADDR ? c.referee_address : opt == SIM_HOST ? c.sim_host : c.sim_bind;
        s = val;
    }
    return 0;
}

int load_geometry(Args *a)
{
    sslb::Geometry g;
    std::string err;
    if (sslb::load_geometry(a->geo, &g, &err) != 0) {
        fprintf(stderr, "ssl-bridge: %s\n", err.c_str());
        return 1;
    }
    a->o.field = g.field;
    a->o.robot_radius = g.robot_radius;
    a->o.vision.robot_height = g.robot_height;
    a->o.vision.ball_radius = g.field.ball_radius;
    a->o.cameras = g.cameras;
    return 0;
}

void on_sockets(void *ctx, int) { static_cast<sslb::Bridge *>(ctx)->drain(); }

} // namespace

int main(int argc, char **argv)
{
    Args a;
    if (int rc = parse(argc, argv, &a))
        return rc;
    std::string err;
    if (a.config && sslb::bridge_config_load(a.config, &a.o.cfg, &err) != 0) {
        fprintf(stderr, "ssl-bridge: %s\n", err.c_str());
        return 1;
    }
    if (int rc = apply_overrides(&a))
        return rc;
    if (int rc = load_geometry(&a))
        return rc;
    sslb::BridgeConfig &c = a.o.cfg;
    a.o.tracked.uuid = a.o.referee.source_identifier = sslb::random_uuid();
    a.o.referee.yellow_card_time = (int64_t)(c.yellow_card_time * 1e6);
    a.o.sim.dribbler_rpm = c.dribbler_rpm;
    a.o.sim.max_speed = c.max_speed;
    a.o.sim.max_omega = c.max_omega;
    a.o.sim.max_kick = c.max_kick;

    xb_proc_t proc;
    if (xb_proc_init(&proc, "ssl-bridge", a.url) != 0)
        return 1;
    int rc = 1;
    {
        lcm::LCM lcm(proc.lcm);
        sslb::Bridge bridge(&proc, &lcm, a.o);
        if (bridge.open(&err) != 0) {
            fprintf(stderr, "ssl-bridge: %s\n", err.c_str());
        } else {
            xb_proc_watch_fd(&proc, bridge.epoll_fd(), on_sockets, &bridge);
            rc = xb_proc_run(&proc) == 0 ? 0 : 1;
            const sslb::BridgeCounts &n = bridge.counts();
            fprintf(stderr, "ssl-bridge: %lld packets in, %lld out, %lld bad, %lld geometry in, %lld simulator errors\n",
                    (long long)n.packets_in, (long long)n.packets_out, (long long)n.bad, (long long)n.geometry_in,
                    (long long)n.peer_errors);
        }
    }
    xb_proc_destroy(&proc);
    return rc;
}
