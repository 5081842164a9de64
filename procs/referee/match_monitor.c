/* match-monitor: one status line a second of a running match, from REFEREE
 * and REGIE_STATE_<team>:
 *   12:00:01 1st half 2:31 | YELLOW bold 1:0 BLUE cautious | DIRECT_FREE_BLUE ball over the touch line ... |
 *   Y attack/attacking B swarm/defensive | fouls 0/2
 * --until-end: exit 0 once the referee says the match is over (POST_GAME). */
#include <getopt.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "match_names.h"
#include "xb_msg.h"
#include "xb_msg_types.h"
#include "xb_proc.h"
#include "xb_referee_t.h"
#include "xb_regie_state_t.h"

typedef struct {
    xb_proc_t proc;
    bool have_ref, until_end;
    int stage, command, score[2], fouls[2];
    int64_t stage_left;
    char names[2][32], reason[96];
    char play[2][32];
    int stance[2];
    bool have_play[2];
} monitor_t;

static void on_referee(void *user, const char *ch, const void *msg, int64_t recv_utime)
{
    (void)ch, (void)recv_utime;
    monitor_t *mo = user;
    const xb_referee_t *m = msg;
    mo->have_ref = true;
    mo->stage = m->stage, mo->command = m->command, mo->stage_left = m->stage_time_left;
    mo->score[0] = m->yellow.score, mo->score[1] = m->blue.score;
    mo->fouls[0] = m->yellow.foul_counter, mo->fouls[1] = m->blue.foul_counter;
    snprintf(mo->names[0], sizeof mo->names[0], "%s", m->yellow.name);
    snprintf(mo->names[1], sizeof mo->names[1], "%s", m->blue.name);
    snprintf(mo->reason, sizeof mo->reason, "%s", m->reason);
}

static void on_state(void *user, const char *ch, const void *msg, int64_t recv_utime)
{
    (void)recv_utime;
    monitor_t *mo = user;
    const xb_regie_state_t *m = msg;
    int t = !strcmp(ch, "REGIE_STATE_BLUE");
    snprintf(mo->play[t], sizeof mo->play[t], "%s", m->play);
    mo->stance[t] = m->stance;
    mo->have_play[t] = true;
}

static void line(void *ctx, int64_t now)
{
    monitor_t *m = ctx;
    time_t t = (time_t)(now / 1000000);
    char clock[16];
    strftime(clock, sizeof clock, "%H:%M:%S", localtime(&t));
    if (!m->have_ref) {
        printf("%s waiting for REFEREE\n", clock);
        fflush(stdout);
        return;
    }
    long left = (long)(m->stage_left / 1000000);
    const char *stances[3] = {"defensive", "moderate", "attacking"};
    char plays[2][64];
    for (int k = 0; k < 2; k++)
        snprintf(plays[k], sizeof plays[k], "%s/%s", m->have_play[k] ? m->play[k] : "-",
                 m->have_play[k] && m->stance[k] >= 0 && m->stance[k] < 3 ? stances[m->stance[k]] : "-");
    printf("%s %s %ld:%02ld | YELLOW %s %d:%d BLUE %s | %s %s | Y %s B %s | fouls %d/%d\n", clock,
           match_stage_name(m->stage), left / 60, left % 60, m->names[0], m->score[0], m->score[1], m->names[1],
           match_command_name(m->command), m->reason, plays[0], plays[1], m->fouls[0], m->fouls[1]);
    fflush(stdout);
    if (m->until_end && m->stage == XB_REFEREE_T_STAGE_POST_GAME)
        xb_proc_stop();
}

int main(int argc, char **argv)
{
    static monitor_t m;
    const char *url = NULL;
    static const struct option opts[] = {{"until-end", no_argument, 0, 'e'}, {"lcm-url", required_argument, 0, 'u'},
                                         {"help", no_argument, 0, 'h'}, XB_PROC_TIME_LONGOPTS, {0, 0, 0, 0}};
    int o;
    while ((o = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        if (o == 'e')
            m.until_end = true;
        else if (o == 'u')
            url = optarg;
        else if (xb_proc_time_option(o, optarg) > 0)
            continue;
        else {
            fprintf(o == 'h' ? stdout : stderr, "usage: match-monitor [--until-end] [--lcm-url URL]\n"
                                                "One status line a second: time, score, referee state, plays.\n");
            return o == 'h' ? 0 : 2;
        }
    }
    if (xb_proc_init(&m.proc, "match-monitor", url))
        return 1;
    if (xb_proc_subscribe(&m.proc, "REFEREE", XB_MSG(referee_t), on_referee, &m) ||
        xb_proc_subscribe(&m.proc, "REGIE_STATE_.*", XB_MSG(regie_state_t), on_state, &m)) {
        xb_proc_destroy(&m.proc);
        return 1;
    }
    xb_proc_add_timer(&m.proc, 1.0, line, &m);
    int rc = xb_proc_run(&m.proc);
    xb_proc_destroy(&m.proc);
    return rc ? 1 : 0;
}
