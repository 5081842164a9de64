/* The path buffer of one object (§4.3 "Pfadpuffer"): its recent trajectory,
 * a point whenever it has moved path_spacing since the last point, at most
 * path_points points (the oldest go first). */
#ifndef PATH_BUFFER_H
#define PATH_BUFFER_H
#include <cstdint>
#include <deque>

namespace xbt {

struct PathPoint {
    double x, y;
    int64_t t;
};

struct PathBuffer {
    std::deque<PathPoint> points;
};

void path_add(PathBuffer *b, double x, double y, int64_t t, double spacing, int max_points);

} // namespace xbt
#endif
