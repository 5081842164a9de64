/* Formation files (formation_file.h). */
#include "formation_file.h"

#include <libconfig.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const char *const structures[] = {"block", "line", "rout"};
static const char *const pivots[] = {"centroid", "bbox", "member"};
static const char *const templates[] = {"line", "wedge", "circle", "grid"};
static const char *const refs[] = {"virtual", "member", "mask"};
static const char *const frees[] = {"angle", "distance", "orientation"};

static int fail(char *why, size_t len, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int fail(char *why, size_t len, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, len, fmt, ap);
    va_end(ap);
    return -1;
}

static int pick(const char *s, const char *const *names, int n)
{
    for (int i = 0; s && i < n; i++)
        if (strcmp(s, names[i]) == 0)
            return i;
    return -1;
}

static int number(const config_setting_t *g, const char *name, double *v, double lo, double hi, char *why, size_t len)
{
    const config_setting_t *s = config_setting_get_member(g, name);
    if (!s)
        return 0;
    const int t = config_setting_type(s);
    if (t != CONFIG_TYPE_FLOAT && t != CONFIG_TYPE_INT && t != CONFIG_TYPE_INT64)
        return fail(why, len, "line %d: %s must be a number", config_setting_source_line(s), name);
    const double x = t == CONFIG_TYPE_FLOAT ? config_setting_get_float(s) : (double)config_setting_get_int64(s);
    if (!isfinite(x) || x < lo || x > hi)
        return fail(why, len, "line %d: %s = %g out of range %g..%g", config_setting_source_line(s), name, x, lo, hi);
    *v = x;
    return 0;
}

static int word(const config_setting_t *g, const char *name, const char *const *names, int n, int *v, char *why,
                size_t len)
{
    const config_setting_t *s = config_setting_get_member(g, name);
    if (!s)
        return 0;
    const int k = pick(config_setting_get_string(s), names, n);
    if (k < 0)
        return fail(why, len, "line %d: %s: unknown value", config_setting_source_line(s), name);
    *v = k;
    return 0;
}

static int known(const config_setting_t *g, const char *const *names, char *why, size_t len)
{
    for (int i = 0; i < config_setting_length(g); i++) {
        const char *n = config_setting_name(config_setting_get_elem(g, (unsigned)i));
        bool ok = false;
        for (int k = 0; names[k]; k++)
            ok = ok || strcmp(n, names[k]) == 0;
        if (!ok)
            return fail(why, len, "line %d: unknown setting '%s'",
                        config_setting_source_line(config_setting_get_elem(g, (unsigned)i)), n);
    }
    return 0;
}

static int load_members(const config_setting_t *ms, fm_formation_t *f, char *why, size_t len)
{
    static const char *const names[] = {"id", "x", "y", "phi", NULL};
    const int n = config_setting_length(ms);
    if (n < FM_MIN_MEMBERS || n > FM_MAX_MEMBERS)
        return fail(why, len, "members: 2..15 entries, not %d", n);
    f->n = n;
    for (int i = 0; i < n; i++) {
        const config_setting_t *m = config_setting_get_elem(ms, (unsigned)i);
        double id = -1, x = 0, y = 0, phi = 0;
        if (!config_setting_is_group(m) || known(m, names, why, len) || number(m, "id", &id, 0, 15, why, len) ||
            number(m, "x", &x, -20, 20, why, len) || number(m, "y", &y, -20, 20, why, len) ||
            number(m, "phi", &phi, -10, 10, why, len))
            return config_setting_is_group(m) ? -1 : fail(why, len, "members: entry %d is not a group", i);
        if (id < 0 || id != floor(id))
            return fail(why, len, "members: entry %d needs an integer id", i);
        f->id[i] = (int)id;
        f->base[i] = (fm_pose_t){x, y, phi};
    }
    return 0;
}

static int load_bonds(const config_setting_t *bs, fm_formation_t *f, char *why, size_t len)
{
    static const char *const names[] = {"id", "ref", "ref_id", "angle", "distance", "orientation", "free", NULL};
    if (config_setting_length(bs) != f->n)
        return fail(why, len, "bonds: one per member (%d), not %d", f->n, config_setting_length(bs));
    for (int i = 0; i < f->n; i++) {
        const config_setting_t *b = config_setting_get_elem(bs, (unsigned)i);
        double id = -1, ref_id = -1;
        fm_bond_t bond = {0};
        bond.ref_id = -1;
        if (!config_setting_is_group(b))
            return fail(why, len, "bonds: entry %d is not a group", i);
        if (known(b, names, why, len) || number(b, "id", &id, 0, 15, why, len) ||
            word(b, "ref", refs, 3, &bond.ref_kind, why, len) || number(b, "ref_id", &ref_id, -1, 15, why, len) ||
            number(b, "angle", &bond.angle, -10, 10, why, len) ||
            number(b, "distance", &bond.distance, 0, 20, why, len) ||
            number(b, "orientation", &bond.orientation, -10, 10, why, len))
            return -1;
        const int k = fm_member_index(f, (int)id);
        if (k < 0)
            return fail(why, len, "bonds: entry %d: robot %g is not a member", i, id);
        bond.ref_id = (int)ref_id;
        const config_setting_t *fr = config_setting_get_member(b, "free");
        for (int j = 0; fr && j < config_setting_length(fr); j++) {
            const int bit = pick(config_setting_get_string_elem(fr, j), frees, 3);
            if (bit < 0)
                return fail(why, len, "bonds: entry %d: free takes angle, distance, orientation", i);
            bond.free |= 1u << bit;
        }
        f->bond[k] = bond;
    }
    return 0;
}

static int load_group(const config_setting_t *g, fm_formation_t *f, char *why, size_t len)
{
    static const char *const names[] = {"name", "structure", "virtual_id", "pivot", "pivot_member", "template",
                                        "spacing", "ids", "members", "bonds", "speed", "accel", "omega",
                                        "drift_speed", "limit", "clearance", "lag", NULL};
    if (known(g, names, why, len))
        return -1;
    const char *name = NULL;
    config_setting_lookup_string(g, "name", &name);
    int structure = FM_BLOCK, tmpl = -1;
    double vid = FM_VIRTUAL_ID0, pm = -1;
    if (word(g, "structure", structures, 3, &structure, why, len) ||
        number(g, "virtual_id", &vid, FM_VIRTUAL_ID0, 127, why, len))
        return -1;
    fm_init(f, name ? name : "formation", structure, (int)vid);
    if (word(g, "pivot", pivots, 3, &f->pivot, why, len) || number(g, "pivot_member", &pm, -1, 15, why, len) ||
        word(g, "template", templates, 4, &tmpl, why, len) || number(g, "spacing", &f->spacing, 0.2, 3, why, len) ||
        number(g, "speed", &f->speed, 0.05, 3, why, len) || number(g, "accel", &f->accel, 0.1, 5, why, len) ||
        number(g, "omega", &f->omega, 0.1, 10, why, len) ||
        number(g, "drift_speed", &f->drift_speed, 0.05, 3, why, len) ||
        number(g, "limit", &f->limit, 0.1, 5, why, len) || number(g, "clearance", &f->clearance, 0, 1, why, len) ||
        number(g, "lag", &f->lag, 0.05, 2, why, len))
        return -1;
    f->pivot_member = (int)pm;
    const config_setting_t *ids = config_setting_get_member(g, "ids"), *ms = config_setting_get_member(g, "members");
    if (tmpl >= 0) {
        if (!ids || !config_setting_is_array(ids))
            return fail(why, len, "a template needs ids = [ ... ]");
        int id[FM_MAX_MEMBERS + 1], n = config_setting_length(ids);
        if (n > FM_MAX_MEMBERS)
            return fail(why, len, "ids: at most 15");
        for (int i = 0; i < n; i++)
            id[i] = config_setting_get_int_elem(ids, i);
        if (fm_base_from_template(f, tmpl, n, id, f->spacing, why, len))
            return -1;
    } else if (!ms || !config_setting_is_list(ms) || load_members(ms, f, why, len)) {
        return ms ? -1 : fail(why, len, "give template + ids or members = ( ... )");
    }
    const config_setting_t *bs = config_setting_get_member(g, "bonds");
    if (bs)
        return load_bonds(bs, f, why, len);
    fm_bonds_for_structure(f);
    return 0;
}

int fm_file_load(const char *path, fm_formation_t *f, char *why, size_t len)
{
    config_t lc;
    config_init(&lc);
    int rc = -1;
    if (config_read_file(&lc, path) != CONFIG_TRUE) {
        fail(why, len, "%s:%d: %s", path, config_error_line(&lc),
             config_error_text(&lc) ? config_error_text(&lc) : "cannot be read");
    } else {
        const config_setting_t *g = config_lookup(&lc, "formation");
        char r[200] = "";
        if (!g || !config_setting_is_group(g))
            fail(why, len, "%s: no group 'formation'", path);
        else if (load_group(g, f, r, sizeof r) || fm_validate(f, r, sizeof r))
            fail(why, len, "%s: %s", path, r);
        else
            rc = 0;
    }
    config_destroy(&lc);
    return rc;
}

static void add_float(config_setting_t *g, const char *name, double v)
{
    config_setting_set_float(config_setting_add(g, name, CONFIG_TYPE_FLOAT), v);
}

int fm_file_save(const char *path, const fm_formation_t *f, char *why, size_t len)
{
    if (fm_validate(f, why, len))
        return -1;
    config_t lc;
    config_init(&lc);
    config_setting_t *g = config_setting_add(config_root_setting(&lc), "formation", CONFIG_TYPE_GROUP);
    config_setting_set_string(config_setting_add(g, "name", CONFIG_TYPE_STRING), f->name);
    config_setting_set_string(config_setting_add(g, "structure", CONFIG_TYPE_STRING), structures[f->structure]);
    config_setting_set_int(config_setting_add(g, "virtual_id", CONFIG_TYPE_INT), f->virtual_id);
    config_setting_set_string(config_setting_add(g, "pivot", CONFIG_TYPE_STRING), pivots[f->pivot]);
    config_setting_set_int(config_setting_add(g, "pivot_member", CONFIG_TYPE_INT), f->pivot_member);
    const double params[] = {f->spacing, f->speed, f->accel, f->omega, f->drift_speed, f->limit, f->clearance, f->lag};
    const char *const pn[] = {"spacing", "speed", "accel", "omega", "drift_speed", "limit", "clearance", "lag"};
    for (int i = 0; i < 8; i++)
        add_float(g, pn[i], params[i]);
    config_setting_t *ms = config_setting_add(g, "members", CONFIG_TYPE_LIST);
    config_setting_t *bs = config_setting_add(g, "bonds", CONFIG_TYPE_LIST);
    for (int i = 0; i < f->n; i++) {
        config_setting_t *m = config_setting_add(ms, NULL, CONFIG_TYPE_GROUP);
        config_setting_set_int(config_setting_add(m, "id", CONFIG_TYPE_INT), f->id[i]);
        add_float(m, "x", f->base[i].x);
        add_float(m, "y", f->base[i].y);
        add_float(m, "phi", f->base[i].phi);
        config_setting_t *b = config_setting_add(bs, NULL, CONFIG_TYPE_GROUP);
        const fm_bond_t *bd = &f->bond[i];
        config_setting_set_int(config_setting_add(b, "id", CONFIG_TYPE_INT), f->id[i]);
        config_setting_set_string(config_setting_add(b, "ref", CONFIG_TYPE_STRING), refs[bd->ref_kind]);
        config_setting_set_int(config_setting_add(b, "ref_id", CONFIG_TYPE_INT), bd->ref_id);
        add_float(b, "angle", bd->angle);
        add_float(b, "distance", bd->distance);
        add_float(b, "orientation", bd->orientation);
        config_setting_t *fr = config_setting_add(b, "free", CONFIG_TYPE_ARRAY);
        for (int k = 0; k < 3; k++)
            if (bd->free & (1u << k))
                config_setting_set_string(config_setting_add(fr, NULL, CONFIG_TYPE_STRING), frees[k]);
    }
    const int ok = config_write_file(&lc, path) == CONFIG_TRUE;
    config_destroy(&lc);
    return ok ? 0 : fail(why, len, "%s: cannot be written", path);
}
