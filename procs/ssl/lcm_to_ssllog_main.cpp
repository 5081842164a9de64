/* lcm-to-ssllog: an LCM log of ours -> an SSL log file the league's tools
 * read (ssllog_convert.h).  Gzip-compressed when OUT ends in ".gz". */
#include <getopt.h>

#include <cstdio>

#include "geometry_options.h"
#include "ssllog_convert.h"

static void usage(FILE *f)
{
    fprintf(f,
            "usage: lcm-to-ssllog [options] IN.lcm OUT.log[.gz]\n"
            "  DETECTIONS -> vision 2014 records (with geometry), OBJECTS -> tracker 2020,\n"
            "  REFEREE -> refbox 2013; record time = the message's utime.\n"
            "  --field FILE, --robot FILE, --camera FILE (repeatable)   geometry, as ssl-bridge\n"
            "  --geometry-every N   a geometry record every N frames (default 50)\n"
            "  --help               this text\n");
}

int main(int argc, char **argv)
{
    enum { FIELD = 1, ROBOT, CAMERA, EVERY, HELP };
    static const struct option opts[] = {{"field", required_argument, 0, FIELD},
                                         {"robot", required_argument, 0, ROBOT},
                                         {"camera", required_argument, 0, CAMERA},
                                         {"geometry-every", required_argument, 0, EVERY},
                                         {"help", no_argument, 0, HELP},
                                         {0, 0, 0, 0}};
    sslb::GeometrySources src;
    sslb::ToSslOptions o;
    for (int c; (c = getopt_long(argc, argv, "", opts, nullptr)) != -1;) {
        switch (c) {
        case FIELD: src.field = optarg; break;
        case ROBOT: src.robot = optarg; break;
        case CAMERA: src.cameras.push_back(optarg); break;
        case EVERY:
            o.geometry_every = atoi(optarg);
            if (o.geometry_every < 1) {
                fprintf(stderr, "lcm-to-ssllog: --geometry-every wants a count >= 1\n");
                return 2;
            }
            break;
        case HELP: usage(stdout); return 0;
        default: usage(stderr); return 2;
        }
    }
    if (argc - optind != 2) {
        usage(stderr);
        return 2;
    }
    const char *in_path = argv[optind], *out_path = argv[optind + 1];
    sslb::Geometry g;
    std::string err;
    if (sslb::load_geometry(src, &g, &err) != 0) {
        fprintf(stderr, "lcm-to-ssllog: %s\n", err.c_str());
        return 1;
    }
    o.field = g.field;
    o.robot_radius = g.robot_radius;
    o.cameras = g.cameras;
    o.vision.robot_height = g.robot_height;
    o.vision.ball_radius = g.field.ball_radius;
    o.tracked.uuid = o.referee.source_identifier = sslb::random_uuid();
    lcm_eventlog_t *in = lcm_eventlog_create(in_path, "r");
    if (!in) {
        fprintf(stderr, "lcm-to-ssllog: cannot read LCM log file '%s'\n", in_path);
        return 1;
    }
    char e[256];
    ssl_log_file_t *out = ssl_log_open_write(out_path, e, sizeof e);
    if (!out) {
        lcm_eventlog_destroy(in);
        fprintf(stderr, "lcm-to-ssllog: %s\n", e);
        return 1;
    }
    sslb::ConvertCounts n;
    int rc = sslb::lcm_to_ssl_log(in, out, o, &n, &err);
    lcm_eventlog_destroy(in);
    if (ssl_log_close(out) != 0 && rc == 0) {
        rc = -1;
        err = "cannot write the SSL log";
    }
    if (rc != 0) {
        fprintf(stderr, "lcm-to-ssllog: %s: %s\n", out_path, err.c_str());
        return 1;
    }
    printf("lcm-to-ssllog: %lld DETECTIONS (+%lld geometry), %lld OBJECTS, %lld REFEREE -> %s; %lld other events, "
           "%lld bad%s%s\n",
           (long long)n.detections, (long long)n.geometry, (long long)n.objects, (long long)n.referee, out_path,
           (long long)n.skipped, (long long)n.bad, n.bad ? ", last: " : "", n.last_bad.c_str());
    return 0;
}
