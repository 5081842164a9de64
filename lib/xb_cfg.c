/* Strict libconfig files (xb_cfg.h). */
#include "xb_cfg.h"

#include <stdbool.h>
#include <stdio.h>
#include <string.h>

/* Patterns and paths are short dotted names; longer ones are not ours. */
#define PATH_MAX_LEN 256

static int matches(const char *pattern, const char *p)
{
    size_t n = strlen(pattern);
    if (n >= 2 && !strcmp(pattern + n - 2, ".*"))
        return !strncmp(pattern, p, n - 1) || (strlen(p) == n - 2 && !strncmp(pattern, p, n - 2));
    return !strcmp(pattern, p);
}

/* A group is known when a known setting lies below it. */
static int known_parent(const char *const known[], const char *p)
{
    size_t n = strlen(p);
    for (int i = 0; known[i]; i++)
        if (!strncmp(known[i], p, n) && known[i][n] == '.')
            return 1;
    return 0;
}

static int known_path(const char *const known[], const char *p, int *below_all)
{
    *below_all = 0;
    for (int i = 0; known[i]; i++) {
        size_t n = strlen(known[i]);
        if (n >= 2 && !strcmp(known[i] + n - 2, ".*") && matches(known[i], p)) {
            *below_all = 1;
            return 1;
        }
        if (matches(known[i], p))
            return 1;
    }
    return 0;
}

static int walk(const config_setting_t *s, const char *p, const char *file, const char *const known[], char *err,
                size_t errlen)
{
    int below_all = 0;
    /* list elements have no name of their own: only their members are checked */
    bool element = config_setting_name(s) == NULL;
    bool group = config_setting_is_group(s) || config_setting_is_list(s);
    if (*p && !element && !known_path(known, p, &below_all) && !(group && known_parent(known, p))) {
        snprintf(err, errlen, "%s:%d: unknown setting '%s'", file, config_setting_source_line(s), p);
        return -1;
    }
    if (*p && below_all)
        return 0;
    if (!config_setting_is_group(s) && !config_setting_is_list(s))
        return 0; /* scalars, and arrays of scalars */
    for (int i = 0; i < config_setting_length(s); i++) {
        const config_setting_t *c = config_setting_get_elem(s, (unsigned)i);
        const char *name = config_setting_name(c);
        char child[PATH_MAX_LEN];
        snprintf(child, sizeof child, "%s%s%s", p, *p ? "." : "", name ? name : "[]");
        if (walk(c, child, file, known, err, errlen))
            return -1;
    }
    return 0;
}

int xb_cfg_check_group(const config_setting_t *group, const char *prefix, const char *path,
                       const char *const known[], char *err, size_t errlen)
{
    return group ? walk(group, prefix ? prefix : "", path, known, err, errlen) : 0;
}

int xb_cfg_check_known(const config_t *cfg, const char *path, const char *const known[], char *err,
                       size_t errlen)
{
    return walk(config_root_setting(cfg), "", path, known, err, errlen);
}

int xb_cfg_number(const config_setting_t *g, const char *name, double *out, const char *path, char *err,
                  size_t errlen)
{
    const config_setting_t *s = g ? config_setting_get_member(g, name) : NULL;
    if (!s)
        return 0;
    int t = config_setting_type(s);
    if (t == CONFIG_TYPE_FLOAT) {
        *out = config_setting_get_float(s);
    } else if (t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64) {
        *out = (double)config_setting_get_int64(s);
    } else {
        snprintf(err, errlen, "%s:%d: setting '%s' is not a number", path, config_setting_source_line(s), name);
        return -1;
    }
    return 1;
}
