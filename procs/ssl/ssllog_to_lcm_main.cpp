/* ssllog-to-lcm: an SSL log file (the league's recorder, plain or gzip) ->
 * an LCM log of our channels (ssllog_convert.h), for tracker --replay,
 * lcm-logplayer and the viewer. */
#include <getopt.h>

#include <cstdio>
#include <cstring>

#include "ssllog_convert.h"

static void usage(FILE *f)
{
    fprintf(f,
            "usage: ssllog-to-lcm [options] IN.log[.gz] OUT.lcm\n"
            "  vision 2014 records -> DETECTIONS, tracker 2020 -> OBJECTS, refbox 2013 -> REFEREE;\n"
            "  message and event time = record time.\n"
            "  --tracked-channel NAME  channel of the tracked records (default OBJECTS; \"\" = leave them out,\n"
            "                          e.g. to run our own tracker on the detections)\n"
            "  --help                  this text\n");
}

int main(int argc, char **argv)
{
    enum { TRACKED = 1, HELP };
    static const struct option opts[] = {
        {"tracked-channel", required_argument, 0, TRACKED}, {"help", no_argument, 0, HELP}, {0, 0, 0, 0}};
    sslb::ToLcmOptions o;
    for (int c; (c = getopt_long(argc, argv, "", opts, nullptr)) != -1;) {
        switch (c) {
        case TRACKED: o.tracked_channel = optarg; break;
        case HELP: usage(stdout); return 0;
        default: usage(stderr); return 2;
        }
    }
    if (argc - optind != 2) {
        usage(stderr);
        return 2;
    }
    const char *in_path = argv[optind], *out_path = argv[optind + 1];
    char e[512];
    ssl_log_reader_t r;
    ssl_log_file_t *in = ssl_log_open_read(in_path, &r, e, sizeof e);
    if (!in) {
        fprintf(stderr, "ssllog-to-lcm: %s\n", e);
        return 1;
    }
    lcm_eventlog_t *out = lcm_eventlog_create(out_path, "w");
    if (!out) {
        ssl_log_close(in);
        ssl_log_reader_free(&r);
        fprintf(stderr, "ssllog-to-lcm: cannot create LCM log file '%s'\n", out_path);
        return 1;
    }
    int64_t eventnum = 0;
    auto write = [&](const char *channel, int64_t utime, const void *data, int len) {
        lcm_eventlog_event_t ev;
        memset(&ev, 0, sizeof ev);
        ev.eventnum = eventnum++;
        ev.timestamp = utime;
        ev.channellen = (int32_t)strlen(channel);
        ev.channel = const_cast<char *>(channel);
        ev.datalen = len;
        ev.data = const_cast<void *>(data);
        return lcm_eventlog_write_event(out, &ev) == 0;
    };
    sslb::ConvertCounts n;
    int rc = sslb::ssl_log_to_lcm(&r, o, write, &n);
    lcm_eventlog_destroy(out);
    ssl_log_close(in);
    ssl_log_reader_free(&r);
    printf("ssllog-to-lcm: %lld records -> %lld DETECTIONS (%lld geometry seen), %lld %s, %lld REFEREE -> %s; "
           "%lld skipped, %lld bad%s%s\n",
           (long long)r.records, (long long)n.detections, (long long)n.geometry, (long long)n.objects,
           o.tracked_channel.empty() ? "tracked (left out)" : o.tracked_channel.c_str(), (long long)n.referee,
           out_path, (long long)n.skipped, (long long)n.bad, n.bad ? ", last: " : "", n.last_bad.c_str());
    if (rc != 0)
        fprintf(stderr, "ssllog-to-lcm: %s: stopped: %s\n", in_path, n.last_bad.c_str());
    return 0;
}
