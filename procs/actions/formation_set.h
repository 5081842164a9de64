/* The formations of one actions process (§4.7.4, Abb. 4.13): up to four
 * formations of its team, each with its virtual formation object, run
 * inside the actions core (act_core_t.formations).
 *
 * The virtual object takes the actions a robot takes, by its id on
 * ACTIONS_<team> or through KIND_FORMATION_MOVE on USER_<team>: GOTO (pose),
 * FOLLOW_PATH (its points, at params[1] m/s or the formation's speed) and
 * STOP.  A block's or rout's virtual object moves on a bang-bang profile
 * (translation at 0.6 of the formation's speed, turning so that no member
 * on it goes faster than the speed), and it waits for the real
 * constellation: its time runs slower when a member falls behind its mask
 * (full speed up to 0.08 m, standing at 0.25 m).  A line's virtual object
 * is its head robot: the move is the head's action, and the members follow
 * its trace.  Every frame the masks are derived (formation_model.h,
 * formation_structures.h); members run FORMATION_MEMBER toward them.
 *
 * Nesting (Abb. 4.13): a block's member may be another formation's virtual
 * object (id 16..); that formation then moves with its mask in the parent
 * (a move of its own is refused), and the parent waits for the slowest
 * robot of the whole tree.  A line cannot be a member (its virtual object
 * is its head robot), and only a block has formations as members.
 *
 * Bad input is refused with a reason (report function, counted): a bond to
 * a robot that is not a member or not ours, a cycle of references, a robot
 * already in another formation, a virtual id twice.  A member that
 * disappears keeps its mask and the others go on (the leash ignores it).
 * Pure: no LCM; times from the core's world. */
#ifndef FORMATION_SET_H
#define FORMATION_SET_H
#include "act_core.h"
#include "formation_structures.h"
#include "xb_formation_t.h"

#define FM_SET_MAX 4

enum { FM_MOVE_NONE = 0, FM_MOVE_GOTO = 1, FM_MOVE_PATH = 2 };

typedef struct {
    bool used;
    int parent;                /* virtual id of the formation this one is a member of, -1: none */
    fm_formation_t f;
    fm_masks_t m;
    int move;                  /* FM_MOVE_* */
    double gx, gy, gphi;       /* GOTO */
    act_path_t path;           /* FOLLOW_PATH */
    double path_s, path_v, path_speed;
    double scale;              /* the leash: the virtual object's time rate */
    int64_t t_last;
    bool changed;              /* publish now */
    int64_t pub_t;
} fm_entry_t;

typedef struct fm_set {
    int team;
    fm_entry_t e[FM_SET_MAX];
    int64_t refused, defined;
    xb_formation_bond_t bonds[FM_MAX_MEMBERS]; /* output buffer of fm_set_message */
    char dir[256];             /* formation files by name (KIND_FORMATION); "" = none */
    int64_t seq;
} fm_set_t;

void fm_set_init(fm_set_t *s, int team);
void fm_set_free(fm_set_t *s);

/* Defines f (validated; its members must be the core's robots, in no other
 * formation).  virt: the virtual object's pose (NULL: the pivot of the
 * members now seen, heading 0).  Members get FORMATION_MEMBER.  Returns 0,
 * or -1 with the reason (also reported). */
int fm_set_define(fm_set_t *s, act_core_t *c, const fm_formation_t *f, const fm_pose_t *virt, char *why,
                  size_t whylen);
/* Groups robots ids[0..n) as a structure: from their current poses
 * (tmpl < 0) or a template with spacing.  virtual id: the next free one. */
int fm_set_group(fm_set_t *s, act_core_t *c, const char *name, int structure, int tmpl, int n, const int *ids,
                 double spacing, char *why, size_t whylen);
/* Ends a formation: its members stop. */
int fm_set_dissolve(fm_set_t *s, act_core_t *c, int virtual_id);
fm_entry_t *fm_set_find(fm_set_t *s, int virtual_id);
fm_entry_t *fm_set_find_name(fm_set_t *s, const char *name);
/* The formation robot id is a member of (NULL: none), and its index. */
fm_entry_t *fm_set_of_member(fm_set_t *s, int id, int *index);

/* An action for a virtual object (GOTO, FOLLOW_PATH with points, STOP). */
int fm_set_move(fm_set_t *s, act_core_t *c, int virtual_id, const act_action_t *a, const act_path_t *points,
                char *why, size_t whylen);
/* Entry of ACTIONS_<team> with a virtual id.  Returns 0 if taken, 1 if refused. */
int fm_set_on_action(fm_set_t *s, act_core_t *c, const xb_robot_action_t *r);
/* USER_<team> KIND_GROUP / KIND_FORMATION (name "block", "line", "rout",
 * optionally ":line", ":wedge", ":circle", ":grid" for a template, or the
 * name of a file in dir: its members, or the selected robots in its
 * members' order when as many are selected) /
 * KIND_FORMATION_MOVE (formation by name or by its members) / KIND_RELEASE
 * of a member.  Returns 0 if taken, 1 if refused. */
int fm_set_on_user(fm_set_t *s, act_core_t *c, const xb_user_cmd_t *m);

/* Each frame, after the core has the world: virtual objects and masks. */
void fm_set_frame(fm_set_t *s, act_core_t *c);
/* The mask of robot id (false: not a member); mates: the other members (bit per id). */
bool fm_set_mask(const fm_set_t *s, int id, fm_state_t *mask, uint16_t *mates);

/* FORMATION_<team> of entry k, if due (every 100 ms or changed); the
 * message points into s (valid until the next call). */
bool fm_set_message(fm_set_t *s, int k, int64_t now, bool force, xb_formation_t *msg);
#endif
