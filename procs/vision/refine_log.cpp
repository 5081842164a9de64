/* The log passes of refine_log.hpp. */
#include "refine_log.hpp"

#include <lcm/eventlog.h>

#include "xbv_frame_view.h"

namespace xbv {

/* One pass: every chosen frame through the pipeline and the refiner. */
static bool run_pass(const std::string &log, const RefineLogOptions &o, Pipeline &pipe, Refiner &ref, RefinePass &st,
                     std::string &err)
{
    lcm_eventlog_t *ev_log = lcm_eventlog_create(log.c_str(), "r");
    if (!ev_log) {
        err = "cannot open LCM log '" + log + "'";
        return false;
    }
    long index = 0;
    for (lcm_eventlog_event_t *ev; (ev = lcm_eventlog_read_next_event(ev_log)); lcm_eventlog_free_event(ev)) {
        if (o.channel != ev->channel || index++ % o.step)
            continue;
        xb_frame_t f;
        const char *why_not;
        if (xbv_frame_view(ev->data, ev->datalen, &f, &why_not)) { /* in place: the event owns the pixels */
            st.bad_frames++;
            continue;
        }
        std::string why;
        if ((o.camera_id < 0 || f.camera_id == o.camera_id) && pipe.process_frame(f, why)) {
            const Result &res = pipe.result();
            const Pipeline::Image &img = pipe.image();
            ref.collect(img.data, img.stride, img.order, res, f.utime);
            st.frames++;
            st.robots += (long)res.robots.size();
            for (const xbv_robot_t &r : res.robots)
                st.complete += r.markers_seen == 0x1f && !r.reconstructed;
        } else if (!why.empty()) {
            st.bad_frames++;
        }
    }
    lcm_eventlog_destroy(ev_log);
    return true;
}

bool refine_from_log(const std::string &log, const xb_camera_model_t &cam, const RefineLogOptions &o,
                     const RefineParams &rp, ColourModel &model, const std::function<void(const RefinePass &)> &report,
                     std::string &err)
{
    Refiner ref(cam, model, rp);
    ColourModel current = model;
    for (int pass = 1; pass <= o.passes; pass++) {
        xbv_lut_t lut;
        if (xbv_lut_init(&lut, o.bits)) {
            err = "cannot allocate a LUT";
            return false;
        }
        current.build_lut(&lut);
        Pipeline pipe(cam, lut, PipelineOptions{});
        RefinePass st{pass, 0, 0, 0, 0, 0};
        long before = ref.confident_robots();
        if (!run_pass(log, o, pipe, ref, st, err))
            return false;
        if (st.frames == 0) {
            err = "LCM log '" + log + "': no frame of " + std::to_string(cam.width) + "x" + std::to_string(cam.height) +
                  " on " + o.channel;
            return false;
        }
        st.confident = ref.confident_robots() - before;
        current = ref.model();
        ref.set_current(current);
        if (report)
            report(st);
    }
    model = current;
    return true;
}

} // namespace xbv
