/* vision (§4.6): FRAME in; classification through the LUT, line-coincidence
 * segmentation, jersey recognition, ball, pixel -> field; SEGMENTS and
 * DETECTIONS out.  The work is in pipeline.hpp; this file is options and
 * LCM wiring. */
#include <getopt.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>

#include "pipeline.hpp"
#include "teach.hpp"
#include "xb_msg_types.h"
#include "xb_opt.h"
#include "xb_proc.h"

namespace {
struct Options {
    std::string url, lut, calibration, config, frame_ch = "FRAME", seg_ch = "SEGMENTS", det_ch = "DETECTIONS";
    std::string classes;
    bool segments = true;
    int camera_id = -1; /* -1 = every camera */
};

void usage(FILE *f)
{
    fprintf(f, "usage: vision --lut FILE --calibration FILE [options]\n"
               "Classifies, segments and recognises robots and the ball in every FRAME.\n"
               "  --lut FILE            colour look-up table from teach-colors\n"
               "  --calibration FILE    camera calibration (OpenCV YAML: camera_matrix, distortion_coefficients,\n"
               "                        rvec, tvec; field frame, metres)\n"
               "  --config FILE         field config (default config/field-ssl2008.cfg): the ball is searched\n"
               "                        inside the field and its boundary strip\n"
               "  --classes LIST        classes to segment, comma separated (default white,green,orange,yellow,blue)\n"
               "  --frame-channel CH    input (default FRAME)\n"
               "  --segments-channel CH / --detections-channel CH   outputs (default SEGMENTS / DETECTIONS)\n"
               "  --no-segments         do not publish SEGMENTS\n"
               "  --camera-id N         only frames of this camera (one vision per calibrated camera; default all)\n"
               "  --lcm-url URL         LCM provider (default $LCM_DEFAULT_URL; frames need recv_buf_size)\n"
               XB_PROC_TIME_USAGE
               "  --help\n");
}

int parse(int argc, char **argv, Options &o)
{
    enum { FRAME_CH = 256, SEG_CH, DET_CH, NO_SEG, CAMERA };
    static const struct option longopts[] = {
        {"lut", required_argument, 0, 'l'},         {"calibration", required_argument, 0, 'c'},
        {"config", required_argument, 0, 'f'},      {"classes", required_argument, 0, 'k'},
        {"frame-channel", required_argument, 0, FRAME_CH}, {"segments-channel", required_argument, 0, SEG_CH},
        {"detections-channel", required_argument, 0, DET_CH}, {"no-segments", no_argument, 0, NO_SEG},
        {"camera-id", required_argument, 0, CAMERA},
        {"lcm-url", required_argument, 0, 'u'},     {"help", no_argument, 0, 'h'},
        XB_PROC_TIME_LONGOPTS, {0, 0, 0, 0}};
    for (int c; (c = getopt_long(argc, argv, "", longopts, nullptr)) != -1;) {
        switch (c) {
        case 'l': o.lut = optarg; break;
        case 'c': o.calibration = optarg; break;
        case 'f': o.config = optarg; break;
        case 'k': o.classes = optarg; break;
        case FRAME_CH: o.frame_ch = optarg; break;
        case SEG_CH: o.seg_ch = optarg; break;
        case DET_CH: o.det_ch = optarg; break;
        case NO_SEG: o.segments = false; break;
        case CAMERA:
            if (xb_opt_int("vision", "--camera-id", optarg, 0, 32767, &o.camera_id))
                return 1;
            break;
        case 'u': o.url = optarg; break;
        case 'h': usage(stdout); exit(0);
        default: {
            int t = xb_proc_time_option(c, optarg);
            if (t > 0)
                break;
            if (t == 0)
                usage(stderr);
            return t < 0 ? 1 : 2;
        }
        }
    }
    if (optind < argc) {
        fprintf(stderr, "vision: unexpected argument '%s'\n", argv[optind]);
        return 1;
    }
    if (o.lut.empty() || o.calibration.empty()) {
        usage(stderr);
        return 2;
    }
    return 0;
}

/* "white,green" -> class bit mask; 0 with a message on an unknown name. */
uint32_t class_mask(const std::string &list)
{
    uint32_t m = 0;
    std::stringstream ss(list);
    for (std::string name; std::getline(ss, name, ',');) {
        int c = xbv::class_from_name(name);
        if (c < 0) {
            fprintf(stderr, "vision: unknown class '%s' in --classes\n", name.c_str());
            return 0;
        }
        m |= 1u << c;
    }
    return m;
}

/* The field and its boundary strip as a pixel polygon (ball search area). */
std::vector<cv::Point2d> field_polygon(const xb_camera_model_t &cam, const xb_field_params_t &f)
{
    std::vector<cv::Point2d> poly;
    double hx = f.length / 2 + f.boundary, hy = f.width / 2 + f.boundary;
    const double corners[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
    for (int side = 0; side < 4; side++)
        for (int k = 0; k < 8; k++) { /* points along each edge follow the lens distortion */
            const double *a = corners[side], *b = corners[(side + 1) % 4];
            double u, v;
            xb_camera_project(&cam, a[0] + (b[0] - a[0]) * k / 8, a[1] + (b[1] - a[1]) * k / 8, 0.0, &u, &v);
            poly.emplace_back(u, v);
        }
    return poly;
}

struct Vision {
    xb_proc_t proc;
    std::unique_ptr<xbv::Pipeline> pipe;
    Options opt;
    int64_t seg_seq = 0, det_seq = 0;
};

void on_frame(void *user, const char *, const void *m, int64_t)
{
    Vision *v = static_cast<Vision *>(user);
    const xb_frame_t *msg = static_cast<const xb_frame_t *>(m);
    if (v->opt.camera_id >= 0 && msg->camera_id != v->opt.camera_id) {
        xb_proc_answered(&v->proc, msg->utime); /* another camera's frame: nothing for us to do */
        return;
    }
    std::string err;
    if (!v->pipe->process_frame(*msg, err)) {
        xb_proc_bad_input(&v->proc, "%s", err.c_str());
        xb_proc_answered(&v->proc, msg->utime);
        return;
    }
    int64_t now = xb_proc_now(&v->proc);
    if (v->opt.segments) {
        xb_segments_t seg{};
        v->pipe->fill_segments(*msg, &seg);
        seg.utime = now;
        seg.seq = v->seg_seq++;
        xb_proc_publish(&v->proc, v->opt.seg_ch.c_str(), XB_MSG(segments_t), &seg);
    }
    xb_detections_t det{};
    v->pipe->fill_detections(*msg, &det);
    det.utime = now;
    det.seq = v->det_seq++;
    xb_proc_publish(&v->proc, v->opt.det_ch.c_str(), XB_MSG(detections_t), &det);
    xb_proc_answered(&v->proc, msg->utime);
}
} // namespace

int main(int argc, char **argv)
{
    Vision v;
    if (int bad = parse(argc, argv, v.opt))
        return bad;
    char err[256];
    xbv_lut_t lut;
    if (xbv_lut_load(&lut, v.opt.lut.c_str(), err, sizeof err)) {
        fprintf(stderr, "vision: %s\n", err);
        return 1;
    }
    xb_camera_model_t cam;
    if (xb_camera_read_yaml(v.opt.calibration.c_str(), &cam, err, sizeof err)) {
        fprintf(stderr, "vision: %s\n", err);
        return 1;
    }
    std::string cfg = v.opt.config.empty() ? std::string(xb_config_dir()) + "/field-ssl2008.cfg" : v.opt.config;
    xb_field_params_t field;
    xb_camera_params_t cp;
    if (xb_load_field_params(cfg.c_str(), &field, &cp, err, sizeof err)) {
        fprintf(stderr, "vision: %s\n", err);
        return 1;
    }
    xbv::PipelineOptions po;
    if (!v.opt.classes.empty() && !(po.class_mask = class_mask(v.opt.classes)))
        return 2;
    po.boundary = field_polygon(cam, field);
    v.pipe = std::make_unique<xbv::Pipeline>(cam, lut, po);
    if (xb_proc_init(&v.proc, "vision", v.opt.url.empty() ? nullptr : v.opt.url.c_str()))
        return 1;
    if (xb_proc_subscribe(&v.proc, v.opt.frame_ch.c_str(), XB_MSG(frame_t), on_frame, &v)) {
        xb_proc_destroy(&v.proc);
        return 1;
    }
    /* The newest frame wins: a slow moment drops old frames instead of queueing them. */
    xb_proc_queue_capacity(&v.proc, 2);
    std::string outs = v.opt.det_ch + (v.opt.segments ? "," + v.opt.seg_ch : "");
    xb_proc_lockstep_join(&v.proc, v.opt.frame_ch.c_str(), outs.c_str());
    int rc = xb_proc_run(&v.proc);
    xb_proc_destroy(&v.proc);
    return rc ? 1 : 0;
}
