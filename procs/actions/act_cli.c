#include "act_cli.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "act_core.h"

#define DEG (3.14159265358979323846 / 180)

typedef struct {
    char *err;
    size_t len;
    int failed;
} cli_t;

static void fail(cli_t *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void fail(cli_t *c, const char *fmt, ...)
{
    if (c->failed++)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(c->err, c->len, fmt, ap);
    va_end(ap);
}

static double num(cli_t *c, const char *s)
{
    char *end;
    const double v = strtod(s, &end);
    if (end == s || *end || !isfinite(v))
        fail(c, "'%s' is not a number", s);
    return v;
}

/* "X,Y[,Z...]" into up to n numbers; returns the count. */
static int nums(cli_t *c, const char *s, double *v, int n)
{
    char *buf = strdup(s);
    int k = 0;
    for (char *save = NULL, *t = buf ? strtok_r(buf, ",", &save) : NULL; t; t = strtok_r(NULL, ",", &save)) {
        if (k == n) {
            fail(c, "'%s': more than %d numbers", s, n);
            break;
        }
        v[k++] = num(c, t);
    }
    free(buf);
    return k;
}

static void point(cli_t *c, const char *s, double *x, double *y)
{
    double v[2];
    if (nums(c, s, v, 2) != 2)
        fail(c, "'%s' is not a point X,Y", s);
    *x = v[0], *y = v[1];
}

static int team_of(const char *s)
{
    if (!strcasecmp(s, "YELLOW") || !strcmp(s, "0"))
        return 0;
    if (!strcasecmp(s, "BLUE") || !strcmp(s, "1"))
        return 1;
    return -1;
}

/* "ball" or "TEAM:ID" */
static void object(cli_t *c, const char *s, int8_t *team, int8_t *id)
{
    if (!strcasecmp(s, "ball")) {
        *team = *id = -1;
        return;
    }
    char buf[32];
    snprintf(buf, sizeof buf, "%s", s);
    char *colon = strchr(buf, ':');
    int t = -1;
    long i = -1;
    if (colon) {
        *colon = 0;
        t = team_of(buf);
        char *end;
        i = strtol(colon + 1, &end, 10);
        if (*end)
            i = -1;
    }
    if (t < 0 || i < 0 || i > 15)
        fail(c, "'%s' is neither 'ball' nor TEAM:ID (YELLOW:3)", s);
    *team = (int8_t)t, *id = (int8_t)i;
}

static void set_param(act_cli_action_t *o, int i, double v)
{
    if (i >= ACT_CLI_MAX_PARAMS)
        return;
    while (o->a.num_params <= i)
        o->params[o->a.num_params++] = 0;
    o->params[i] = v;
}

/* key=value options after the positional words; returns the value or NULL. */
static const char *opt(int argc, char **argv, int from, const char *key)
{
    const size_t n = strlen(key);
    for (int i = from; i < argc; i++)
        if (!strncmp(argv[i], key, n) && argv[i][n] == '=')
            return argv[i] + n + 1;
    return NULL;
}

static int positional(int argc, char **argv, int from)
{
    int n = 0;
    for (int i = from; i < argc && !strchr(argv[i], '='); i++)
        n++;
    return n;
}

int act_cli_parse(int argc, char **argv, int team, int id, act_cli_action_t *out, char *err, size_t errlen)
{
    cli_t c = {err, errlen, 0};
    memset(out, 0, sizeof *out);
    xb_robot_action_t *a = &out->a;
    a->id = (int8_t)id;
    a->ref_team = a->ref_id = -1;
    a->params = out->params;
    if (argc < 1) {
        fail(&c, "no action given");
        return -1;
    }
    const char *verb = argv[0];
    const int np = positional(argc, argv, 1);
    char **pos = argv + 1;
    const char *v;
    int flags_at = 3;
    if (!strcmp(verb, "raw")) {
        if (np < 1) {
            fail(&c, "raw needs an action code");
            return -1;
        }
        a->action = (int16_t)num(&c, pos[0]);
    } else {
        const int code = act_action_code(verb);
        if (code < 0 && strcmp(verb, "member")) {
            fail(&c, "unknown action '%s' (actions-cmd --help lists them)", verb);
            return -1;
        }
        a->action = (int16_t)(code < 0 ? XB_ROBOT_ACTION_T_ACTION_FORMATION_MEMBER : code);
    }
    flags_at = act_flags_index(a->action);
    /* words beyond what the action takes are a mistake (an option after the action?) */
    static const int max_words[ACT_NUM_ACTIONS] = {0, 3, 1, 3, 1, 0, 3, 0, 1024, 1, 1};
    const int most = !strcmp(verb, "raw") ? 1 : a->action >= 0 && a->action < ACT_NUM_ACTIONS ? max_words[a->action] : 1;
    for (int i = 1 + np; i < argc; i++)
        if (!strchr(argv[i], '=')) {
            fail(&c, "unexpected '%s' after the key=value options (options go before the action)", argv[i]);
            return -1;
        }
    if (np > most) {
        fail(&c, "%s takes at most %d words before its key=value options, not '%s'", verb, most, pos[most]);
        return -1;
    }
    switch (strcmp(verb, "raw") ? a->action : -1) {
    case XB_ROBOT_ACTION_T_ACTION_STOP:
        break;
    case XB_ROBOT_ACTION_T_ACTION_GOTO:
        if (np < 2)
            fail(&c, "goto X Y [PHI_DEG]");
        else {
            a->target_x = num(&c, pos[0]);
            a->target_y = num(&c, pos[1]);
            a->target_phi = np > 2 ? num(&c, pos[2]) * DEG : 0;
        }
        if ((v = opt(argc, argv, 1, "speed")))
            set_param(out, 0, num(&c, v));
        if ((v = opt(argc, argv, 1, "tol")))
            set_param(out, 1, num(&c, v));
        if ((v = opt(argc, argv, 1, "atol")))
            set_param(out, 2, num(&c, v) * DEG);
        break;
    case XB_ROBOT_ACTION_T_ACTION_FOLLOW_OBJECT:
        if (np < 1)
            fail(&c, "follow-object ball|TEAM:ID [dist=M] [defend=X,Y]");
        else
            object(&c, pos[0], &a->ref_team, &a->ref_id);
        if ((v = opt(argc, argv, 1, "dist")))
            set_param(out, 0, num(&c, v));
        if ((v = opt(argc, argv, 1, "defend")))
            point(&c, v, &a->target_x, &a->target_y);
        break;
    case XB_ROBOT_ACTION_T_ACTION_FIND_SPACE:
        if (np < 3)
            fail(&c, "find-space X0,Y0 X1,Y1 TX,TY [width=M]");
        else {
            double x0, y0, x1, y1;
            point(&c, pos[0], &x0, &y0);
            point(&c, pos[1], &x1, &y1);
            point(&c, pos[2], &a->target_x, &a->target_y);
            set_param(out, 0, x0), set_param(out, 1, y0), set_param(out, 2, x1), set_param(out, 3, y1);
        }
        if ((v = opt(argc, argv, 1, "width")))
            set_param(out, 4, num(&c, v));
        break;
    case XB_ROBOT_ACTION_T_ACTION_SHOOT:
        a->target_x = 3.025; /* the +x goal of the SSL 2008 field */
        if (np >= 1)
            point(&c, pos[0], &a->target_x, &a->target_y);
        if ((v = opt(argc, argv, 1, "speed")))
            set_param(out, 0, num(&c, v));
        break;
    case XB_ROBOT_ACTION_T_ACTION_RECEIVE_PASS:
        if ((v = opt(argc, argv, 1, "redirect"))) {
            point(&c, v, &a->target_x, &a->target_y);
            set_param(out, 0, 1);
        }
        if ((v = opt(argc, argv, 1, "from")))
            object(&c, v, &a->ref_team, &a->ref_id);
        break;
    case XB_ROBOT_ACTION_T_ACTION_LINE_DEFENCE:
        if (np < 3)
            fail(&c, "line-defence X0,Y0 X1,Y1 PHI_DEG [ref=ball|TEAM:ID]");
        else {
            double x0, y0, x1, y1;
            point(&c, pos[0], &x0, &y0);
            point(&c, pos[1], &x1, &y1);
            a->target_phi = num(&c, pos[2]) * DEG;
            set_param(out, 0, x0), set_param(out, 1, y0), set_param(out, 2, x1), set_param(out, 3, y1);
        }
        if ((v = opt(argc, argv, 1, "ref")))
            object(&c, v, &a->ref_team, &a->ref_id);
        break;
    case XB_ROBOT_ACTION_T_ACTION_FETCH_BALL:
        if ((v = opt(argc, argv, 1, "line"))) {
            double l[4];
            if (nums(&c, v, l, 4) != 4)
                fail(&c, "line=X0,Y0,X1,Y1");
            for (int i = 0; i < 4; i++)
                set_param(out, i, l[i]);
        }
        if ((v = opt(argc, argv, 1, "bring"))) {
            point(&c, v, &a->target_x, &a->target_y);
            set_param(out, 4, 1);
        }
        break;
    case XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH:
        if (np >= 1 && !strcmp(pos[0], "recorded")) {
            set_param(out, 0, 1);
            if (np < 2)
                fail(&c, "follow-path recorded TEAM:ID");
            else
                object(&c, pos[1], &a->ref_team, &a->ref_id);
        } else if (np >= 1 && !strcmp(pos[0], "drawn")) {
            set_param(out, 0, 2);
        } else if (np >= 1 && !strcmp(pos[0], "planned")) {
            set_param(out, 0, 3);
            if (np < 3)
                fail(&c, "follow-path planned X Y [PHI_DEG]");
            else {
                a->target_x = num(&c, pos[1]);
                a->target_y = num(&c, pos[2]);
                a->target_phi = np > 3 ? num(&c, pos[3]) * DEG : 0;
            }
        } else {
            set_param(out, 0, 0);
            if (np < 2)
                fail(&c, "follow-path X,Y X,Y ... (at least two points)");
            for (int i = 0; i < np; i++) {
                double x, y;
                point(&c, pos[i], &x, &y);
                set_param(out, 4 + 2 * i, x);
                set_param(out, 5 + 2 * i, y);
            }
        }
        if ((v = opt(argc, argv, 1, "speed")))
            set_param(out, 1, num(&c, v));
        if ((v = opt(argc, argv, 1, "tol")))
            set_param(out, 2, num(&c, v));
        break;
    case XB_ROBOT_ACTION_T_ACTION_PASS:
        if (np < 1)
            fail(&c, "pass MATE_ID [speed=V] [at=X,Y]");
        else {
            a->ref_id = (int8_t)num(&c, pos[0]);
            a->ref_team = (int8_t)team; /* the mate */
        }
        if ((v = opt(argc, argv, 1, "speed")))
            set_param(out, 0, num(&c, v));
        if ((v = opt(argc, argv, 1, "at"))) {
            point(&c, v, &a->target_x, &a->target_y);
            set_param(out, 1, 1);
        }
        break;
    case XB_ROBOT_ACTION_T_ACTION_FORMATION_MEMBER:
        if (np < 1)
            fail(&c, "member FORMATION_ID");
        else
            a->ref_id = (int8_t)num(&c, pos[0]);
        a->ref_team = (int8_t)team;
        break;
    default: /* raw */
        if ((v = opt(argc, argv, 1, "target"))) {
            double t[3] = {0, 0, 0};
            nums(&c, v, t, 3);
            a->target_x = t[0], a->target_y = t[1], a->target_phi = t[2] * DEG;
        }
        if ((v = opt(argc, argv, 1, "ref")))
            object(&c, v, &a->ref_team, &a->ref_id);
        if ((v = opt(argc, argv, 1, "params")))
            a->num_params = nums(&c, v, out->params, ACT_CLI_MAX_PARAMS);
        flags_at = -1;
    }
    if ((v = opt(argc, argv, 1, "flags"))) {
        if (flags_at < 0)
            fail(&c, "%s takes no flags", verb);
        else
            set_param(out, flags_at, num(&c, v));
    }
    return c.failed ? -1 : 0;
}
