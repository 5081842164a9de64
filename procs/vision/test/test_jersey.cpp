/* Jersey recognition on synthetic regions (100 px per metre, image v down =
 * field -y): every ID at every angle, orientation accuracy, near/far
 * confusion under marker noise, reconstruction from the previous frame when
 * markers are missing, and no robot without a jersey. */
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "../../sim/render/jersey_layout.h"
#include "../xbv_jersey.h"
#include "../../sim/render/test/check_main.hpp"

namespace {
const double kScale = 100.0; /* px per metre */

int to_field(void *, double u, double v, double, double *x, double *y)
{
    *x = u / kScale;
    *y = -v / kScale;
    return 0;
}

xbv_region_t region(int cls, double x, double y, int area)
{
    xbv_region_t g{};
    g.cls = (uint8_t)cls;
    g.area = area;
    g.cx = x * kScale;
    g.cy = -y * kScale;
    return g;
}

/* The five marker regions of a robot; bits in skip are left out; noise in metres. */
void add_robot(std::vector<xbv_region_t> &out, int team, int id, double x, double y, double phi, int skip = 0,
               double noise = 0, std::mt19937 *rng = nullptr)
{
    std::normal_distribution<double> n(0, noise > 0 ? noise : 1e-12);
    out.push_back(region(team ? XB_CLASS_BLUE : XB_CLASS_YELLOW, x, y, 20));
    for (int b = 0; b < 4; b++) {
        if (skip & (1 << b))
            continue;
        double lx = XB_BIT_MARKER_POS[b][0], ly = XB_BIT_MARKER_POS[b][1], c = cos(phi), s = sin(phi);
        double ex = rng ? n(*rng) : 0, ey = rng ? n(*rng) : 0;
        out.push_back(region((id >> b) & 1 ? XB_CLASS_GREEN : XB_CLASS_WHITE, x + c * lx - s * ly + ex,
                             y + s * lx + c * ly + ey, 12));
    }
}

xbv_jersey_params_t params()
{
    xbv_jersey_params_t p;
    xbv_jersey_params_default(&p, kScale, kScale);
    return p;
}

int find(xbv_jersey_state_t &st, const std::vector<xbv_region_t> &reg, std::vector<xbv_robot_t> &out)
{
    xbv_jersey_params_t p = params();
    out.resize(XBV_MAX_ROBOTS);
    int n = xbv_find_robots(&p, &st, reg.data(), reg.size(), to_field, nullptr, out.data(), XBV_MAX_ROBOTS);
    out.resize(n);
    return n;
}
} // namespace

START_TEST(every_id_every_angle)
{
    for (int id = 0; id < 16; id++)
        for (int k = 0; k < 24; k++) {
            double phi = -M_PI + k * (2 * M_PI / 24) + 0.01;
            std::vector<xbv_region_t> reg;
            add_robot(reg, id % 2, id, 0.3 * id - 2, 0.1 * k - 1, phi);
            xbv_jersey_state_t st{};
            std::vector<xbv_robot_t> r;
            ck_assert_int_eq(find(st, reg, r), 1);
            ck_assert_int_eq(r[0].id, id);
            ck_assert_int_eq(r[0].team, id % 2);
            ck_assert_int_eq(r[0].markers_seen, 0x1f);
            ck_assert(!r[0].reconstructed);
            ck_assert_double_eq_tol(std::remainder(r[0].phi - phi, 2 * M_PI), 0, 1e-9);
            ck_assert_double_eq_tol(r[0].x, 0.3 * id - 2, 1e-9);
        }
}
END_TEST

START_TEST(noisy_markers)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ua(-M_PI, M_PI);
    int right = 0, total = 2000;
    std::vector<double> err;
    for (int t = 0; t < total; t++) {
        int id = (int)(rng() % 16);
        double phi = ua(rng);
        std::vector<xbv_region_t> reg;
        add_robot(reg, 0, id, 0, 0, phi, 0, 0.002, &rng); /* 2 mm per marker, ~0.25 px at 768x576 */
        xbv_jersey_state_t st{};
        std::vector<xbv_robot_t> r;
        if (find(st, reg, r) == 1 && r[0].id == id) {
            right++;
            err.push_back(std::fabs(std::remainder(r[0].phi - phi, 2 * M_PI)) * 180 / M_PI);
        }
    }
    std::sort(err.begin(), err.end());
    double p95 = err[err.size() * 95 / 100];
    /* the diagonal sum (170 mm long) carries four markers' noise: sigma = 2 * 2 mm / 170 mm = 1.35 deg */
    printf("2 mm marker noise: %d of %d IDs right, orientation error median %.2f p95 %.2f max %.2f deg\n", right,
           total, err[err.size() / 2], p95, err.back());
    ck_assert_int_eq(right, total);
    ck_assert(p95 < 3.0);
}
END_TEST

START_TEST(reconstruction_from_previous_frame)
{
    xbv_jersey_state_t st{};
    std::vector<xbv_robot_t> r;
    std::vector<xbv_region_t> reg;
    add_robot(reg, 1, 13, 0.5, 0.5, 0.7);
    ck_assert_int_eq(find(st, reg, r), 1);
    /* bit 0 (green in 13) missing: three markers fix the angle, the bit comes from the last frame */
    reg.clear();
    add_robot(reg, 1, 13, 0.52, 0.5, 0.75, 1 << 0);
    ck_assert_int_eq(find(st, reg, r), 1);
    ck_assert_int_eq(r[0].id, 13);
    ck_assert(r[0].reconstructed);
    ck_assert_int_eq(r[0].markers_seen, 0x1e);
    ck_assert_double_eq_tol(r[0].phi, 0.75, 1e-6);
    /* only the team marker: ID and angle of the last frame */
    reg.clear();
    add_robot(reg, 1, 13, 0.54, 0.5, 0.8, 0xf);
    ck_assert_int_eq(find(st, reg, r), 1);
    ck_assert_int_eq(r[0].id, 13);
    ck_assert_double_eq_tol(r[0].phi, 0.75, 1e-6);
    ck_assert_double_eq_tol(r[0].x, 0.54, 1e-9);
    ck_assert_int_eq(r[0].markers_seen, 0x10);
    /* ten frames in a row on the team marker alone, then it is dropped */
    {
        xbv_jersey_state_t run = st;
        int alive = 0;
        for (int k = 0; k < 15; k++) {
            reg.clear();
            add_robot(reg, 1, 13, 0.54, 0.5, 0.8, 0xf);
            alive += find(run, reg, r);
        }
        ck_assert_int_eq(alive, 8); /* two reconstructed frames came before: streaks 3..10 */
    }
    /* the other team's robot at that place is not reconstructed from it */
    xbv_jersey_state_t st2 = st;
    reg.clear();
    add_robot(reg, 0, 2, 0.54, 0.5, 0.8, 0xf);
    ck_assert_int_eq(find(st2, reg, r), 0);
    /* too far from where it was: dropped, not guessed */
    reg.clear();
    add_robot(reg, 1, 13, 1.5, 0.5, 0.8, 0x3);
    ck_assert_int_eq(find(st, reg, r), 0);
    /* and without any previous frame a partial jersey is dropped */
    xbv_jersey_state_t fresh{};
    reg.clear();
    add_robot(reg, 1, 13, 0.5, 0.5, 0.7, 1 << 2);
    ck_assert_int_eq(find(fresh, reg, r), 0);
}
END_TEST

START_TEST(no_robot_without_jersey)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> ux(-3, 3), uy(-2, 2);
    std::vector<xbv_region_t> reg;
    for (int i = 0; i < 300; i++)
        reg.push_back(region(i % 2 ? XB_CLASS_WHITE : XB_CLASS_GREEN, ux(rng), uy(rng), 12));
    xbv_jersey_state_t st{};
    std::vector<xbv_robot_t> r;
    ck_assert_int_eq(find(st, reg, r), 0);
    /* a robot after a thousand line fragments in scan order is still found */
    for (int i = 0; i < 700; i++)
        reg.push_back(region(XB_CLASS_WHITE, ux(rng), 1.5 + 0.001 * i, 6));
    add_robot(reg, 1, 11, 0.5, -1.5, 1.0);
    ck_assert_int_eq(find(st, reg, r), 1);
    ck_assert_int_eq(r[0].id, 11);
    /* team-marker regions of the wrong size are no robots either */
    std::vector<xbv_region_t> big;
    add_robot(big, 0, 5, 0, 0, 0);
    big[0].area = 500;
    ck_assert_int_eq(find(st, big, r), 0);
    /* two robots 0.19 m apart keep their own markers */
    reg.clear();
    add_robot(reg, 0, 6, 0, 0, 0.3);
    add_robot(reg, 0, 9, 0.19, 0, 2.0);
    ck_assert_int_eq(find(st, reg, r), 2);
    ck_assert_int_eq(r[0].id, 6);
    ck_assert_int_eq(r[1].id, 9);
}
END_TEST

START_TEST(ball_choice)
{
    xbv_jersey_params_t p = params();
    std::vector<xbv_region_t> reg;
    add_robot(reg, 0, 1, 0, 0, 0);
    double ball_area = M_PI * pow(XB_BALL_RADIUS * kScale, 2);
    reg.push_back(region(XB_CLASS_ORANGE, 0.03, 0.0, (int)ball_area));          /* on the robot top */
    reg.push_back(region(XB_CLASS_ORANGE, 1.0, 1.0, (int)ball_area));           /* the ball */
    reg.push_back(region(XB_CLASS_ORANGE, -1.0, 1.0, (int)(ball_area * 20)));   /* too big */
    xbv_ball_t b;
    ck_assert_int_eq(xbv_find_ball(&p, reg.data(), reg.size(), nullptr, 0, to_field, nullptr, &b), 1);
    ck_assert_double_eq_tol(b.x, 1.0, 1e-9);
    ck_assert_double_eq_tol(b.z, XB_BALL_RADIUS, 1e-12);
    const double box[4][2] = {{-200, -200}, {0, -200}, {0, 200}, {-200, 200}}; /* pixels: field x < 0 only */
    ck_assert_int_eq(xbv_find_ball(&p, reg.data(), reg.size(), box, 4, to_field, nullptr, &b), 0);
}
END_TEST

int main(void)
{
    return xb_check_main("jersey", {every_id_every_angle, noisy_markers, reconstruction_from_previous_frame,
                                    no_robot_without_jersey, ball_choice});
}
