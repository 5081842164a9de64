/* The members of a lockstep set as LOCKSTEP messages describe them (pure
 * logic, no LCM): who joined, what each answers and publishes, which frame
 * each answered last, who is gone (LEAVE, or named in a MISSING).  The
 * simulator asks which members still owe the current frame; radio asks which
 * agents (publishers of COMMANDS_*) still owe it.  A member is (source, pid).
 * docs/DEVELOPING.md "Lockstep". */
#ifndef XB_LOCKSTEP_H
#define XB_LOCKSTEP_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "xb_lockstep_t.h"

#ifdef __cplusplus
extern "C" {
#endif

#define XB_LS_MAX_MEMBERS 32

typedef struct {
    char source[64];
    int32_t pid;
    char answers[64];    /* "" = observer */
    char publishes[128];
    bool present;        /* joined and not gone */
    int64_t answered;    /* frame_utime of its newest ANSWER, 0 = none */
    int64_t ticked;      /* CLOCK utime of its newest TICK, 0 = none */
} xb_ls_member_t;

typedef struct {
    xb_ls_member_t m[XB_LS_MAX_MEMBERS];
    int n;
    int64_t full;        /* messages of members that did not fit */
} xb_ls_set_t;

void xb_ls_init(xb_ls_set_t *s);
/* Takes one LOCKSTEP message.  Returns the member it concerns (the sender;
 * NULL for MISSING or when the table is full).  JOIN, ANSWER or TICK of a
 * gone member makes it present again; an ANSWER or TICK of an unknown sender
 * adds it as answering "?" (it joined before we listened).  A member that
 * arrives (or comes back) while frame `frame` and clock `tick` are in hand
 * never saw them: it counts as having answered and ticked them. */
xb_ls_member_t *xb_ls_take(xb_ls_set_t *s, const xb_lockstep_t *msg, int64_t frame, int64_t tick);
/* Members present (observers included). */
int xb_ls_present(const xb_ls_set_t *s);
/* Present members that answer frames, publish a channel starting with
 * prefix (NULL: any) and have not answered frame f.  Their "source/pid"
 * go into list (comma separated, may be NULL). */
int xb_ls_owing(const xb_ls_set_t *s, int64_t f, const char *prefix, char *list, size_t len);
/* The same for TICK: present answering members whose newest TICK is before
 * the CLOCK at t. */
int xb_ls_owing_tick(const xb_ls_set_t *s, int64_t t, char *list, size_t len);
/* Marks a member gone ("source/pid"); false if unknown. */
bool xb_ls_gone(xb_ls_set_t *s, const char *member);
/* "source/pid" of member i. */
void xb_ls_member_name(const xb_ls_member_t *m, char *out, size_t len);
/* True when the present members include one for each name of the comma
 * separated list (missing names go into list). */
bool xb_ls_has_names(const xb_ls_set_t *s, const char *names, char *missing, size_t len);

#ifdef __cplusplus
}
#endif
#endif
