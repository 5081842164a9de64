#include "adhesion.h"

#include <algorithm>
#include <cmath>

namespace sim {

Adhesion make_adhesion(double mu_max, double slip_at_max, double mu_slide, double v_min)
{
    return {mu_max, slip_at_max, mu_slide, v_min, 1 / slip_at_max, 1 / (1 - slip_at_max)};
}

double slip_scale(const Adhesion &a, double v_r, double v_b)
{
    return std::max(std::max(std::fabs(v_r), std::fabs(v_b)), a.v_min);
}

double slip(const Adhesion &a, double v_r, double v_b)
{
    return (v_r - v_b) / slip_scale(a, v_r, v_b);
}

double slip_with_gradient(const Adhesion &a, double v_r, double v_b, double *ds_dvr, double *ds_dvb)
{
    const double scale = slip_scale(a, v_r, v_b), s = (v_r - v_b) / scale, inv = 1 / scale;
    *ds_dvr = inv;
    *ds_dvb = -inv;
    // d(scale)/dv is sign(v) for the speed that sets the denominator
    if (scale == std::fabs(v_r) && scale > a.v_min)
        *ds_dvr -= s * (v_r < 0 ? -inv : inv);
    else if (scale == std::fabs(v_b) && scale > a.v_min)
        *ds_dvb -= s * (v_b < 0 ? -inv : inv);
    return s;
}

double mu_of_slip(const Adhesion &a, double s, double *dmu_ds)
{
    const double sign = s < 0 ? -1 : 1, x = std::min(std::fabs(s), 1.0);
    double mu, d;
    if (x <= a.slip_at_max) {
        // parabola through 0 with its vertex at the adhesion limit
        const double t = x * a.inv_peak;
        mu = a.mu_max * t * (2 - t);
        d = a.mu_max * (2 - 2 * t) * a.inv_peak;
    } else {
        // smoothstep from mu_max down to the sliding value
        const double t = (x - a.slip_at_max) * a.inv_fall;
        const double h = t * t * (3 - 2 * t);
        mu = a.mu_max + (a.mu_slide - a.mu_max) * h;
        d = (a.mu_slide - a.mu_max) * 6 * t * (1 - t) * a.inv_fall;
    }
    if (std::fabs(s) > 1)
        d = 0;
    if (dmu_ds)
        *dmu_ds = d;
    return sign * mu;
}

}  // namespace sim
