/* The field markings of config/field-*.cfg as segments and arcs, with the
 * distance of a floor point to the nearest one (used to draw the lines). */
#ifndef XB_FIELD_LINES_HPP
#define XB_FIELD_LINES_HPP
#include <vector>

#include "xb_params.h"

class xb_field_lines {
  public:
    explicit xb_field_lines(const xb_field_params_t &f);
    double distance(double x, double y) const;

    struct Seg {
        double x0, y0, x1, y1;
    };
    struct Arc {
        double cx, cy, r, a0, a1; /* counter-clockwise from a0 to a1, radians */
    };
    /* The markings themselves (the viewer draws them). */
    const std::vector<Seg> &segments() const { return segs_; }
    const std::vector<Arc> &arcs() const { return arcs_; }

  private:
    std::vector<Seg> segs_;
    std::vector<Arc> arcs_;
};
#endif
