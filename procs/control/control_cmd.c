#include "control_cmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "xb_opt.h"

static const char *const track_kinds[] = {"straight", "arc", "ellipse", "avoid-early",
                                          "avoid-late", "avoid-long", "dribble", "shot"};

const char *control_level_name(int level)
{
    static const char *const names[] = {"stop", "voltage", "wheel-speed", "wheel-position", "velocity",
                                        "position", "lissajous", "track", "none"};
    return level >= 0 && level <= XB_ROBOT_COMMAND_T_LEVEL_NONE ? names[level] : "?";
}

int control_track_kind(const char *name)
{
    for (int i = 0; i < (int)(sizeof track_kinds / sizeof track_kinds[0]); i++)
        if (!strcmp(name, track_kinds[i]))
            return i;
    return -1;
}

static int number(const char *s, double *out) { return xb_parse_double(s, -1e9, 1e9, out); }

/* n positional numbers after the command word. */
static int numbers(int argc, char **argv, int n, double *out, char *err, size_t errlen)
{
    if (argc < n + 1) {
        snprintf(err, errlen, "'%s' needs %d numbers", argv[0], n);
        return -1;
    }
    for (int i = 0; i < n; i++)
        if (number(argv[i + 1], &out[i])) {
            snprintf(err, errlen, "'%s': '%s' is not a number", argv[0], argv[i + 1]);
            return -1;
        }
    return 0;
}

static int matches_key(const char *arg, const char *key)
{
    size_t k = strlen(key);
    return !strncmp(arg, key, k) && (arg[k] == '=' || arg[k] == 0);
}

/* Options "key=value" (or a bare flag) after the positional numbers. */
static int option(int argc, char **argv, int first, const char *key, double *value)
{
    size_t k = strlen(key);
    for (int i = first; i < argc; i++) {
        if (!matches_key(argv[i], key))
            continue;
        if (argv[i][k] == 0) {
            *value = 1;
            return 1;
        }
        return number(argv[i] + k + 1, value) ? -1 : 1;
    }
    return 0;
}

/* Every argument from first on must be an allowed key with a numeric value. */
static int check_options(int argc, char **argv, int first, const char *const *allowed, char *err, size_t errlen)
{
    for (int i = first; i < argc; i++) {
        const char *const *a = allowed;
        while (*a && !matches_key(argv[i], *a))
            a++;
        double v;
        if (!*a) {
            snprintf(err, errlen, "'%s': unknown option '%s'", argv[0], argv[i]);
            return -1;
        }
        if (option(argc, argv, i, *a, &v) < 0) {
            snprintf(err, errlen, "'%s': option '%s' needs a number", argv[0], argv[i]);
            return -1;
        }
    }
    return 0;
}

static double opt_or(int argc, char **argv, int first, const char *key, double dflt)
{
    double v;
    return option(argc, argv, first, key, &v) == 1 ? v : dflt;
}

static int parse_lissajous(int argc, char **argv, xb_lissajous_t *l, int circle, char *err, size_t errlen)
{
    static const char *const allowed[] = {"phase", "periods", "rotation", NULL};
    double v[4];
    int n = circle ? 2 : 4;
    if (numbers(argc, argv, n, v, err, errlen) || check_options(argc, argv, n + 1, allowed, err, errlen))
        return -1;
    memset(l, 0, sizeof *l);
    if (circle) { /* Abb. 3.26: equal amplitudes and periods, 90° apart */
        l->amp_x = l->amp_y = v[0] / 2;
        l->period_x = l->period_y = v[1];
    } else {
        l->amp_x = v[0], l->amp_y = v[1], l->period_x = v[2], l->period_y = v[3];
    }
    l->phase = opt_or(argc, argv, n + 1, "phase", circle ? M_PI / 2 : 0.0);
    l->periods = (int16_t)opt_or(argc, argv, n + 1, "periods", 1);
    l->rotation = opt_or(argc, argv, n + 1, "rotation", 0.0);
    l->start_x = l->start_y = 0.0;
    l->end_x = l->end_y = 1.0;
    if (l->period_x <= 0 || l->period_y <= 0) {
        snprintf(err, errlen, "'%s': periods must be positive", argv[0]);
        return -1;
    }
    return 0;
}

static int parse_track(int argc, char **argv, xb_track_element_t *t, char *err, size_t errlen)
{
    static const char *const allowed[] = {"width", "start", "speed", "chain", NULL};
    double v[3];
    if (argc < 2 || control_track_kind(argv[1]) < 0) {
        snprintf(err, errlen, "'track' needs a kind: straight arc ellipse avoid-early avoid-late avoid-long dribble shot");
        return -1;
    }
    if (numbers(argc - 1, argv + 1, 3, v, err, errlen) || check_options(argc, argv, 5, allowed, err, errlen))
        return -1;
    memset(t, 0, sizeof *t);
    t->kind = (int8_t)control_track_kind(argv[1]);
    t->length = v[0], t->direction = v[1], t->end_phi = v[2];
    t->width = opt_or(argc, argv, 5, "width", 0.0);
    t->start_phi = opt_or(argc, argv, 5, "start", 0.0);
    t->speed = opt_or(argc, argv, 5, "speed", 1.0);
    t->chain = opt_or(argc, argv, 5, "chain", 0.0) != 0;
    return 0;
}

static int parse_aux(int argc, char **argv, xb_robot_command_t *c, char *err, size_t errlen)
{
    if (!strcmp(argv[0], "kick")) {
        c->kick_mode = XB_ROBOT_COMMAND_T_KICK_NOW;
        c->kick_speed = 1.8;
        if (argc > 1 && number(argv[1], &c->kick_speed)) {
            snprintf(err, errlen, "'kick': '%s' is not a speed", argv[1]);
            return -1;
        }
        return 0;
    }
    static const char *const modes[] = {"off", "on", "auto"};
    for (int i = 0; i < 3; i++)
        if (argc == 2 && !strcmp(argv[1], modes[i])) {
            c->dribbler = (int8_t)i;
            return 0;
        }
    snprintf(err, errlen, "'dribble' needs on, off or auto");
    return -1;
}

int control_parse_command(int argc, char **argv, xb_robot_command_t *c, xb_track_element_t *track, char *err,
                          size_t errlen)
{
    memset(c, 0, sizeof *c);
    c->level = XB_ROBOT_COMMAND_T_LEVEL_NONE;
    c->track = track;
    if (argc < 1) {
        snprintf(err, errlen, "no command given");
        return -1;
    }
    const char *w = argv[0];
    double v[3];
    if (!strcmp(w, "stop")) {
        c->level = XB_ROBOT_COMMAND_T_LEVEL_STOP;
        return 0;
    }
    struct { const char *word; int level; } triples[] = {
        {"voltage", XB_ROBOT_COMMAND_T_LEVEL_VOLTAGE}, {"wheel-speed", XB_ROBOT_COMMAND_T_LEVEL_WHEEL_SPEED},
        {"wheel-position", XB_ROBOT_COMMAND_T_LEVEL_WHEEL_POSITION},
        {"velocity", XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY}, {"position", XB_ROBOT_COMMAND_T_LEVEL_LOCAL_POSITION}};
    for (size_t i = 0; i < sizeof triples / sizeof triples[0]; i++) {
        if (strcmp(w, triples[i].word))
            continue;
        if (numbers(argc, argv, 3, v, err, errlen))
            return -1;
        c->level = (int8_t)triples[i].level;
        if (i < 3)
            memcpy(c->wheel, v, sizeof v);
        else if (i == 3)
            c->vx = v[0], c->vy = v[1], c->omega = v[2];
        else
            c->dx = v[0], c->dy = v[1], c->dphi = v[2];
        return 0;
    }
    if (!strcmp(w, "lissajous") || !strcmp(w, "circle")) {
        c->level = XB_ROBOT_COMMAND_T_LEVEL_LISSAJOUS;
        return parse_lissajous(argc, argv, &c->lissajous, w[0] == 'c', err, errlen);
    }
    if (!strcmp(w, "track")) {
        c->level = XB_ROBOT_COMMAND_T_LEVEL_TRACK;
        c->num_track = 1;
        return parse_track(argc, argv, track, err, errlen);
    }
    if (!strcmp(w, "kick") || !strcmp(w, "dribble"))
        return parse_aux(argc, argv, c, err, errlen);
    snprintf(err, errlen, "unknown command '%s'", w);
    return -1;
}
