/* Loading the image of a label block (teach.hpp): an image file, or one
 * FRAME of an LCM log read with lcm_eventlog and decoded like the vision does. */
#include <lcm/eventlog.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline.hpp"
#include "teach.hpp"
#include "xb_msg_types.h"

namespace xbv {

static bool load_log_frame(const LabelledImage &li, cv::Mat &rgb, std::string &err)
{
    lcm_eventlog_t *log = lcm_eventlog_create(li.log_path.c_str(), "r");
    if (!log) {
        err = "cannot open LCM log '" + li.log_path + "'";
        return false;
    }
    long seen = 0;
    bool ok = false;
    err = "LCM log '" + li.log_path + "' has no frame " + std::to_string(li.frame_index) + " on " + li.channel;
    for (lcm_eventlog_event_t *ev; (ev = lcm_eventlog_read_next_event(log));) {
        bool mine = li.channel == ev->channel && seen++ == li.frame_index;
        if (mine) {
            xb_frame_t f;
            char why[256];
            if (xb_msg_decode(XB_MSG(frame_t), ev->data, ev->datalen, &f, why, sizeof why) < 0) {
                err = "LCM log '" + li.log_path + "': event " + std::to_string(ev->eventnum) + ": " + why;
            } else {
                std::string why = check_frame(f, f.width, f.height);
                ok = why.empty() && frame_to_rgb(f, rgb, why);
                if (!ok)
                    err = "LCM log '" + li.log_path + "': " + why;
                xb_frame_t_decode_cleanup(&f);
            }
        }
        lcm_eventlog_free_event(ev);
        if (mine)
            break;
    }
    lcm_eventlog_destroy(log);
    return ok;
}

bool load_labelled_image(const LabelledImage &li, const std::string &image_dir, cv::Mat &rgb, std::string &err)
{
    if (!li.log_path.empty())
        return load_log_frame(li, rgb, err);
    std::string path = li.image_path;
    if (!image_dir.empty())
        path = image_dir + "/" + path.substr(path.rfind('/') + 1);
    cv::Mat bgr = cv::imread(path);
    if (bgr.empty()) {
        err = "cannot read image '" + path + "'";
        return false;
    }
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return true;
}

} // namespace xbv
