/* The colour model (colour_model.hpp) and the teaching input (teach.hpp):
 * the LUT is the per-colour classification in both spaces; the floor
 * raises a narrow class's spread and leaves a wide one alone; brightness
 * changes move a colour along one axis of the chroma space only; the YAML
 * file round-trips and a bad one is refused with a reason naming it;
 * clicked points (several per line) become discs and a click's mixed edge
 * pixels are trimmed away. */
#include <opencv2/imgproc.hpp>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "../../sim/render/jersey_layout.h"
#include "../teach.hpp"
/* check.h last: it defines a macro named fail. */
#include "../../sim/render/test/check_main.hpp"

namespace {
/* Classes of well-known colours with a few grey levels of noise. */
xbv::ColourModel sample_model(xbv::Space sp)
{
    const double colours[7][3] = {{50, 105, 55},  {235, 235, 235}, {60, 200, 70}, {250, 120, 20},
                                  {240, 220, 40}, {30, 70, 220},   {25, 25, 25}};
    xbv::ColourModel m(xbv::default_params(sp));
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0, 3);
    for (int c = 0; c < 7; c++)
        for (int k = 0; k < 50; k++)
            m.add_rgb(c, colours[c][0] + noise(rng), colours[c][1] + noise(rng), colours[c][2] + noise(rng));
    m.update();
    return m;
}

std::string temp_path(const char *name) { return "/tmp/xbv-cm-" + std::to_string(getpid()) + "-" + name; }
} // namespace

START_TEST(lut_is_the_classification)
{
    for (xbv::Space sp : {xbv::Space::RGB, xbv::Space::CHROMA}) {
        xbv::ColourModel m = sample_model(sp);
        xbv_lut_t lut;
        ck_assert_int_eq(xbv_lut_init(&lut, 5), 0);
        m.build_lut(&lut);
        long classified = 0;
        for (size_t i = 0; i < lut.size; i++) {
            double rgb[3];
            xbv_lut_cell_rgb(&lut, i, rgb);
            int c = m.classify(rgb[0], rgb[1], rgb[2]);
            ck_assert_int_eq(lut.table[i], c < 0 ? XBV_LUT_NONE : c);
            classified += c >= 0;
        }
        ck_assert(classified > 100 && classified < (long)lut.size);
        ck_assert_int_eq(m.classify(240, 220, 40), XB_CLASS_YELLOW);
        ck_assert_int_eq(m.classify(128, 0, 255), -1); /* far from everything */
        xbv_lut_free(&lut);
    }
}
END_TEST

START_TEST(floor_and_brightness)
{
    xbv::ColourModel m = sample_model(xbv::Space::CHROMA);
    /* yellow under 0.7x light: far in RGB units of its spread, one brightness axis away in chroma */
    double d_dim = m.distance(XB_CLASS_YELLOW, 168, 154, 28), d_tint = m.distance(XB_CLASS_YELLOW, 240, 200, 60);
    cv::Vec3d a = xbv::to_space(xbv::Space::CHROMA, 240, 220, 40), b = xbv::to_space(xbv::Space::CHROMA, 168, 154, 28);
    ck_assert(std::fabs(b[0] - a[0]) > 0.25 && std::fabs(b[1] - a[1]) < 0.03 && std::fabs(b[2] - a[2]) < 0.08);
    printf("chroma: yellow at 0.7x light %.2f, yellow with a blue tint %.2f (threshold %.1f)\n", d_dim, d_tint,
           m.params().threshold);
    ck_assert(d_dim < m.params().threshold);
    xbv::ColourModel rgb = sample_model(xbv::Space::RGB);
    ck_assert(rgb.distance(XB_CLASS_YELLOW, 168, 154, 28) > rgb.params().threshold);
    /* the floor: a class of identical pixels still has the floor's spread; a wide class keeps its own */
    xbv::ModelParams p = xbv::default_params(xbv::Space::RGB);
    p.floor = 8;
    xbv::ColourModel f(p);
    for (int k = 0; k < 20; k++) {
        f.add_rgb(XB_CLASS_GREEN, 60, 200, 70);
        f.add_rgb(XB_CLASS_WHITE, 140 + 5 * k, 140 + 5 * k, 140 + 5 * k);
    }
    f.update();
    ck_assert(std::fabs(f.distance(XB_CLASS_GREEN, 68, 200, 70) - 1.0) < 1e-6); /* one floor away */
    const double s8 = 8 / std::sqrt(2.0); /* 8 grey levels across the grey diagonal */
    double along = f.distance(XB_CLASS_WHITE, 140, 140, 140), across = f.distance(XB_CLASS_WHITE, 187.5 + s8, 187.5 - s8, 187.5);
    ck_assert(along < 2.5 && std::fabs(across - 1.0) < 1e-6);
}
END_TEST

START_TEST(statistics_file)
{
    xbv::ColourModel m = sample_model(xbv::Space::CHROMA), back;
    std::string path = temp_path("ok.yaml"), err;
    ck_assert_msg(m.save(path, err), "%s", err.c_str());
    ck_assert_msg(back.load(path, err), "%s", err.c_str());
    xbv_lut_t a, b;
    xbv_lut_init(&a, 5);
    xbv_lut_init(&b, 5);
    m.build_lut(&a);
    back.build_lut(&b);
    ck_assert_int_eq(memcmp(a.table, b.table, a.size), 0);
    xbv_lut_free(&a);
    xbv_lut_free(&b);
    ck_assert(!back.load("/nonexistent/stats.yaml", err) && err.find("/nonexistent/stats.yaml") != std::string::npos);
    /* edits of the good file that must be refused, each with the file's name in the reason */
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::pair<std::string, std::string> edits[] = {
        {"space: chroma", "space: hsv"},   {"name: yellow", "name: purple"}, {"threshold: 3.5", "threshold: -1."},
        {"weight: 50.", "weight: -5."},    {"weight: 50.", "weight: .nan"},  {"classes:", "klassen:"},
    };
    for (const auto &e : edits) {
        size_t at = text.find(e.first);
        ck_assert_msg(at != std::string::npos, "no '%s' in the file", e.first.c_str());
        std::string bad = text;
        bad.replace(at, e.first.size(), e.second);
        std::string bpath = temp_path("bad.yaml");
        std::ofstream(bpath) << bad;
        err.clear();
        ck_assert_msg(!back.load(bpath, err), "accepted %s", e.second.c_str());
        ck_assert_msg(err.find(bpath) != std::string::npos && err.find('\n') == std::string::npos, "%s", err.c_str());
        printf("%-14s -> %s\n", e.second.c_str(), err.c_str());
        unlink(bpath.c_str());
    }
    std::string garbage = temp_path("garbage.yaml");
    std::ofstream(garbage) << "not statistics at all {{{";
    ck_assert(!back.load(garbage, err) && err.find('\n') == std::string::npos);
    unlink(garbage.c_str());
    unlink(path.c_str());
}
END_TEST

START_TEST(clicks_and_trimming)
{
    std::string lpath = temp_path("clicks.labels"), err;
    std::ofstream(lpath) << "image frame.png\nyellow point 10 10 30 12\ngreen circle 20 20 3\n";
    std::vector<xbv::LabelledImage> li;
    ck_assert_msg(xbv::parse_labels(lpath, li, err), "%s", err.c_str());
    ck_assert_int_eq(li.size(), 1);
    ck_assert_int_eq(li[0].regions.size(), 3); /* two clicks, one disc */
    for (const char *bad : {"yellow point 10\n", "yellow point 1e300 5\n", "yellow point 5 x\n"}) {
        std::ofstream(lpath) << "image frame.png\n" << bad;
        li.clear();
        ck_assert_msg(!xbv::parse_labels(lpath, li, err), "accepted %s", bad);
        ck_assert(err.find(lpath + ":2:") == 0);
    }
    unlink(lpath.c_str());
    /* a click on a small yellow marker on black takes its edge too, pixels mixed with the black at
     * any ratio: the darker mixes do not widen the class */
    cv::Mat img(40, 40, CV_8UC3, cv::Scalar(25, 25, 25));
    std::mt19937 rng(5);
    for (int y = 16; y <= 24; y++)
        for (int x = 16; x <= 24; x++) {
            double d = std::hypot(x - 20, y - 20), a = d <= 2.5 ? 1.0 : d <= 3.5 ? std::uniform_real_distribution<>(0, 1)(rng) : 0;
            img.at<cv::Vec3b>(y, x) = cv::Vec3b((uint8_t)(25 + a * 215), (uint8_t)(25 + a * 195), (uint8_t)(25 + a * 15));
        }
    xbv::Teacher t;
    std::vector<xbv::Region> r(1);
    r[0].cls = XB_CLASS_YELLOW;
    cv::ellipse2Poly(cv::Point(20, 20), cv::Size(3, 3), 0, 0, 360, 10, r[0].poly);
    t.add(img, r);
    xbv::ColourModel m = t.model(xbv::default_params(xbv::Space::CHROMA));
    xbv::ColourModel untrimmed(xbv::default_params(xbv::Space::CHROMA));
    for (const cv::Vec3b &p : t.samples(XB_CLASS_YELLOW))
        untrimmed.add_rgb(XB_CLASS_YELLOW, p[0], p[1], p[2]);
    untrimmed.update();
    const double half[3] = {25 + 0.5 * 215, 25 + 0.5 * 195, 25 + 0.5 * 15}; /* a half-and-half edge pixel */
    printf("click of %zu pixels, %.0f kept; a half-black edge pixel is %.1f from the class (%.1f untrimmed)\n",
           t.samples(XB_CLASS_YELLOW).size(), m.cls(XB_CLASS_YELLOW).n,
           m.distance(XB_CLASS_YELLOW, half[0], half[1], half[2]),
           untrimmed.distance(XB_CLASS_YELLOW, half[0], half[1], half[2]));
    ck_assert(m.cls(XB_CLASS_YELLOW).n < t.samples(XB_CLASS_YELLOW).size());
    ck_assert_int_eq(m.classify(240, 220, 40), XB_CLASS_YELLOW);
    ck_assert_int_eq(m.classify(25, 25, 25), -1);
    ck_assert(m.distance(XB_CLASS_YELLOW, half[0], half[1], half[2]) >
              untrimmed.distance(XB_CLASS_YELLOW, half[0], half[1], half[2]));
}
END_TEST

int main(void)
{
    return xb_check_main("colour_model", {lut_is_the_classification, floor_and_brightness, statistics_file,
                                          clicks_and_trimming});
}
