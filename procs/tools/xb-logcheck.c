/* xb-logcheck LOG...: reads each LCM log to its end with the checked reader
 * (lib/xb_logread.h) and prints what it holds and what was lost:
 *   logs/x.lcm: 15116 events; 1 damaged region (first at byte 1234: ...), 1 event and 57 bytes lost
 * Exit status 0, 3 when any log lost events or bytes, 1 when one cannot be read.
 * --channels prints the events per channel as well. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "xb_logread.h"

#define MAX_CHANNELS 128

typedef struct {
    char name[XB_LOG_MAX_CHANNEL + 1];
    long n;
} chan_t;

static void count(chan_t *c, int *nc, const char *name)
{
    for (int i = 0; i < *nc; i++)
        if (!strcmp(c[i].name, name)) {
            c[i].n++;
            return;
        }
    if (*nc < MAX_CHANNELS) {
        snprintf(c[*nc].name, sizeof c[*nc].name, "%s", name);
        c[(*nc)++].n = 1;
    }
}

int main(int argc, char **argv)
{
    int rc = 0, first = 1, per_channel = 0;
    if (argc > 1 && !strcmp(argv[1], "--channels"))
        per_channel = 1, first = 2;
    if (first >= argc || !strcmp(argv[first], "--help")) {
        fprintf(first >= argc ? stderr : stdout, "usage: xb-logcheck [--channels] LOG...\n"
                "Reads each LCM log to its end and says what was lost (exit 3 if anything).\n");
        return first >= argc ? 2 : 0;
    }
    static chan_t chans[MAX_CHANNELS];
    for (int i = first; i < argc; i++) {
        xb_logread_t r;
        char line[512];
        if (xb_logread_open(&r, argv[i], line, sizeof line)) {
            fprintf(stderr, "xb-logcheck: %s\n", line);
            rc = 1;
            continue;
        }
        int nc = 0;
        xb_log_event_t ev;
        int got;
        while ((got = xb_logread_next(&r, &ev)) == 1)
            if (per_channel)
                count(chans, &nc, ev.channel);
        xb_logread_summary(&r, line, sizeof line);
        printf("%s: %s%s\n", argv[i], line, got < 0 ? "; read error" : "");
        for (int k = 0; k < nc; k++)
            printf("  %-24s %ld\n", chans[k].name, chans[k].n);
        if (got < 0)
            rc = 1;
        else if (xb_logread_lost(&r) && rc == 0)
            rc = 3;
        xb_logread_close(&r);
    }
    return rc;
}
