#include "radio_cmd_parse.h"

#include <stdlib.h>
#include <string.h>

typedef struct {
    const char *key;
    size_t off;
} num_field_t;

#define F(k, member) {k, offsetof(xb_robot_command_t, member)}
static const num_field_t num_fields[] = {
    F("w0", wheel[0]), F("w1", wheel[1]), F("w2", wheel[2]), F("vx", vx), F("vy", vy), F("omega", omega),
    F("dx", dx), F("dy", dy), F("dphi", dphi), F("kick_speed", kick_speed),
    F("amp_x", lissajous.amp_x), F("amp_y", lissajous.amp_y), F("period_x", lissajous.period_x),
    F("period_y", lissajous.period_y), F("phase", lissajous.phase), F("start_x", lissajous.start_x),
    F("end_x", lissajous.end_x), F("start_y", lissajous.start_y), F("end_y", lissajous.end_y),
    F("rotation", lissajous.rotation),
};
#undef F

static const char *const level_names[] = {"stop", "voltage", "wheel_speed", "wheel_position", "body_velocity",
                                          "local_position", "lissajous", "track", "none", NULL};
static const char *const kick_names[] = {"off", "now", "on_barrier", NULL};
static const char *const dribbler_names[] = {"off", "on", "auto", NULL};

static double *num_field(xb_robot_command_t *c, const char *key)
{
    for (size_t i = 0; i < sizeof num_fields / sizeof num_fields[0]; i++)
        if (!strcmp(num_fields[i].key, key))
            return (double *)((char *)c + num_fields[i].off);
    return NULL;
}

/* A name from the list or a plain number. */
static int enum_value(const char *v, const char *const *names, int *out)
{
    for (int i = 0; names[i]; i++)
        if (!strcmp(v, names[i])) {
            *out = i;
            return 0;
        }
    char *end;
    long n = strtol(v, &end, 10);
    if (end == v || *end)
        return -1;
    *out = (int)n;
    return 0;
}

static int parse_track(const char *v, xb_robot_command_t *c, xb_track_element_t *track)
{
    if (c->num_track >= 4)
        return -1;
    xb_track_element_t *t = &track[c->num_track];
    int kind, chain;
    if (sscanf(v, "%d:%lf:%lf:%lf:%lf:%lf:%lf:%d", &kind, &t->length, &t->direction, &t->end_phi, &t->start_phi,
               &t->width, &t->speed, &chain) != 8)
        return -1;
    t->kind = (int8_t)kind;
    t->chain = chain != 0;
    c->num_track++;
    return 0;
}

static int parse_word(const char *key, const char *v, xb_robot_command_t *c, xb_track_element_t *track)
{
    int e;
    double *d = num_field(c, key);
    if (d) {
        char *end;
        *d = strtod(v, &end);
        return end == v || *end ? -1 : 0;
    }
    if (!strcmp(key, "id") || !strcmp(key, "periods") || !strcmp(key, "stop_on_ball")) {
        if (enum_value(v, (const char *const[]){NULL}, &e))
            return -1;
        if (!strcmp(key, "id"))
            c->id = (int8_t)e;
        else if (!strcmp(key, "periods"))
            c->lissajous.periods = (int16_t)e;
        else
            c->stop_on_ball = e != 0;
        return 0;
    }
    if (!strcmp(key, "level") && !enum_value(v, level_names, &e))
        return c->level = (int8_t)e, 0;
    if (!strcmp(key, "kick") && !enum_value(v, kick_names, &e))
        return c->kick_mode = (int8_t)e, 0;
    if (!strcmp(key, "dribbler") && !enum_value(v, dribbler_names, &e))
        return c->dribbler = (int8_t)e, 0;
    if (!strcmp(key, "track"))
        return parse_track(v, c, track);
    return -1;
}

int cmdp_parse_command(const char *text, xb_robot_command_t *c, xb_track_element_t *track, char *err, size_t errlen)
{
    memset(c, 0, sizeof *c);
    memset(track, 0, sizeof track[0] * 4);
    c->track = track;
    c->level = XB_ROBOT_COMMAND_T_LEVEL_STOP;
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", text);
    for (char *save = NULL, *w = strtok_r(buf, " \t", &save); w; w = strtok_r(NULL, " \t", &save)) {
        char *eq = strchr(w, '=');
        if (eq)
            *eq = 0;
        if (!eq || parse_word(w, eq + 1, c, track)) {
            snprintf(err, errlen, "bad word '%s%s%s'", w, eq ? "=" : "", eq ? eq + 1 : "");
            return -1;
        }
    }
    return 0;
}

void cmdp_command_add(xb_robot_command_t *c, const char *key, double v)
{
    double *d = num_field(c, key);
    if (d)
        *d += v;
}

void cmdp_log_command(FILE *f, int64_t k, const xb_robot_command_t *c)
{
    const double *v = c->wheel;
    double tmp[3];
    if (c->level == XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY)
        v = (tmp[0] = c->vx, tmp[1] = c->vy, tmp[2] = c->omega, tmp);
    else if (c->level == XB_ROBOT_COMMAND_T_LEVEL_LOCAL_POSITION)
        v = (tmp[0] = c->dx, tmp[1] = c->dy, tmp[2] = c->dphi, tmp);
    fprintf(f, "%lld id=%d level=%d v=%.4f,%.4f,%.4f kick=%d dribbler=%d\n", (long long)k, c->id, c->level, v[0],
            v[1], v[2], c->kick_mode, c->dribbler);
}

int cmdp_parse_status_match(const char *text, cmdp_status_match_t *m, char *err, size_t errlen)
{
    *m = (cmdp_status_match_t){-1, -1, -1, -1, -1};
    char buf[256];
    snprintf(buf, sizeof buf, "%s", text);
    for (char *save = NULL, *w = strtok_r(buf, " \t", &save); w; w = strtok_r(NULL, " \t", &save)) {
        char key[32];
        int v;
        int *slot = NULL;
        if (sscanf(w, "%31[^=]=%d", key, &v) == 2) {
            slot = !strcmp(key, "team") ? &m->team : !strcmp(key, "id") ? &m->id : !strcmp(key, "level") ? &m->level
                 : !strcmp(key, "watchdog") ? &m->watchdog : !strcmp(key, "busy") ? &m->busy : NULL;
        }
        if (!slot) {
            snprintf(err, errlen, "bad word '%s' (team= id= level= watchdog= busy=)", w);
            return -1;
        }
        *slot = v;
    }
    return 0;
}

bool cmdp_status_matches(const cmdp_status_match_t *m, const xb_robot_status_t *s)
{
    return (m->team < 0 || m->team == s->team) && (m->id < 0 || m->id == s->id) &&
           (m->level < 0 || m->level == s->level) && (m->watchdog < 0 || m->watchdog == s->watchdog) &&
           (m->busy < 0 || m->busy == s->busy);
}
