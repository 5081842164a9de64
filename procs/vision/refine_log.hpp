/* Offline refinement (teach-colors --refine LOG): the FRAMEs of an LCM log
 * run through the vision pipeline with the model's LUT while a Refiner
 * collects; after each pass over the log the model is rebuilt from the
 * taught plus the collected statistics and the next pass uses it. */
#ifndef XBV_REFINE_LOG_HPP
#define XBV_REFINE_LOG_HPP
#include <functional>
#include <string>

#include "refine.hpp"

namespace xbv {

struct RefineLogOptions {
    std::string channel = "FRAME";
    int camera_id = -1; /* -1 = every camera */
    int step = 1;       /* every step-th frame */
    int passes = 3;
    int bits = 5;       /* of the LUT used while refining */
};

struct RefinePass {
    int pass;
    long frames, robots, complete, confident, bad_frames;
};

/* model becomes the refined model; report is called after each pass. false with a reason. */
bool refine_from_log(const std::string &log, const xb_camera_model_t &cam, const RefineLogOptions &o,
                     const RefineParams &rp, ColourModel &model, const std::function<void(const RefinePass &)> &report,
                     std::string &err);

} // namespace xbv
#endif
