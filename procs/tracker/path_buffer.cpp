/* Distance-sampled path history (see path_buffer.h). */
#include "path_buffer.h"

#include <cmath>

namespace xbt {

void path_add(PathBuffer *b, double x, double y, int64_t t, double spacing, int max_points)
{
    if (!b->points.empty()) {
        const PathPoint &last = b->points.back();
        if (std::hypot(x - last.x, y - last.y) < spacing)
            return;
    }
    b->points.push_back({x, y, t});
    while ((int)b->points.size() > max_points)
        b->points.pop_front();
}

} // namespace xbt
