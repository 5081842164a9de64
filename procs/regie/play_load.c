/* Reading plays from libconfig files into play_t, with one-line errors that
 * name the file, the play, the role, the rule and the key. */
#include "xb_config.h"
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "play.h"
#include "regie_vars.h"
#include "xb_robot_action_t.h"

const char *const game_state_names[GAME_COUNT] = {
    "halt", "stop", "timeout", "kickoff_ours", "kickoff_theirs", "penalty_ours", "penalty_theirs",
    "free_ours", "free_theirs", "placement_ours", "placement_theirs", "running"};
const char *const stance_names[3] = {"defensive", "moderate", "attacking"};

/* The action names are the regie's named constants (regie_vars.c). */
int action_code(const char *name)
{
    for (int i = 0; i < regie_vars.const_count; i++)
        if (!strcasecmp(name, regie_vars.const_names[i]))
            return (int)regie_vars.const_values[i];
    return -1;
}

const char *action_name(int code)
{
    for (int i = 0; i < regie_vars.const_count; i++)
        if ((int)regie_vars.const_values[i] == code)
            return regie_vars.const_names[i];
    return "?";
}

int stance_code(const char *name)
{
    for (int i = 0; i < 3; i++)
        if (!strcasecmp(name, stance_names[i]))
            return i;
    return -1;
}

typedef struct {
    const char *path;
    char where[160];
    char *err;
    size_t errlen;
    bool failed;
} ctx_t;

static void fail(ctx_t *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void fail(ctx_t *c, const char *fmt, ...)
{
    if (c->failed)
        return;
    char msg[300];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    snprintf(c->err, c->errlen, "%s: %s: %s", c->path, c->where, msg);
    c->failed = true;
}

/* A number or an expression string into e. */
static void read_expr_setting(ctx_t *c, const config_setting_t *s, const char *key, expr_t *e)
{
    char text[400], why[300];
    int t = config_setting_type(s);
    if (t == CONFIG_TYPE_STRING)
        snprintf(text, sizeof text, "%s", config_setting_get_string(s));
    else if (t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64)
        snprintf(text, sizeof text, "%lld", (long long)config_setting_get_int64(s));
    else if (t == CONFIG_TYPE_FLOAT)
        snprintf(text, sizeof text, "%.17g", config_setting_get_float(s));
    else if (t == CONFIG_TYPE_BOOL)
        snprintf(text, sizeof text, "%d", config_setting_get_bool(s));
    else {
        fail(c, "'%s' must be a number or an expression string", key);
        return;
    }
    if (expr_compile(e, text, &regie_vars, why, sizeof why))
        fail(c, "'%s': %s", key, why);
}

static bool read_expr(ctx_t *c, const config_setting_t *parent, const char *key, expr_t *e)
{
    const config_setting_t *s = config_setting_get_member(parent, key);
    if (!s)
        return false;
    read_expr_setting(c, s, key, e);
    return true;
}

static bool read_exprs(ctx_t *c, const config_setting_t *parent, const char *key, expr_t *e, int n)
{
    const config_setting_t *s = config_setting_get_member(parent, key);
    if (!s)
        return false;
    if (!config_setting_is_aggregate(s) || config_setting_length(s) != n) {
        fail(c, "'%s' must be a list of %d numbers or expressions", key, n);
        return false;
    }
    for (int i = 0; i < n; i++)
        read_expr_setting(c, config_setting_get_elem(s, (unsigned)i), key, &e[i]);
    return true;
}

static bool read_bool(const config_setting_t *parent, const char *key)
{
    int b = 0;
    return config_setting_lookup_bool(parent, key, &b) == CONFIG_TRUE && b;
}

static void read_ref(ctx_t *c, const config_setting_t *s, play_rule_t *r)
{
    const char *ref = NULL;
    r->ref = REF_NONE;
    if (config_setting_lookup_string(s, "ref", &ref) != CONFIG_TRUE)
        return;
    static const struct {
        const char *name;
        rule_ref_t ref;
    } refs[] = {{"ball", REF_BALL}, {"opp1", REF_OPP1}, {"opp2", REF_OPP2}, {"opp3", REF_OPP3},
                {"their_goalie", REF_THEIR_GOALIE}};
    for (size_t i = 0; i < sizeof refs / sizeof refs[0]; i++)
        if (!strcmp(ref, refs[i].name)) {
            r->ref = refs[i].ref;
            return;
        }
    if (!strncmp(ref, "role:", 5) && ref[5]) {
        r->ref = REF_ROLE;
        snprintf(r->ref_role, sizeof r->ref_role, "%s", ref + 5);
        return;
    }
    fail(c, "ref '%s' (ball, opp1, opp2, opp3, their_goalie, role:NAME)", ref);
}

static void read_rule(ctx_t *c, const config_setting_t *s, play_rule_t *r)
{
    const char *action = NULL;
    if (config_setting_lookup_string(s, "action", &action) != CONFIG_TRUE || (r->action = action_code(action)) < 0) {
        fail(c, "'action' missing or unknown (%s)", action ? action : "none");
        return;
    }
    read_expr(c, s, "if", &r->when);
    r->has_target = read_exprs(c, s, "target", r->target, 2);
    r->has_phi = read_expr(c, s, "phi", &r->phi);
    r->has_line = read_exprs(c, s, "line", r->line, 4);
    read_expr(c, s, "speed", &r->speed);
    read_expr(c, s, "distance", &r->distance);
    read_expr(c, s, "tolerance", &r->tolerance);
    read_expr(c, s, "width", &r->width);
    r->redirect = read_bool(s, "redirect");
    r->bring = read_bool(s, "bring");
    r->receive_point = read_bool(s, "receive_point");
    r->ball_obstacle = read_bool(s, "ball_obstacle");
    read_ref(c, s, r);
    bool needs_target = r->action == XB_ROBOT_ACTION_T_ACTION_GOTO || r->action == XB_ROBOT_ACTION_T_ACTION_SHOOT;
    if (needs_target && !r->has_target)
        fail(c, "%s needs 'target'", action);
    if ((r->action == XB_ROBOT_ACTION_T_ACTION_LINE_DEFENCE || r->action == XB_ROBOT_ACTION_T_ACTION_FIND_SPACE) &&
        !r->has_line)
        fail(c, "%s needs 'line'", action);
    if ((r->action == XB_ROBOT_ACTION_T_ACTION_PASS) && r->ref != REF_ROLE)
        fail(c, "PASS needs 'ref = \"role:NAME\"'");
}

static void read_role(ctx_t *c, const config_setting_t *s, play_role_t *role, const char *play)
{
    const char *name = NULL;
    if (config_setting_lookup_string(s, "name", &name) != CONFIG_TRUE || !*name) {
        fail(c, "role without 'name'");
        return;
    }
    snprintf(role->name, sizeof role->name, "%s", name);
    int count = 1;
    config_setting_lookup_int(s, "count", &count);
    if (count < 1 || count > 16)
        fail(c, "role %s: count must be 1..16", name);
    role->count = count;
    role->keeper = read_bool(s, "keeper");
    role->has_position = read_exprs(c, s, "position", role->position, 2);
    read_expr(c, s, "cost", &role->cost);
    const config_setting_t *rules = config_setting_get_member(s, "actions");
    int n = rules ? config_setting_length(rules) : 0;
    if (n < 1 || n > ROLE_MAX_RULES) {
        fail(c, "role %s: 'actions' must list 1..%d rules", name, ROLE_MAX_RULES);
        return;
    }
    for (int i = 0; i < n && !c->failed; i++) {
        snprintf(c->where, sizeof c->where, "play %s, role %s, action rule %d", play, name, i + 1);
        read_rule(c, config_setting_get_elem(rules, (unsigned)i), &role->rules[i]);
    }
    role->num_rules = n;
}

static uint32_t read_names(ctx_t *c, const config_setting_t *s, const char *key, const char *const *names, int n,
                           uint32_t all)
{
    const config_setting_t *list = config_setting_get_member(s, key);
    if (!list)
        return all;
    uint32_t mask = 0;
    for (int i = 0; i < config_setting_length(list); i++) {
        const char *w = config_setting_get_string_elem(list, i);
        int k = -1;
        for (int j = 0; w && j < n; j++)
            if (!strcmp(w, names[j]))
                k = j;
        if (k < 0)
            fail(c, "'%s' has an unknown entry '%s'", key, w ? w : "(not a string)");
        else
            mask |= 1u << k;
    }
    return mask;
}

static void read_play(ctx_t *c, const config_setting_t *s, play_t *p)
{
    const char *name = NULL;
    if (config_setting_lookup_string(s, "name", &name) != CONFIG_TRUE || !*name) {
        fail(c, "play without 'name'");
        return;
    }
    snprintf(p->name, sizeof p->name, "%s", name);
    snprintf(c->where, sizeof c->where, "play %s", name);
    snprintf(p->file, sizeof p->file, "%s", c->path);
    p->games = read_names(c, s, "game", game_state_names, GAME_COUNT, 1u << GAME_RUNNING);
    p->stances = (uint8_t)read_names(c, s, "stances", stance_names, 3, 7);
    p->min_robots = 1, p->max_robots = 16;
    const config_setting_t *robots = config_setting_get_member(s, "robots");
    if (robots) {
        if (config_setting_length(robots) != 2)
            fail(c, "'robots' must be [min, max]");
        p->min_robots = config_setting_get_int_elem(robots, 0);
        p->max_robots = config_setting_get_int_elem(robots, 1);
        if (p->min_robots < 1 || p->max_robots < p->min_robots || p->max_robots > 16)
            fail(c, "'robots' must be [min, max] with 1 <= min <= max <= 16");
    }
    read_expr(c, s, "applies", &p->applies);
    const char *applies = NULL;
    if (config_setting_lookup_string(s, "applies", &applies) == CONFIG_TRUE)
        snprintf(p->applies_text, sizeof p->applies_text, "%s", applies);
    read_expr(c, s, "ends", &p->ends);
    double v = 0;
    if (config_setting_lookup_float(s, "priority", &v) == CONFIG_TRUE)
        p->priority = v;
    else {
        int i = 0;
        if (config_setting_lookup_int(s, "priority", &i) == CONFIG_TRUE)
            p->priority = i;
    }
    if (config_setting_lookup_float(s, "max_time", &v) == CONFIG_TRUE)
        p->max_time = v;
    const config_setting_t *roles = config_setting_get_member(s, "roles");
    int n = roles ? config_setting_length(roles) : 0;
    if (n < 1 || n > PLAY_MAX_ROLES) {
        fail(c, "'roles' must list 1..%d roles", PLAY_MAX_ROLES);
        return;
    }
    for (int i = 0; i < n && !c->failed; i++) {
        snprintf(c->where, sizeof c->where, "play %s, role %d", name, i + 1);
        read_role(c, config_setting_get_elem(roles, (unsigned)i), &p->roles[i], name);
    }
    p->num_roles = n;
    for (int i = 0; i < n && !c->failed; i++)
        for (int j = 0; j < p->roles[i].num_rules; j++) {
            const play_rule_t *r = &p->roles[i].rules[j];
            if (r->ref == REF_ROLE) {
                bool found = false;
                for (int k = 0; k < n; k++)
                    found |= !strcmp(p->roles[k].name, r->ref_role);
                if (!found) {
                    snprintf(c->where, sizeof c->where, "play %s, role %s", name, p->roles[i].name);
                    fail(c, "ref role:%s is not a role of this play", r->ref_role);
                }
            }
        }
}

static void free_play(play_t *p)
{
    expr_free(&p->applies);
    expr_free(&p->ends);
    for (int i = 0; i < PLAY_MAX_ROLES; i++) {
        play_role_t *r = &p->roles[i];
        expr_free(&r->position[0]), expr_free(&r->position[1]), expr_free(&r->cost);
        for (int j = 0; j < ROLE_MAX_RULES; j++) {
            play_rule_t *u = &r->rules[j];
            expr_t *all[] = {&u->when, &u->target[0], &u->target[1], &u->phi, &u->line[0], &u->line[1],
                             &u->line[2], &u->line[3], &u->speed, &u->distance, &u->tolerance, &u->width};
            for (size_t k = 0; k < sizeof all / sizeof all[0]; k++)
                expr_free(all[k]);
        }
    }
    memset(p, 0, sizeof *p);
}

int playbook_load_file(playbook_t *b, const char *path, char *err, size_t errlen)
{
    config_t cfg;
    if (xb_config_read(&cfg, path, err, errlen))
        return -1;
    ctx_t c = {.path = path, .err = err, .errlen = errlen};
    snprintf(c.where, sizeof c.where, "plays");
    const config_setting_t *plays = config_lookup(&cfg, "plays");
    int n = plays && config_setting_is_list(plays) ? config_setting_length(plays) : 0;
    if (n < 1)
        fail(&c, "no 'plays = ( ... );' list");
    for (int i = 0; i < n && !c.failed; i++) {
        if (b->count >= REGIE_MAX_PLAYS) {
            fail(&c, "more than %d plays", REGIE_MAX_PLAYS);
            break;
        }
        play_t *p = &b->plays[b->count];
        memset(p, 0, sizeof *p);
        read_play(&c, config_setting_get_elem(plays, (unsigned)i), p);
        if (!c.failed && playbook_find(b, p->name) >= 0) {
            fail(&c, "a play named %s is already loaded", p->name);
        }
        if (c.failed)
            free_play(p);
        else
            b->count++;
    }
    config_destroy(&cfg);
    return c.failed ? -1 : 0;
}

void playbook_free(playbook_t *b)
{
    for (int i = 0; i < b->count; i++)
        free_play(&b->plays[i]);
    b->count = 0;
}

int playbook_find(const playbook_t *b, const char *name)
{
    for (int i = 0; i < b->count; i++)
        if (!strcmp(b->plays[i].name, name))
            return i;
    return -1;
}
