/* Self-supervised refinement of the colour classes.  After a first teach,
 * the vision's own confident results label new samples: every robot whose
 * jersey was read completely (team marker and four bit markers, fit
 * residual below max_rms, not reconstructed) and that the previous frame
 * saw with the same team and ID nearby gives the pixels around its marker
 * centres (team colour, green or white by its ID bit) and two spots of its
 * black top; a confident ball large enough in the image gives orange; a grid over the rest of the
 * image gives carpet where the current model already finds carpet nearest.
 * The samples go into class statistics of their own, which are added to
 * the taught ones to make the next model, so the classes follow the light
 * over the whole field.  With a half-life, older samples fade (the light of
 * the day changes).  Pure logic: frames and results in, a model out. */
#ifndef XBV_REFINE_HPP
#define XBV_REFINE_HPP
#include <vector>

#include "colour_model.hpp"
#include "pipeline.hpp"

namespace xbv {

struct RefineParams {
    double max_rms = 0.006;             /* m, jersey fit residual of a confident robot */
    double consistent_dist = 0.12;      /* m: the previous frame's robot of the same team and ID */
    double marker_fraction = 0.5;       /* sample disc radius / marker radius (the centre stays sharp under blur) */
    double black_max_speed = 2.0;       /* m/s: black top spots only from slower robots (blur reaches them) */
    double ball_min_confidence = 0.7;
    double ball_min_radius_px = 3.0;    /* a smaller ball image is mostly edge pixels mixed with the carpet */
    int background_step = 0;            /* px between carpet samples; 0 = width / 48 */
    double background_clearance = 0.25; /* m from every robot and the ball */
    double background_accept = 2.0;     /* carpet sample if carpet is nearest within this x threshold */
};

class Refiner {
  public:
    Refiner(const xb_camera_model_t &cam, const ColourModel &taught, const RefineParams &p = RefineParams());

    /* The samples of one processed frame: img is what the pipeline read
     * (Pipeline::image()), res its result, utime the frame time. */
    void collect(const uint8_t *img, size_t stride, xbv_order_t order, const Result &res, int64_t utime);
    /* The taught statistics plus the collected ones. */
    ColourModel model() const;
    /* Makes m the model that judges carpet samples (after a rebuild). */
    void set_current(const ColourModel &m) { current_ = m; }
    /* Scales the collected statistics by f (forgetting). */
    void decay(double f);
    double collected(int cls) const { return acc_[cls].n; }
    long confident_robots() const { return confident_; }

  private:
    void sample_disc(int cls, const uint8_t *img, size_t stride, xbv_order_t order, double u, double v, double r);
    bool consistent(const xbv_robot_t &r, int64_t utime, double *speed) const;
    void collect_robot(const xbv_robot_t &r, double speed, const uint8_t *img, size_t stride, xbv_order_t order);
    void collect_background(const uint8_t *img, size_t stride, xbv_order_t order, const Result &res);

    xb_camera_model_t cam_;
    ColourModel taught_, current_;
    RefineParams p_;
    std::array<ClassAccum, 7> acc_;
    std::vector<xbv_robot_t> prev_;
    int64_t prev_utime_ = 0;
    long confident_ = 0;
};

} // namespace xbv
#endif
