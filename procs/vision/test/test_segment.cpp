/* Segmentation property test: on random class images the line-coincidence
 * segmentation gives, per class, exactly the components of
 * cv::connectedComponentsWithStats (4-connectivity): same count, areas,
 * bounding boxes and centroids.  Also the LUT classification path against a
 * per-pixel lookup, and the capacity limits. */
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

#include "../xbv_classify.h"
#include "../xbv_segment.h"
#include "../../sim/render/test/check_main.hpp"

namespace {
typedef std::tuple<int, int, int, int, int, long, long> Comp; /* area, x0, y0, x1, y1, cx*1e6, cy*1e6 */

std::vector<Comp> opencv_components(const cv::Mat &cls, int c)
{
    cv::Mat labels, stats, cents;
    int n = cv::connectedComponentsWithStats(cls == c, labels, stats, cents, 4, CV_32S);
    std::vector<Comp> out;
    for (int i = 1; i < n; i++) {
        const int *s = stats.ptr<int>(i);
        out.emplace_back(s[cv::CC_STAT_AREA], s[cv::CC_STAT_LEFT], s[cv::CC_STAT_TOP],
                         s[cv::CC_STAT_LEFT] + s[cv::CC_STAT_WIDTH] - 1, s[cv::CC_STAT_TOP] + s[cv::CC_STAT_HEIGHT] - 1,
                         std::lround(cents.at<double>(i, 0) * 1e6), std::lround(cents.at<double>(i, 1) * 1e6));
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<Comp> our_components(const xbv_seg_t &s, int c)
{
    std::vector<Comp> out;
    for (size_t i = 0; i < s.num_regions; i++) {
        const xbv_region_t &g = s.regions[i];
        if (g.cls == c)
            out.emplace_back(g.area, g.x0, g.y0, g.x1, g.y1, std::lround(g.cx * 1e6), std::lround(g.cy * 1e6));
    }
    std::sort(out.begin(), out.end());
    return out;
}

/* Blobs: a coarse random grid scaled up, with a share of pixels flipped at random. */
cv::Mat random_classes(std::mt19937 &rng, int w, int h, int nclasses, int cell, double flip)
{
    std::uniform_int_distribution<int> uc(0, nclasses - 1);
    std::uniform_real_distribution<double> u01(0, 1);
    cv::Mat coarse((h + cell - 1) / cell, (w + cell - 1) / cell, CV_8U), img;
    for (int i = 0; i < (int)coarse.total(); i++)
        coarse.data[i] = (uint8_t)uc(rng);
    cv::resize(coarse, img, cv::Size(coarse.cols * cell, coarse.rows * cell), 0, 0, cv::INTER_NEAREST);
    img = img(cv::Rect(0, 0, w, h)).clone();
    for (int i = 0; i < (int)img.total(); i++)
        if (u01(rng) < flip)
            img.data[i] = (uint8_t)uc(rng);
    return img;
}
} // namespace

START_TEST(same_as_opencv)
{
    std::mt19937 rng(99);
    xbv_seg_t s;
    ck_assert_int_eq(xbv_seg_init(&s, 400, 300, 400 * 300, 400 * 300), 0);
    const int sizes[][2] = {{1, 1}, {1, 37}, {37, 1}, {8, 8}, {9, 7}, {64, 48}, {131, 97}, {400, 300}};
    long total = 0;
    for (int trial = 0; trial < 96; trial++) {
        const int *sz = sizes[trial % 8];
        int ncls = 2 + trial % 6, cell = 1 + (trial / 8) % 9;
        double flip = (trial % 3) * 0.05;
        cv::Mat img = random_classes(rng, sz[0], sz[1], ncls, cell, flip);
        /* a stride wider than the row */
        cv::Mat wide(img.rows, img.cols + 5, CV_8U, cv::Scalar(0));
        img.copyTo(wide(cv::Rect(0, 0, img.cols, img.rows)));
        ck_assert_int_eq(xbv_seg_runs_classes(&s, wide.data, img.cols, img.rows, wide.step, 0x7f), 0);
        xbv_seg_regions(&s, 1);
        ck_assert_int_eq(s.overflow, 0);
        for (int c = 0; c < ncls; c++) {
            std::vector<Comp> a = opencv_components(img, c), b = our_components(s, c);
            ck_assert_msg(a == b, "trial %d (%dx%d, %d classes) class %d: opencv %zu components, ours %zu", trial,
                          img.cols, img.rows, ncls, c, a.size(), b.size());
            total += (long)a.size();
        }
    }
    printf("96 random class images: %ld components, all identical to connectedComponentsWithStats\n", total);
    xbv_seg_free(&s);
}
END_TEST

START_TEST(class_mask_and_min_area)
{
    std::mt19937 rng(5);
    cv::Mat img = random_classes(rng, 120, 80, 4, 4, 0.02);
    xbv_seg_t s;
    ck_assert_int_eq(xbv_seg_init(&s, 120, 80, 20000, 20000), 0);
    xbv_seg_runs_classes(&s, img.data, img.cols, img.rows, img.step, 1u << 2);
    xbv_seg_regions(&s, 5);
    std::vector<Comp> a = opencv_components(img, 2), b = our_components(s, 2);
    a.erase(std::remove_if(a.begin(), a.end(), [](const Comp &c) { return std::get<0>(c) < 5; }), a.end());
    ck_assert(a == b);
    for (size_t i = 0; i < s.num_regions; i++)
        ck_assert_int_eq(s.regions[i].cls, 2);
    xbv_seg_free(&s);
}
END_TEST

/* Per-pixel lookup of every pixel (RGB or BGR order), the reference classes. */
cv::Mat lookup_classes(const xbv_lut_t &lut, const cv::Mat &rgb, int order)
{
    cv::Mat cls(rgb.size(), CV_8U);
    for (int y = 0; y < rgb.rows; y++)
        for (int x = 0; x < rgb.cols; x++) {
            cv::Vec3b p = rgb.at<cv::Vec3b>(y, x);
            cls.at<uint8_t>(y, x) =
                lut.table[order ? xbv_lut_index(&lut, p[2], p[1], p[0]) : xbv_lut_index(&lut, p[0], p[1], p[2])];
        }
    return cls;
}

/* Segmenting the RGB image must give the components of segmenting its reference classes. */
void assert_same_segments(const xbv_lut_t &lut, const cv::Mat &rgb, const cv::Mat &cls, int order)
{
    xbv_seg_t a, b;
    xbv_seg_init(&a, rgb.cols, rgb.rows, 20000, 20000);
    xbv_seg_init(&b, rgb.cols, rgb.rows, 20000, 20000);
    ck_assert(xbv_segment_rgb(&a, &lut, rgb.data, rgb.cols, rgb.rows, rgb.step, (xbv_order_t)order, 0x7f, 1) >= 0);
    xbv_seg_runs_classes(&b, cls.data, cls.cols, cls.rows, cls.step, 0x7f);
    xbv_seg_regions(&b, 1);
    ck_assert_int_eq(a.num_regions, b.num_regions);
    for (int c = 0; c < 7; c++)
        ck_assert(our_components(a, c) == our_components(b, c));
    xbv_seg_free(&a);
    xbv_seg_free(&b);
}

START_TEST(rgb_path_matches_lookup)
{
    xbv_lut_t lut;
    for (int bits = 4; bits <= 7; bits++) {
        ck_assert_int_eq(xbv_lut_init(&lut, bits), 0);
        std::mt19937 rng(bits);
        for (size_t i = 0; i < lut.size; i++)
            lut.table[i] = (uint8_t)(rng() % 9 < 7 ? rng() % 7 : XBV_LUT_NONE);
        cv::Mat rgb(50, 77, CV_8UC3);
        cv::randu(rgb, 0, 256);
        for (int order = 0; order < 2; order++)
            assert_same_segments(lut, rgb, lookup_classes(lut, rgb, order), order);
        xbv_lut_free(&lut);
    }
}
END_TEST

/* The carpet shortcut: pixels in the LUT's NONE box, blocks of 32 skipped
 * by the classifier and the run scanner; classes and segments must be those
 * of the per-pixel lookup, in both channel orders, with carpet-like images
 * (mostly inside the box, with stripes, specks and short runs outside). */
START_TEST(none_box_matches_lookup)
{
    xbv_lut_t lut;
    ck_assert_int_eq(xbv_lut_init(&lut, 5), 0);
    std::mt19937 rng(7);
    for (size_t i = 0; i < lut.size; i++)
        lut.table[i] = (uint8_t)(rng() % 9 < 7 ? rng() % 7 : XBV_LUT_NONE);
    for (int r = 4; r <= 9; r++) /* a NONE region around (56, 104, 60) */
        for (int g = 10; g <= 15; g++)
            for (int b = 5; b <= 9; b++)
                lut.table[(r << 10) | (g << 5) | b] = XBV_LUT_NONE;
    const double seed[3] = {56, 104, 60};
    ck_assert_int_eq(xbv_lut_set_none_box(&lut, seed), 1);
    ck_assert(lut.box_lo[0] <= 32 && lut.box_hi[0] >= 79 && lut.box_lo[1] <= 80 && lut.box_hi[1] >= 127);
    for (int w : {34, 77, 130, 200}) {
        int h = 40;
        cv::Mat rgb(h, w, CV_8UC3), got(h, w, CV_8U);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                bool out = (x / 7 + y) % 11 == 0 || rng() % 50 == 0; /* stripes and specks outside */
                rgb.at<cv::Vec3b>(y, x) = out ? cv::Vec3b(rng() % 256, rng() % 256, rng() % 256)
                                              : cv::Vec3b(40 + rng() % 40, 85 + rng() % 40, 45 + rng() % 30);
            }
        for (int order = 0; order < 2; order++) {
            cv::Mat cls = lookup_classes(lut, rgb, order);
            ck_assert_int_eq(xbv_classify_image(&lut, rgb.data, w, h, rgb.step, (xbv_order_t)order, got.data, got.step),
                             0);
            ck_assert_int_eq(cv::countNonZero(got != cls), 0);
            assert_same_segments(lut, rgb, cls, order);
        }
    }
    const double not_none[3] = {250, 250, 250};
    lut.table[xbv_lut_index(&lut, 250, 250, 250)] = 1;
    ck_assert_int_eq(xbv_lut_set_none_box(&lut, not_none), 0); /* a seed that is not NONE: no box */
    ck_assert_int_eq(lut.box_valid, 0);
    xbv_lut_free(&lut);
}
END_TEST

START_TEST(capacity_and_bad_arguments)
{
    cv::Mat img(10, 10, CV_8U);
    for (int i = 0; i < 100; i++)
        img.data[i] = (uint8_t)((i + i / 10) % 2); /* checkerboard: 100 runs, 100 regions */
    xbv_seg_t s;
    ck_assert_int_eq(xbv_seg_init(&s, 10, 10, 30, 10), 0);
    ck_assert_int_eq(xbv_seg_runs_classes(&s, img.data, 10, 10, 10, 3), 0);
    ck_assert_int_eq(s.overflow, 1);
    ck_assert_int_le(s.num_runs, 30);
    xbv_seg_regions(&s, 1);
    ck_assert_int_le(s.num_regions, 10);
    ck_assert_int_eq(xbv_seg_runs_classes(&s, img.data, 11, 10, 11, 3), -1); /* wider than created for */
    ck_assert_int_eq(xbv_seg_runs_classes(&s, img.data, 10, 10, 9, 3), -1);  /* stride too small */
    ck_assert_int_eq(xbv_seg_runs_classes(&s, NULL, 10, 10, 10, 3), -1);
    ck_assert_int_eq(xbv_segment_rgb(&s, NULL, img.data, 3, 3, 9, XBV_RGB, 3, 1), -1);
    xbv_seg_free(&s);
    ck_assert_int_eq(xbv_seg_init(&s, 0, 10, 1, 1), -1);
}
END_TEST

int main(void)
{
    return xb_check_main("segment", {same_as_opencv, class_mask_and_min_area, rgb_path_matches_lookup,
                                     none_box_matches_lookup, capacity_and_bad_arguments});
}
