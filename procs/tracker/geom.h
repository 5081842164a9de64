/* lib/xb_geom.h for C++: the C header has no extern "C" guard of its own. */
#ifndef TRACKER_GEOM_H
#define TRACKER_GEOM_H
extern "C" {
#include "xb_geom.h"
}
#endif
