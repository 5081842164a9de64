/* Wheel slip and adhesion, §3.4.3 eq. 3.30-3.31 and Abb. 3.20.
 *
 *   s = (v_r - v_b) / max(|v_r|, |v_b|)         (eq. 3.30, drive and brake slip)
 *   f_r = mu(s) f_Z                              (eq. 3.31)
 *
 * mu(s) is odd: it rises with zero curvature at s = 0 to mu_max at
 * |s| = slip_at_max (the adhesion limit) and falls smoothly to mu_slide at
 * |s| = 1, the shape of the measured curve of Abb. 3.20.  Below v_min the
 * denominator is held at v_min: eq. 3.30 is undefined for a wheel at rest. */
#ifndef SIM_ADHESION_H
#define SIM_ADHESION_H

namespace sim {

struct Adhesion {
    double mu_max, slip_at_max, mu_slide;
    double v_min;  // m/s, regularisation of eq. 3.30
    double inv_peak, inv_fall;  // 1 / slip_at_max, 1 / (1 - slip_at_max)
};

Adhesion make_adhesion(double mu_max, double slip_at_max, double mu_slide, double v_min);

double slip(const Adhesion &a, double v_r, double v_b);
// Denominator of eq. 3.30 as used by slip().
double slip_scale(const Adhesion &a, double v_r, double v_b);
// slip() and its derivatives ds/dv_r and ds/dv_b, the denominator's change
// included (Newton converges quadratically on it).
double slip_with_gradient(const Adhesion &a, double v_r, double v_b, double *ds_dvr, double *ds_dvb);
// mu(s) and its derivative dmu/ds.
double mu_of_slip(const Adhesion &a, double s, double *dmu_ds);

}  // namespace sim
#endif
