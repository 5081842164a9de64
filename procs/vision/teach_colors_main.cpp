/* teach-colors (§4.6.2): learns the colour classes from labelled regions of
 * images and writes the class statistics and the look-up table.
 *   teach-colors --labels FILE [--labels FILE ...] --lut OUT.lut [--stats OUT.yaml]
 *                [--bits 5] [--threshold 6] [--image-dir DIR] [--classified OUT.png]
 * Images are files or frames of an LCM log (label format in teach.hpp).
 * Prints per-class sample counts and the confusion on the training pixels. */
#include <getopt.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "teach.hpp"
#include "xb_opt.h"

namespace {
struct Options {
    std::vector<std::string> labels;
    std::string lut, stats, image_dir, classified;
    int bits = 5;
    double threshold = 6.0;
};

void usage(FILE *f)
{
    fprintf(f, "usage: teach-colors --labels FILE [--labels FILE ...] --lut OUT.lut [options]\n"
               "  --labels FILE      label file (format in procs/vision/teach.hpp); repeatable\n"
               "  --lut FILE         look-up table to write\n"
               "  --stats FILE       class means and inverse covariances to write (YAML)\n"
               "  --bits N           bits per channel of the LUT index, %d..%d (default 5)\n"
               "  --threshold D      Mahalanobis distance beyond which a colour is 'none' (default 6)\n"
               "  --image-dir DIR    where relative image paths of label files are (default: beside the label file)\n"
               "  --classified FILE  write the first image classified through the LUT (PNG, class colours)\n"
               "  --help\n",
            XBV_LUT_MIN_BITS, XBV_LUT_MAX_BITS);
}

int parse(int argc, char **argv, Options &o)
{
    static const struct option longopts[] = {{"labels", required_argument, 0, 'l'}, {"lut", required_argument, 0, 'o'},
                                             {"stats", required_argument, 0, 's'},  {"bits", required_argument, 0, 'b'},
                                             {"threshold", required_argument, 0, 't'},
                                             {"image-dir", required_argument, 0, 'd'},
                                             {"classified", required_argument, 0, 'c'},
                                             {"help", no_argument, 0, 'h'},         {0, 0, 0, 0}};
    for (int c; (c = getopt_long(argc, argv, "", longopts, nullptr)) != -1;) {
        switch (c) {
        case 'l': o.labels.push_back(optarg); break;
        case 'o': o.lut = optarg; break;
        case 's': o.stats = optarg; break;
        case 'b':
            if (xb_opt_int("teach-colors", "--bits", optarg, XBV_LUT_MIN_BITS, XBV_LUT_MAX_BITS, &o.bits))
                return 1;
            break;
        case 't':
            if (xb_opt_double("teach-colors", "--threshold", optarg, 1e-6, 1e6, &o.threshold))
                return 1;
            break;
        case 'd': o.image_dir = optarg; break;
        case 'c': o.classified = optarg; break;
        case 'h': usage(stdout); exit(0);
        default: usage(stderr); return 2;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "teach-colors: unexpected argument '%s'\n", argv[optind]);
        return 1;
    }
    if (o.labels.empty() || o.lut.empty()) {
        fprintf(stderr, "teach-colors: need --labels FILE and --lut FILE\n");
        usage(stderr);
        return 2;
    }
    return 0;
}

void write_classified(const std::string &path, const cv::Mat &rgb, const xbv_lut_t &lut)
{
    static const uint8_t pal[8][3] = {{0, 90, 0},     {255, 255, 255}, {0, 255, 0},  {255, 128, 0},
                                      {255, 255, 0}, {0, 0, 255},     {60, 60, 60}, {255, 0, 255}};
    cv::Mat out(rgb.size(), CV_8UC3);
    for (int y = 0; y < rgb.rows; y++)
        for (int x = 0; x < rgb.cols; x++) {
            cv::Vec3b p = rgb.at<cv::Vec3b>(y, x);
            uint8_t k = lut.table[xbv_lut_index(&lut, p[0], p[1], p[2])];
            const uint8_t *c = pal[k == XBV_LUT_NONE ? 7 : k];
            out.at<cv::Vec3b>(y, x) = cv::Vec3b(c[2], c[1], c[0]);
        }
    cv::imwrite(path, out);
}
} // namespace

int main(int argc, char **argv)
{
    Options o;
    if (int bad = parse(argc, argv, o))
        return bad;
    xbv::Teacher teacher;
    cv::Mat first;
    for (const std::string &lf : o.labels) {
        std::vector<xbv::LabelledImage> imgs;
        std::string err;
        if (!xbv::parse_labels(lf, imgs, err)) {
            fprintf(stderr, "teach-colors: %s\n", err.c_str());
            return 1;
        }
        for (const xbv::LabelledImage &li : imgs) {
            cv::Mat rgb;
            if (!xbv::load_labelled_image(li, o.image_dir, rgb, err)) {
                fprintf(stderr, "teach-colors: %s (from %s)\n", err.c_str(), lf.c_str());
                return 1;
            }
            teacher.add(rgb, li.regions);
            if (first.empty())
                first = rgb;
        }
    }
    auto stats = teacher.stats();
    xbv_lut_t lut;
    if (xbv_lut_init(&lut, o.bits)) {
        fprintf(stderr, "teach-colors: cannot allocate a %d-bit LUT\n", o.bits);
        return 1;
    }
    xbv::build_lut(stats, o.threshold, &lut);
    char cerr[256];
    std::string err;
    if (xbv_lut_save(&lut, o.lut.c_str(), cerr, sizeof cerr)) {
        fprintf(stderr, "teach-colors: %s\n", cerr);
        return 1;
    }
    if (!o.stats.empty() && !xbv::save_stats(o.stats, stats, o.threshold, err)) {
        fprintf(stderr, "teach-colors: %s\n", err.c_str());
        return 1;
    }
    auto conf = xbv::confusion(teacher, &lut);
    printf("%-8s %8s   confusion on the training pixels (rows: labelled, columns: LUT class)\n", "class", "samples");
    printf("%-8s %8s  ", "", "");
    for (int c = 0; c < 7; c++)
        printf(" %7.7s", xbv::kClassNames[c]);
    printf(" %7s\n", "none");
    for (int c = 0; c < 7; c++) {
        printf("%-8s %8ld  ", xbv::kClassNames[c], stats[c].count);
        for (int k = 0; k < 8; k++)
            printf(" %7ld", conf[c][k]);
        printf("\n");
        if (stats[c].count == 0)
            fprintf(stderr, "teach-colors: warning: no samples of class %s\n", xbv::kClassNames[c]);
    }
    if (!o.classified.empty() && !first.empty())
        write_classified(o.classified, first, lut);
    xbv_lut_free(&lut);
    return 0;
}
