/* The scalar type of the shared maths: double on the host, float in the
 * firmware (built with -DXB_REAL_FLOAT; the Cortex-M4F FPU has no double). */
#ifndef XB_REAL_H
#define XB_REAL_H
#include <math.h>

#ifdef XB_REAL_FLOAT
typedef float xb_real;
#define XB_R(x) x##f
#define xb_sin sinf
#define xb_cos cosf
#define xb_atan2 atan2f
#define xb_sqrt sqrtf
#define xb_fabs fabsf
#define xb_fmod fmodf
#define xb_hypot hypotf
#else
typedef double xb_real;
#define XB_R(x) x
#define xb_sin sin
#define xb_cos cos
#define xb_atan2 atan2
#define xb_sqrt sqrt
#define xb_fabs fabs
#define xb_fmod fmod
#define xb_hypot hypot
#endif

#define XB_PI XB_R(3.14159265358979323846)

/* The float build gets its own symbol names (xb_kin_C_f32 ...), so a host
 * program that links both the double library and the firmware's float one
 * (the simulator does) can never call the wrong precision. */
#ifdef XB_REAL_FLOAT
#define XB_REAL_FN(name) name##_f32
#else
#define XB_REAL_FN(name) name
#endif
#endif
