/* teach-colors (§4.6.2): learns the colour classes from labelled regions of
 * images (clicked marker centres are enough), optionally refines them on
 * the frames of an LCM log (refine.hpp), and writes the look-up table and
 * the class statistics.  Images are files or frames of an LCM log (label
 * format in teach.hpp).  Prints per-class sample counts and the confusion
 * on the training pixels. */
#include <getopt.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "refine_log.hpp"
#include "teach.hpp"
#include "xb_opt.h"
#include "xbv_classify.h"

namespace {
struct Options {
    std::string extract_log, extract_out;
    long extract_index = -1;
    std::vector<std::string> labels;
    std::string lut, stats, image_dir, classified, classified_taught, refine_log, calibration;
    int bits = 5;
    xbv::ModelParams model = xbv::default_params(xbv::Space::CHROMA);
    bool threshold_set = false, floor_set = false;
    xbv::RefineLogOptions refine;
};

void usage(FILE *f)
{
    fprintf(f,
            "usage: teach-colors --labels FILE [--labels FILE ...] --lut OUT.lut [options]\n"
            "       teach-colors --extract LOG N OUT.png|OUT.jpg [--frame-channel CH]\n"
            "  --extract LOG N OUT    write frame N (from 0) of an LCM log as an image, to find the pixels to label\n"
            "  --labels FILE          label file (format in procs/vision/teach.hpp); repeatable\n"
            "  --lut FILE             look-up table to write\n"
            "  --stats FILE           class statistics to write (YAML; vision --refine continues from it)\n"
            "  --method M             chroma (default: log brightness and log-chromaticities, brightness with\n"
            "                         a spread of its own) or rgb (the thesis's RGB Mahalanobis, eq. 4.1)\n"
            "  --threshold D          Mahalanobis distance beyond which a colour is 'none' (default chroma 3.5, rgb 6)\n"
            "  --floor F              floor on each class's spread: chroma log units (default 0.06),\n"
            "                         rgb grey levels (default 2)\n"
            "  --brightness-floor B   chroma: floor of the brightness spread, log units (default 0.2)\n"
            "  --bits N               bits per channel of the LUT index, %d..%d (default 5)\n"
            "  --image-dir DIR        where relative image paths of label files are (default: beside the label file)\n"
            "  --refine LOG           then refine on the FRAMEs of this LCM log (needs --calibration)\n"
            "  --calibration FILE     camera calibration of the log's frames (OpenCV YAML)\n"
            "  --refine-passes N      passes over the log (default 3)\n"
            "  --refine-step K        every K-th frame (default 1)\n"
            "  --frame-channel CH     channel of the log's frames (default FRAME)\n"
            "  --camera-id N          only frames of this camera (default all)\n"
            "  --classified FILE      the first labelled image classified through the written LUT (PNG)\n"
            "  --classified-taught FILE  the same through the LUT before refinement\n"
            "  --help\n",
            XBV_LUT_MIN_BITS, XBV_LUT_MAX_BITS);
}

bool number(const char *s, double *out)
{
    char *end;
    *out = strtod(s, &end);
    return *s && !*end && std::isfinite(*out);
}

int parse(int argc, char **argv, Options &o)
{
    enum { METHOD = 256, FLOOR, BFLOOR, REFINE, CALIB, PASSES, STEP, CHANNEL, CAMERA, TAUGHT, EXTRACT };
    static const struct option longopts[] = {
        {"labels", required_argument, 0, 'l'},     {"lut", required_argument, 0, 'o'},
        {"stats", required_argument, 0, 's'},      {"bits", required_argument, 0, 'b'},
        {"threshold", required_argument, 0, 't'},  {"image-dir", required_argument, 0, 'd'},
        {"classified", required_argument, 0, 'c'}, {"classified-taught", required_argument, 0, TAUGHT},
        {"method", required_argument, 0, METHOD},  {"floor", required_argument, 0, FLOOR},
        {"brightness-floor", required_argument, 0, BFLOOR}, {"refine", required_argument, 0, REFINE},
        {"calibration", required_argument, 0, CALIB}, {"refine-passes", required_argument, 0, PASSES},
        {"refine-step", required_argument, 0, STEP}, {"frame-channel", required_argument, 0, CHANNEL},
        {"camera-id", required_argument, 0, CAMERA}, {"extract", required_argument, 0, EXTRACT},
        {"help", no_argument, 0, 'h'},
        {0, 0, 0, 0}};
    double threshold = 0, floor = 0, bfloor = o.model.brightness_floor, v;
    xbv::Space space = xbv::Space::CHROMA;
    for (int c; (c = getopt_long(argc, argv, "", longopts, nullptr)) != -1;) {
        bool ok = true;
        switch (c) {
        case 'l': o.labels.push_back(optarg); break;
        case 'o': o.lut = optarg; break;
        case 's': o.stats = optarg; break;
        case 'b':
            if (xb_opt_int("teach-colors", "--bits", optarg, XBV_LUT_MIN_BITS, XBV_LUT_MAX_BITS, &o.bits))
                return 1;
            break;
        case 't':
            if (xb_opt_double("teach-colors", "--threshold", optarg, 1e-6, 1e6, &threshold))
                return 1;
            o.threshold_set = true;
            break;
        case 'd': o.image_dir = optarg; break;
        case 'c': o.classified = optarg; break;
        case TAUGHT: o.classified_taught = optarg; break;
        case METHOD: ok = xbv::space_from_name(optarg, &space); break;
        case FLOOR: ok = number(optarg, &floor) && floor >= 0, o.floor_set = true; break;
        case BFLOOR: ok = number(optarg, &bfloor) && bfloor >= 0; break;
        case REFINE: o.refine_log = optarg; break;
        case CALIB: o.calibration = optarg; break;
        case PASSES: ok = number(optarg, &v) && v >= 1 && v <= 100 && (o.refine.passes = (int)v) == v; break;
        case STEP: ok = number(optarg, &v) && v >= 1 && v <= 1e6 && (o.refine.step = (int)v) == v; break;
        case CHANNEL: o.refine.channel = optarg; break;
        case CAMERA: ok = number(optarg, &v) && v >= 0 && v < 32768 && (o.refine.camera_id = (int)v) == v; break;
        case EXTRACT:
            o.extract_log = optarg;
            ok = optind + 1 < argc && number(argv[optind], &v) && v >= 0 && v == (long)v;
            if (ok) {
                o.extract_index = (long)v;
                o.extract_out = argv[optind + 1];
                optind += 2;
            }
            break;
        case 'h': usage(stdout); exit(0);
        default: usage(stderr); return 2;
        }
        if (!ok) {
            const struct option *op = longopts;
            while (op->val != c)
                op++;
            fprintf(stderr, "teach-colors: bad value '%s' for --%s\n", optarg, op->name);
            return 1;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "teach-colors: unexpected argument '%s'\n", argv[optind]);
        return 1;
    }
    o.model = xbv::default_params(space);
    if (o.threshold_set)
        o.model.threshold = threshold;
    if (o.floor_set)
        o.model.floor = floor;
    if (space == xbv::Space::CHROMA)
        o.model.brightness_floor = bfloor;
    o.refine.bits = o.bits;
    if (!o.extract_log.empty())
        return 0;
    if (o.labels.empty() || o.lut.empty()) {
        fprintf(stderr, "teach-colors: need --labels FILE and --lut FILE\n");
        usage(stderr);
        return 2;
    }
    if (!o.refine_log.empty() && o.calibration.empty()) {
        fprintf(stderr, "teach-colors: --refine needs --calibration\n");
        return 1;
    }
    return 0;
}

bool write_classified(const std::string &path, const cv::Mat &rgb, const xbv_lut_t &lut)
{
    cv::Mat cls(rgb.size(), CV_8U), out;
    xbv_classify_image(&lut, rgb.data, rgb.cols, rgb.rows, rgb.step, XBV_RGB, cls.data, cls.step);
    out.create(rgb.size(), CV_8UC3);
    xbv_class_colours(cls.data, rgb.cols, rgb.rows, cls.step, out.data, out.step, 1);
    if (!cv::imwrite(path, out)) {
        fprintf(stderr, "teach-colors: cannot write '%s'\n", path.c_str());
        return false;
    }
    return true;
}

void print_confusion(const xbv::Teacher &teacher, const xbv::ColourModel &model, const xbv_lut_t &lut)
{
    auto conf = xbv::confusion(teacher, &lut);
    printf("%-8s %8s   confusion on the training pixels (rows: labelled, columns: LUT class)\n", "class", "samples");
    printf("%-8s %8s  ", "", "");
    for (int c = 0; c < 7; c++)
        printf(" %7.7s", xbv::kClassNames[c]);
    printf(" %7s\n", "none");
    for (int c = 0; c < 7; c++) {
        printf("%-8s %8zu  ", xbv::kClassNames[c], teacher.samples(c).size());
        for (int k = 0; k < 8; k++)
            printf(" %7ld", conf[c][k]);
        printf("\n");
        if (model.cls(c).n == 0)
            fprintf(stderr, "teach-colors: warning: no samples of class %s\n", xbv::kClassNames[c]);
    }
}

/* --extract: frame N of the log as an image file. */
int extract(const Options &o)
{
    xbv::LabelledImage li;
    li.log_path = o.extract_log;
    li.frame_index = o.extract_index;
    li.channel = o.refine.channel;
    cv::Mat rgb, bgr;
    std::string err;
    if (!xbv::load_labelled_image(li, "", rgb, err)) {
        fprintf(stderr, "teach-colors: %s\n", err.c_str());
        return 1;
    }
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    if (!cv::imwrite(o.extract_out, bgr)) {
        fprintf(stderr, "teach-colors: cannot write '%s'\n", o.extract_out.c_str());
        return 1;
    }
    printf("%s: frame %ld of %s, %dx%d\n", o.extract_out.c_str(), o.extract_index, o.extract_log.c_str(), rgb.cols,
           rgb.rows);
    return 0;
}

/* The labelled images into the teacher; the first one into first. */
bool gather(const Options &o, xbv::Teacher &teacher, cv::Mat &first)
{
    for (const std::string &lf : o.labels) {
        std::vector<xbv::LabelledImage> imgs;
        std::string err;
        if (!xbv::parse_labels(lf, imgs, err)) {
            fprintf(stderr, "teach-colors: %s\n", err.c_str());
            return false;
        }
        for (const xbv::LabelledImage &li : imgs) {
            cv::Mat rgb;
            if (!xbv::load_labelled_image(li, o.image_dir, rgb, err)) {
                fprintf(stderr, "teach-colors: %s (from %s)\n", err.c_str(), lf.c_str());
                return false;
            }
            teacher.add(rgb, li.regions);
            if (first.empty())
                first = rgb;
        }
    }
    return true;
}

bool refine(const Options &o, xbv::ColourModel &model)
{
    char cerr[256];
    xb_camera_model_t cam;
    if (xb_camera_read_yaml(o.calibration.c_str(), &cam, cerr, sizeof cerr)) {
        fprintf(stderr, "teach-colors: %s\n", cerr);
        return false;
    }
    std::string err;
    auto report = [](const xbv::RefinePass &p) {
        printf("refine pass %d: %ld frames, %.2f robots per frame (%.2f with all five markers), %ld confident "
               "robot-frames sampled%s\n",
               p.pass, p.frames, (double)p.robots / p.frames, (double)p.complete / p.frames, p.confident,
               p.bad_frames ? ", some frames skipped (not decodable or of another size)" : "");
    };
    if (!xbv::refine_from_log(o.refine_log, cam, o.refine, xbv::RefineParams{}, model, report, err)) {
        fprintf(stderr, "teach-colors: %s\n", err.c_str());
        return false;
    }
    return true;
}
} // namespace

int main(int argc, char **argv)
{
    Options o;
    if (int bad = parse(argc, argv, o))
        return bad;
    if (!o.extract_log.empty())
        return extract(o);
    xbv::Teacher teacher;
    cv::Mat first;
    if (!gather(o, teacher, first))
        return 1;
    xbv::ColourModel model = teacher.model(o.model);
    xbv_lut_t lut;
    if (xbv_lut_init(&lut, o.bits)) {
        fprintf(stderr, "teach-colors: cannot allocate a %d-bit LUT\n", o.bits);
        return 1;
    }
    model.build_lut(&lut);
    if (!o.classified_taught.empty() && !first.empty() && !write_classified(o.classified_taught, first, lut))
        return 1;
    if (!o.refine_log.empty()) {
        if (!refine(o, model))
            return 1;
        model.build_lut(&lut);
    }
    char cerr[256];
    std::string err;
    if (xbv_lut_save(&lut, o.lut.c_str(), cerr, sizeof cerr)) {
        fprintf(stderr, "teach-colors: %s\n", cerr);
        return 1;
    }
    if (!o.stats.empty() && !model.save(o.stats, err)) {
        fprintf(stderr, "teach-colors: %s\n", err.c_str());
        return 1;
    }
    print_confusion(teacher, model, lut);
    if (!o.classified.empty() && !first.empty() && !write_classified(o.classified, first, lut))
        return 1;
    xbv_lut_free(&lut);
    return 0;
}
