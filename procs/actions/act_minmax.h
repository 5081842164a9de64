/* fmin and fmax as glibc computes them (a tie gives the first argument, a
 * NaN the other one: the same bits, signed zeros included), inlined: the
 * compiler calls the library for fmin/fmax unless it may ignore NaNs and
 * signed zeros, and the planner's inner loops call them millions of times
 * a second. */
#ifndef ACT_MINMAX_H
#define ACT_MINMAX_H
#include <math.h>

static inline double act_fmin(double x, double y) { return x <= y ? x : y < x ? y : isnan(y) ? x : y; }
static inline double act_fmax(double x, double y) { return x >= y ? x : y > x ? y : isnan(y) ? x : y; }
#endif
