/* Planar poses and frame transforms.  Field frame: origin at the centre spot,
 * +x toward the blue goal, +y left; robot frame: +x forward, +y left; angles
 * counter-clockwise, wrapped to (-pi, pi]. */
#ifndef XB_GEOM_H
#define XB_GEOM_H
#include "xb_real.h"

#define xb_wrap_angle XB_REAL_FN(xb_wrap_angle)
#define xb_pose_compose XB_REAL_FN(xb_pose_compose)
#define xb_pose_inverse XB_REAL_FN(xb_pose_inverse)
#define xb_pose_relative XB_REAL_FN(xb_pose_relative)
#define xb_rotate XB_REAL_FN(xb_rotate)
#define xb_to_global XB_REAL_FN(xb_to_global)
#define xb_to_local XB_REAL_FN(xb_to_local)

typedef struct { xb_real x, y; } xb_vec2_t;
typedef struct { xb_real x, y, phi; } xb_pose_t;

xb_real xb_wrap_angle(xb_real a);
/* Signed smallest difference a - b, wrapped. */
static inline xb_real xb_angle_diff(xb_real a, xb_real b) { return xb_wrap_angle(a - b); }

/* a (+) b: b expressed in a's frame, returned in a's parent frame. */
xb_pose_t xb_pose_compose(xb_pose_t a, xb_pose_t b);
xb_pose_t xb_pose_inverse(xb_pose_t a);
/* The pose of b seen from a (a^-1 (+) b). */
xb_pose_t xb_pose_relative(xb_pose_t a, xb_pose_t b);

xb_vec2_t xb_rotate(xb_vec2_t v, xb_real phi);
/* A point in the frame of pose p -> the parent frame, and back. */
xb_vec2_t xb_to_global(xb_pose_t p, xb_vec2_t local);
xb_vec2_t xb_to_local(xb_pose_t p, xb_vec2_t global);
#endif
