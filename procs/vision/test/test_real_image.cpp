/* A real camera frame (../shared/data/ssl-field-2008.jpg, README beside it):
 * colours taught on the committed labels (procs/vision/data/), then the
 * yellow, blue and orange segments contain the five team markers and the
 * ball at the reference points (within 2 px), and the ball detector, given
 * the field boundary in pixels, picks the ball and not the orange-red object
 * outside the field at (44, 459). */
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>
#include <sys/stat.h>

#include "../../sim/render/jersey_layout.h"
#include "../teach.hpp"
#include "../xbv_jersey.h"
#include "../../sim/render/test/check_main.hpp"

namespace {
/* The shared data directory: $XB_DATA_DIR, else ../shared/data beside the checkout (or its worktree parent). */
std::string data_dir()
{
    const char *env = getenv("XB_DATA_DIR");
    if (env)
        return env;
    std::string src = XB_SOURCE_CONFIG_DIR; /* <repo>/config */
    std::string repo = src.substr(0, src.rfind('/'));
    for (const char *rel : {"/../shared/data", "/../../shared/data"}) {
        struct stat st;
        std::string d = repo + rel;
        if (stat((d + "/ssl-field-2008.jpg").c_str(), &st) == 0)
            return d;
    }
    return repo + "/../shared/data";
}

struct Ref {
    int cls;
    double x, y;
};
const Ref kRefs[] = {{XB_CLASS_YELLOW, 342.6, 58.2}, {XB_CLASS_YELLOW, 258.0, 81.9}, {XB_CLASS_YELLOW, 557.7, 199.9},
                     {XB_CLASS_BLUE, 434.3, 558.2},   {XB_CLASS_BLUE, 477.3, 563.7},  {XB_CLASS_ORANGE, 487.5, 455.8}};
} // namespace

namespace {
struct Taught {
    cv::Mat rgb;
    xbv_seg_t seg;
};

/* Teaches on the committed labels with the given model and segments the frame. */
void teach_and_segment(const xbv::ModelParams &mp, Taught &t)
{
    std::string dir = data_dir(), err;
    std::vector<xbv::LabelledImage> labels;
    std::string lpath = std::string(XB_SOURCE_CONFIG_DIR) + "/../procs/vision/data/ssl-field-2008.labels";
    ck_assert_msg(xbv::parse_labels(lpath, labels, err), "%s", err.c_str());
    ck_assert_int_eq(labels.size(), 1);
    cv::Mat bgr = cv::imread(dir + "/ssl-field-2008.jpg");
    ck_assert_msg(!bgr.empty(), "cannot read %s/ssl-field-2008.jpg (set XB_DATA_DIR)", dir.c_str());
    cv::cvtColor(bgr, t.rgb, cv::COLOR_BGR2RGB);
    xbv::Teacher teacher;
    teacher.add(t.rgb, labels[0].regions);
    xbv_lut_t lut;
    xbv_lut_init(&lut, 5);
    teacher.model(mp).build_lut(&lut);
    xbv_seg_init(&t.seg, t.rgb.cols, t.rgb.rows, 200000, 50000);
    ck_assert_int_gt(xbv_segment_rgb(&t.seg, &lut, t.rgb.data, t.rgb.cols, t.rgb.rows, t.rgb.step, XBV_RGB, 0x7e, 3), 0);
    xbv_lut_free(&lut);
}

const xbv_region_t *nearest(const xbv_seg_t &s, int cls, double x, double y, double *dist)
{
    const xbv_region_t *best = nullptr;
    *dist = 1e9;
    for (size_t i = 0; i < s.num_regions; i++) {
        const xbv_region_t &g = s.regions[i];
        double d = std::hypot(g.cx - x, g.cy - y);
        if (g.cls == cls && d < *dist) {
            *dist = d;
            best = &g;
        }
    }
    return best;
}

/* Ball parameters for this image: robots are about 30 px across (0.18 m -> ~167 px/m). */
xbv_jersey_params_t real_params()
{
    xbv_jersey_params_t jp;
    xbv_jersey_params_default(&jp, 167, 167);
    jp.ball_area_min = 10;
    jp.ball_area_max = 200;
    return jp;
}

/* The outer field lines, measured in the image (the carpet beyond them is not the field). */
const double kBoundary[4][2] = {{62, 40}, {690, 40}, {702, 520}, {72, 530}};
/* The thesis's RGB Mahalanobis (eq. 4.1) at a rejection threshold. */
xbv::ModelParams rgb(double threshold)
{
    xbv::ModelParams mp = xbv::default_params(xbv::Space::RGB);
    mp.threshold = threshold;
    return mp;
}

void markers_and_ball(const xbv::ModelParams &mp)
{
    Taught t;
    teach_and_segment(mp, t);
    for (const Ref &r : kRefs) {
        double d;
        const xbv_region_t *g = nearest(t.seg, r.cls, r.x, r.y, &d);
        ck_assert_msg(g, "no %s segment", xbv::kClassNames[r.cls]);
        printf("%-6s reference (%.1f, %.1f): segment (%.1f, %.1f), %d px, %.2f px off\n", xbv::kClassNames[r.cls], r.x,
               r.y, g->cx, g->cy, g->area, d);
        ck_assert_msg(d <= 2.0, "%s segment %.2f px from (%.1f, %.1f)", xbv::kClassNames[r.cls], d, r.x, r.y);
    }
    xbv_jersey_params_t jp = real_params();
    xbv_ball_t ball;
    ck_assert_int_eq(xbv_find_ball(&jp, t.seg.regions, t.seg.num_regions, kBoundary, 4, nullptr, nullptr, &ball), 1);
    printf("ball: (%.1f, %.1f) %d px\n", ball.px, ball.py, ball.area);
    ck_assert(std::hypot(ball.px - 487.5, ball.py - 455.8) <= 2.0);
    xbv_seg_free(&t.seg);
}
} // namespace

START_TEST(markers_and_ball_at_reference_points) { markers_and_ball(rgb(6.0)); }
END_TEST

/* The same with the default chroma model. */
START_TEST(markers_and_ball_chroma)
{
    markers_and_ball(xbv::default_params(xbv::Space::CHROMA));
}
END_TEST

/* Loosely taught (threshold 10) the object at (44, 459) and reddish jersey
 * patches become orange candidates; the boundary and the robot exclusion
 * still leave the ball. */
START_TEST(ball_not_the_object_outside)
{
    Taught t;
    teach_and_segment(rgb(10.0), t);
    double d;
    const xbv_region_t *obj = nearest(t.seg, XB_CLASS_ORANGE, 44, 459, &d);
    ck_assert_msg(obj && d < 6 && obj->area >= 10, "the object outside the field is no orange candidate here");
    printf("orange candidate outside the field: (%.1f, %.1f) %d px\n", obj->cx, obj->cy, obj->area);
    xbv_jersey_params_t jp = real_params();
    xbv_ball_t ball;
    ck_assert_int_eq(xbv_find_ball(&jp, t.seg.regions, t.seg.num_regions, kBoundary, 4, nullptr, nullptr, &ball), 1);
    printf("ball with the field boundary: (%.1f, %.1f) %d px\n", ball.px, ball.py, ball.area);
    ck_assert(std::hypot(ball.px - 487.5, ball.py - 455.8) <= 2.0);
    /* Left of the field only the object remains: without the boundary it would be taken. */
    const double left[4][2] = {{0, 400}, {60, 400}, {60, 520}, {0, 520}};
    ck_assert_int_eq(xbv_find_ball(&jp, t.seg.regions, t.seg.num_regions, left, 4, nullptr, nullptr, &ball), 1);
    ck_assert(std::hypot(ball.px - 44, ball.py - 459) < 20);
    xbv_seg_free(&t.seg);
}
END_TEST

int main(void)
{
    return xb_check_main("real_image",
                         {markers_and_ball_at_reference_points, markers_and_ball_chroma, ball_not_the_object_outside});
}
