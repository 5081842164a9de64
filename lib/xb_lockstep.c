#include "xb_lockstep.h"

#include <stdio.h>
#include <string.h>

void xb_ls_init(xb_ls_set_t *s) { memset(s, 0, sizeof *s); }

static xb_ls_member_t *find(xb_ls_set_t *s, const char *source, int32_t pid)
{
    for (int i = 0; i < s->n; i++)
        if (s->m[i].pid == pid && !strcmp(s->m[i].source, source))
            return &s->m[i];
    return NULL;
}

static xb_ls_member_t *add(xb_ls_set_t *s, const char *source, int32_t pid)
{
    /* A departed member's place is reused before the table is full. */
    xb_ls_member_t *m = NULL;
    if (s->n < XB_LS_MAX_MEMBERS)
        m = &s->m[s->n++];
    else
        for (int i = 0; i < s->n && !m; i++)
            if (!s->m[i].present)
                m = &s->m[i];
    if (!m) {
        s->full++;
        return NULL;
    }
    memset(m, 0, sizeof *m);
    snprintf(m->source, sizeof m->source, "%s", source);
    m->pid = pid;
    return m;
}

static void take_missing(xb_ls_set_t *s, const xb_lockstep_t *msg)
{
    for (int i = 0; i < msg->num_members; i++)
        xb_ls_gone(s, msg->members[i]);
}

xb_ls_member_t *xb_ls_take(xb_ls_set_t *s, const xb_lockstep_t *msg, int64_t frame, int64_t tick)
{
    if (msg->kind == XB_LOCKSTEP_T_KIND_MISSING) {
        take_missing(s, msg);
        return NULL;
    }
    xb_ls_member_t *m = find(s, msg->source, msg->pid);
    if (msg->kind == XB_LOCKSTEP_T_KIND_LEAVE) {
        if (m)
            m->present = false;
        return m;
    }
    if (!m && !(m = add(s, msg->source, msg->pid)))
        return NULL;
    if (!m->present) {
        if (m->answered < frame)
            m->answered = frame;
        if (m->ticked < tick)
            m->ticked = tick;
    }
    if (msg->kind == XB_LOCKSTEP_T_KIND_JOIN) {
        snprintf(m->answers, sizeof m->answers, "%s", msg->answers);
        snprintf(m->publishes, sizeof m->publishes, "%s", msg->publishes);
    } else if (msg->kind == XB_LOCKSTEP_T_KIND_ANSWER || msg->kind == XB_LOCKSTEP_T_KIND_TICK) {
        if (!m->answers[0])
            snprintf(m->answers, sizeof m->answers, "?");
        int64_t *last = msg->kind == XB_LOCKSTEP_T_KIND_TICK ? &m->ticked : &m->answered;
        if (msg->frame_utime > *last)
            *last = msg->frame_utime;
    }
    m->present = true;
    return m;
}

int xb_ls_present(const xb_ls_set_t *s)
{
    int k = 0;
    for (int i = 0; i < s->n; i++)
        k += s->m[i].present;
    return k;
}

void xb_ls_member_name(const xb_ls_member_t *m, char *out, size_t len)
{
    snprintf(out, len, "%s/%d", m->source, (int)m->pid);
}

/* Does the comma list pub hold a channel starting with prefix? */
static bool publishes(const char *pub, const char *prefix)
{
    size_t n = strlen(prefix);
    for (const char *c = pub; *c;) {
        if (!strncmp(c, prefix, n))
            return true;
        const char *comma = strchr(c, ',');
        if (!comma)
            break;
        c = comma + 1;
    }
    return false;
}

static int owing(const xb_ls_set_t *s, int64_t f, bool tick, const char *prefix, char *list, size_t len)
{
    int k = 0;
    size_t used = 0;
    if (list && len)
        list[0] = 0;
    for (int i = 0; i < s->n; i++) {
        const xb_ls_member_t *m = &s->m[i];
        if (!m->present || !m->answers[0] || (tick ? m->ticked : m->answered) >= f ||
            (prefix && !publishes(m->publishes, prefix)))
            continue;
        k++;
        if (list && used < len) {
            char name[96];
            xb_ls_member_name(m, name, sizeof name);
            used += (size_t)snprintf(list + used, len - used, "%s%s", used ? "," : "", name);
        }
    }
    return k;
}

int xb_ls_owing(const xb_ls_set_t *s, int64_t f, const char *prefix, char *list, size_t len)
{
    return owing(s, f, false, prefix, list, len);
}

int xb_ls_owing_tick(const xb_ls_set_t *s, int64_t t, char *list, size_t len)
{
    return owing(s, t, true, NULL, list, len);
}

bool xb_ls_gone(xb_ls_set_t *s, const char *member)
{
    for (int i = 0; i < s->n; i++) {
        char name[96];
        xb_ls_member_name(&s->m[i], name, sizeof name);
        if (!strcmp(name, member)) {
            s->m[i].present = false;
            return true;
        }
    }
    return false;
}

bool xb_ls_has_names(const xb_ls_set_t *s, const char *names, char *missing, size_t len)
{
    bool all = true;
    size_t used = 0;
    if (missing && len)
        missing[0] = 0;
    char buf[512];
    snprintf(buf, sizeof buf, "%s", names);
    for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        bool found = false;
        for (int i = 0; i < s->n && !found; i++)
            found = s->m[i].present && !strcmp(s->m[i].source, tok);
        if (!found) {
            all = false;
            if (missing && used < len)
                used += (size_t)snprintf(missing + used, len - used, "%s%s", used ? "," : "", tok);
        }
    }
    return all;
}
