/* Formations as the thesis models them (§4.7.4-4.7.6, Abb. 4.12, 4.14,
 * Tab. 4.3, 4.4): F = (R, Pi), a base constellation R of 2..15 members
 * (id, x, y, phi: the places relative to the virtual formation object) and
 * per member one polar single bond pi = (reference, angle, distance,
 * orientation), each parameter fixed or free.  The reference is the
 * virtual object, another member (the real robot) or another member's
 * mask, so stars, chains and trees can be built; a cycle of references is
 * refused.  The virtual object has its own id (16 + k, beside the robots'
 * 0..15) and a pivot: the centroid of the members (eq. 4.3), the centre
 * of their bounding box, or one member.
 *
 * A bond puts its mask at  ref.p + distance * (cos, sin)(ref.phi + angle)
 * with heading ref.phi + orientation.  A free parameter takes the value
 * the robot has now relative to its reference (Tab. 4.4 line 07: "take
 * the set-point from the current object").
 *
 * This file: the model, the base constellations (current poses, templates
 * line / wedge / circle / grid), the bonds of the three structures of
 * Tab. 4.3, the pivot, validation and the masks of bond-based structures
 * (block).  The line's path-following and the rout's drift are in
 * formation_structures.h.  Pure: no LCM, no clock. */
#ifndef FORMATION_MODEL_H
#define FORMATION_MODEL_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define FM_MAX_MEMBERS 15
#define FM_MIN_MEMBERS 2
#define FM_VIRTUAL_ID0 16 /* the first virtual object's id */
#define FM_MAX_OBJECTS 128 /* ids 0..15 robots, 16..127 virtual objects */
#define FM_PATH_MAX 1024  /* points of the line's path buffer */

enum { FM_BLOCK = 0, FM_LINE = 1, FM_ROUT = 2 };                /* = xb_formation_t.STRUCTURE_* */
enum { FM_PIVOT_CENTROID = 0, FM_PIVOT_BBOX = 1, FM_PIVOT_MEMBER = 2 };
enum { FM_REF_VIRTUAL = 0, FM_REF_MEMBER = 1, FM_REF_MASK = 2 };
enum { FM_FREE_ANGLE = 1, FM_FREE_DISTANCE = 2, FM_FREE_ORIENTATION = 4 }; /* = formation_bond_t.free_mask */
enum { FM_TEMPLATE_LINE = 0, FM_TEMPLATE_WEDGE = 1, FM_TEMPLATE_CIRCLE = 2, FM_TEMPLATE_GRID = 3 };

typedef struct {
    double x, y, phi;
} fm_pose_t;

typedef struct {
    double x, y, phi, vx, vy, omega;
} fm_state_t;

typedef struct {
    int ref_kind;        /* FM_REF_* */
    int ref_id;          /* robot id of the reference member (MEMBER, MASK) */
    double angle;        /* bearing from the reference in its frame, rad */
    double distance;     /* m */
    double orientation;  /* heading relative to the reference's, rad */
    unsigned free;       /* FM_FREE_* bits: not fixed */
} fm_bond_t;

/* The line's path buffer: the head's positions, every `step` metres. */
typedef struct {
    int n;                       /* points (oldest first) */
    double x[FM_PATH_MAX], y[FM_PATH_MAX], s[FM_PATH_MAX]; /* s: arc length (grows; old points drop out) */
} fm_trace_t;

typedef struct {
    char name[32];
    int structure;               /* FM_BLOCK / FM_LINE / FM_ROUT */
    int virtual_id;
    int pivot, pivot_member;     /* FM_PIVOT_*, the member's id for FM_PIVOT_MEMBER */
    int tmpl;                    /* FM_TEMPLATE_* the base came from, -1: places given */
    int n;
    int id[FM_MAX_MEMBERS];
    fm_pose_t base[FM_MAX_MEMBERS]; /* R: places relative to the virtual object */
    fm_bond_t bond[FM_MAX_MEMBERS]; /* Pi */
    /* structure parameters (Tab. 4.3, config/formations/) */
    double spacing;              /* line: bond distance to the predecessor, m */
    double drift_speed;          /* rout: masks drift back to their places at this speed, m/s */
    double limit;                /* rout: a mask stays within this distance of its place, m */
    double clearance;            /* rout: masks keep this gap to obstacles beyond both radii, m */
    double lag;                  /* rout: a mask waits for its robot when this far ahead of it, m */
    double speed;                /* virtual object: speed limit, m/s */
    double accel;                /* m/s^2 */
    double omega;                /* rad/s */
} fm_formation_t;

/* The formation's masks at one instant. */
typedef struct {
    fm_state_t virt;                  /* the virtual object: pose and velocity */
    fm_state_t mask[FM_MAX_MEMBERS];  /* per member (index as in fm_formation_t.id) */
    int place[FM_MAX_MEMBERS];        /* rout: the base place member i holds now (swaps) */
    double rel[FM_MAX_MEMBERS][2];    /* rout: mask i in the virtual object's frame */
    double trace_s[FM_MAX_MEMBERS];   /* line: arc length of mask i on the head's trace */
    double trace_v[FM_MAX_MEMBERS];   /* line: its speed along the trace, m/s */
    fm_trace_t trace;                 /* line: the head's path buffer */
    bool valid;
} fm_masks_t;

/* The objects a formation is made of, as it sees them: valid[i], pose[i]
 * for robot id i (0..15) or virtual object id i (16..127: nesting). */
typedef struct {
    bool valid[FM_MAX_OBJECTS];
    fm_state_t pose[FM_MAX_OBJECTS];
} fm_robots_t;

/* Defaults: name, structure, 0 members, speed 1 m/s, accel 1.5, omega 1.5,
 * spacing 0.4, drift 0.6 m/s, limit 0.8 m, clearance 0.15 m (beyond the
 * planner's clearance to opponents, so a robot can reach its mask), lag 0.25 m. */
void fm_init(fm_formation_t *f, const char *name, int structure, int virtual_id);

/* The base constellation around its pivot from n poses (ids[i], poses[i]),
 * the virtual object's heading phi.  Returns the virtual pose in *virt. */
int fm_base_from_poses(fm_formation_t *f, int n, const int *ids, const fm_pose_t *poses, double phi,
                       fm_pose_t *virt, char *why, size_t whylen);
/* The base constellation from a template with `spacing` between neighbours;
 * members face phi = 0 of the virtual object (the line: one behind the
 * other along -x, the head first). */
int fm_base_from_template(fm_formation_t *f, int tmpl, int n, const int *ids, double spacing, char *why,
                          size_t whylen);
/* A template's places to the robots seen (virt: the virtual object's pose):
 * the assignment with the least sum of squared ways (pairwise exchanges
 * until none shortens it), so that robots driving straight to their
 * places do not cross each other's ways.  Only for a template's base with
 * every bond to the virtual object (not a line: its order is its chain). */
void fm_assign_places(fm_formation_t *f, const fm_pose_t *virt, const fm_robots_t *r);
/* The bonds of a structure of Tab. 4.3 from the base constellation:
 * block: every member to the virtual object, all fixed; line: the head
 * (member 0) is the virtual object, each other member to its predecessor's
 * mask, distance fixed, angle and orientation free; rout: to the virtual
 * object, angle and distance dynamic (the drift), orientation free. */
void fm_bonds_for_structure(fm_formation_t *f);

/* Checks members (2..15, ids 0..127 -- 16.. another formation's virtual
 * object, not its own --, no id twice), bonds (references to
 * members of this formation, no cycle, finite values, distance >= 0) and
 * the pivot.  Returns 0, or -1 with the reason. */
int fm_validate(const fm_formation_t *f, char *why, size_t whylen);
/* Members in an order in which every reference comes first (-1: a cycle). */
int fm_bond_order(const fm_formation_t *f, int *order);
int fm_member_index(const fm_formation_t *f, int id);

/* The pivot of the real constellation (robots missing are left out; the
 * virtual pose is kept when none is seen).  x, y only. */
bool fm_pivot(const fm_formation_t *f, const fm_robots_t *r, double *x, double *y);

/* The masks of a bond-based formation (block; rout's places) for the
 * virtual object's state virt: each bond in reference order.  A bond to
 * a member that is not seen uses that member's mask (graceful degrade).
 * Velocities follow the virtual object's (rigid motion). */
void fm_masks_from_bonds(const fm_formation_t *f, const fm_state_t *virt, const fm_robots_t *r, fm_state_t *mask);

/* The place of one bond given its reference's state, as a pose. */
fm_state_t fm_bond_apply(const fm_bond_t *b, const fm_state_t *ref, const fm_state_t *self_now);

double fm_wrap(double a);
#endif
