#include "script.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "control_cmd.h"
#include "xb_opt.h"

int script_parse_step(int argc, char **argv, double seconds, script_step_t *st, char *err, size_t errlen)
{
    memset(st, 0, sizeof *st);
    st->seconds = seconds;
    size_t used = 0;
    for (int i = 0; i < argc && used < sizeof st->text; i++)
        used += (size_t)snprintf(st->text + used, sizeof st->text - used, "%s%s", i ? " " : "", argv[i]);
    if (argc >= 1 && !strcmp(argv[0], "poses")) {
        st->is_poses = 1;
        if (argc < 2 || argc - 1 > POSE_SEQ_MAX) {
            snprintf(err, errlen, "'poses' needs 1 to %d poses X,Y,PHI_DEG", POSE_SEQ_MAX);
            return -1;
        }
        for (int i = 1; i < argc; i++)
            if (pose_parse(argv[i], &st->poses[i - 1])) {
                snprintf(err, errlen, "'%s' is not a pose X,Y,PHI_DEG", argv[i]);
                return -1;
            }
        st->num_poses = argc - 1;
        return 0;
    }
    int rc = control_parse_command(argc, argv, &st->cmd, &st->track, err, errlen);
    st->cmd.track = &st->track; /* the step owns its element */
    return rc;
}

static int split_words(char *line, char **words, int max)
{
    int n = 0;
    for (char *tok = strtok(line, " \t\r\n"); tok && n < max; tok = strtok(NULL, " \t\r\n"))
        words[n++] = tok;
    return n;
}

int script_load(const char *path, script_t *s, char *err, size_t errlen)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, errlen, "%s: cannot read file", path);
        return -1;
    }
    char line[512], why[200];
    int lineno = 0, rc = 0;
    s->n = 0;
    while (rc == 0 && fgets(line, sizeof line, f)) {
        lineno++;
        char *hash = strchr(line, '#'), *words[SCRIPT_MAX_WORDS + 1];
        if (hash)
            *hash = 0;
        int n = split_words(line, words, SCRIPT_MAX_WORDS + 1);
        if (n == 0)
            continue;
        double secs = 0;
        if (n > SCRIPT_MAX_WORDS)
            snprintf(why, sizeof why, "too many words"), rc = -1;
        else if (xb_parse_double(words[0], 1e-6, 1e7, &secs) || n < 2)
            snprintf(why, sizeof why, "expected SECONDS COMMAND ..."), rc = -1;
        else if (s->n >= SCRIPT_MAX_STEPS)
            snprintf(why, sizeof why, "more than %d steps", SCRIPT_MAX_STEPS), rc = -1;
        else
            rc = script_parse_step(n - 1, words + 1, secs, &s->step[s->n++], why, sizeof why);
        if (rc)
            snprintf(err, errlen, "%s:%d: %s", path, lineno, why);
    }
    fclose(f);
    if (rc == 0 && s->n == 0) {
        snprintf(err, errlen, "%s: no steps", path);
        rc = -1;
    }
    return rc;
}
