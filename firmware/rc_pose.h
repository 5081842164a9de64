/* Planar pose of the firmware's public structs.  Always float, independent
 * of XB_REAL_FLOAT: a double host program (the simulator) that includes
 * robocon.h must see the same struct layout the float firmware was built
 * with.  Inside the firmware it converts to xb_pose_t (float there). */
#ifndef RC_POSE_H
#define RC_POSE_H
typedef struct {
    float x, y, phi;
} rc_pose_t;
#endif
