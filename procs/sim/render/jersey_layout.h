/* The jersey of DESIGN.md §3 as numbers, shared by the renderer, the vision
 * and their tests: robot frame +x forward, +y left, metres. */
#ifndef XB_JERSEY_LAYOUT_H
#define XB_JERSEY_LAYOUT_H

#define XB_ROBOT_RADIUS 0.090
#define XB_ROBOT_TOP 0.150
#define XB_TEAM_MARKER_RADIUS 0.025
#define XB_BIT_MARKER_RADIUS 0.020
#define XB_BALL_RADIUS 0.0215

/* Bit i (ID = sum bit_i * 2^i, eq. 4.2): 0 front right, 1 front left,
 * 2 back left, 3 back right.  Near (front) pair 56 mm, far (back) 68 mm. */
static const double XB_BIT_MARKER_POS[4][2] = {
    {+0.030, -0.047}, {+0.030, +0.047}, {-0.055, +0.040}, {-0.055, -0.040}};

/* Colour classes (DESIGN.md §3; values of xb_segment_t CLASS_*). */
enum {
    XB_CLASS_NONE = -1,
    XB_CLASS_CARPET = 0,
    XB_CLASS_WHITE = 1,
    XB_CLASS_GREEN = 2,
    XB_CLASS_ORANGE = 3,
    XB_CLASS_YELLOW = 4,
    XB_CLASS_BLUE = 5,
    XB_CLASS_BLACK = 6,
    XB_NUM_CLASSES = 7
};
#endif
