/* Lissajous generator (Tab. 3.3): the set-points of the circle and of a 2:1
 * figure against x(t) = A sin(a t + delta), y(t) = B sin(b t) (Abb. 3.27) at
 * every 20 ms tick, the end after the requested periods, tick windows,
 * the pirouette; and the robot following a circle through robocon_step. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rc_lissajous.h"
#include "rc_test_rig.h"

static xb_lissajous_params_t figure(float A, float B, float delta, uint16_t dx, uint16_t dy, uint16_t periods)
{
    xb_lissajous_params_t p;
    memset(&p, 0, sizeof p);
    p.amp_x = A;
    p.amp_y = B;
    p.phase = delta;
    p.dur_x = dx;
    p.dur_y = dy;
    p.periods = periods;
    return p;
}

/* Runs the generator to its end; checks every tick; returns the tick count. */
static int check_against_formula(const xb_lissajous_params_t *p, double *worst)
{
    rc_liss_t g;
    ck_assert(rc_liss_start(&g, p));
    const double T = 0.02, a = 2.0 * M_PI / (p->dur_x * T), b = 2.0 * M_PI / (p->dur_y * T);
    double x0 = p->amp_x * sin((double)p->phase), y0 = 0.0;
    int k = 0;
    *worst = 0.0;
    while (rc_liss_tick(&g)) {
        k++;
        double t = k * T;
        double ex = p->amp_x * sin(a * t + (double)p->phase) - x0, ey = p->amp_y * sin(b * t) - y0;
        double e = fmax(fabs((double)g.x - ex), fabs((double)g.y - ey));
        *worst = fmax(*worst, e);
        ck_assert_msg(e < 1e-4, "tick %d: (%g, %g) vs (%g, %g)", k, (double)g.x, (double)g.y, ex, ey);
        ck_assert_int_le(k, 100000);
    }
    ck_assert(!g.running);
    return k;
}

START_TEST(circle_matches_formula)
{
    xb_lissajous_params_t p = figure(0.3f, 0.3f, (float)(M_PI / 2), 50, 50, 2);
    double worst;
    int n = check_against_formula(&p, &worst);
    printf("circle: %d ticks, worst deviation %.2e m\n", n, worst);
    ck_assert_int_eq(n, 2 * 50); /* two periods of 1 s, then stop */
    /* It is a circle: every set-point at radius A from the centre (-A, 0)
     * seen from the start point (A, 0) on it. */
    rc_liss_t g;
    rc_liss_start(&g, &p);
    while (rc_liss_tick(&g))
        ck_assert_float_eq_tol(hypotf(g.x + 0.3f, g.y), 0.3f, 1e-4f);
}
END_TEST

START_TEST(two_to_one_matches_formula)
{
    /* a : b = 2 : 1 -> X duration half the Y duration; Y is the slower one. */
    xb_lissajous_params_t p = figure(0.2f, 0.4f, 0.0f, 40, 80, 3);
    double worst;
    int n = check_against_formula(&p, &worst);
    printf("2:1 figure: %d ticks, worst deviation %.2e m\n", n, worst);
    ck_assert_int_eq(n, 3 * 80);
    /* Durations the other way round: X is slower and counts the periods. */
    p = figure(0.4f, 0.2f, 0.5f, 80, 40, 1);
    ck_assert_int_eq(check_against_formula(&p, &worst), 80);
}
END_TEST

START_TEST(windows_and_pirouette)
{
    /* Half of the Y oscillation per period: YTakt 0..24 of 50. */
    xb_lissajous_params_t p = figure(0.0f, 0.5f, 0.0f, 50, 50, 1);
    p.y_max = 24;
    p.x_max = 24;
    p.rotation = 3.0f;
    rc_liss_t g;
    ck_assert(rc_liss_start(&g, &p));
    int n = 0;
    float ymax = 0.0f;
    while (rc_liss_tick(&g)) {
        n++;
        ymax = fmaxf(ymax, g.y);
    }
    ck_assert_int_eq(n, 25);
    ck_assert_float_eq_tol(ymax, 0.5f, 1e-3f); /* reaches the crest at tick 12-13 */
    ck_assert_float_eq_tol(g.phi, 3.0f * 25 * 0.02f, 1e-4f);
    /* Inconsistent windows are refused. */
    p.x_min = 30;
    p.x_max = 10;
    ck_assert(!rc_liss_start(&g, &p));
}
END_TEST

START_TEST(robot_drives_circle)
{
    static rc_rig_t r;
    rig_init(&r, 0x01, RIG_BODY);
    xb_msg_t m = rig_msg(XB_CMD_LISSAJOUS);
    m.u.liss = figure(0.25f, 0.25f, (float)(M_PI / 2), 200, 100 * 2, 1); /* 4 s per lap, 0.39 m/s */
    rig_send(&r, &m, 0x01);
    rig_cycle(&r);
    ck_assert_int_eq(r.rc.level, XB_LEVEL_LISSAJOUS);
    xb_msg_t poll = rig_msg(XB_CMD_STATUS_REQUEST);
    float worst = 0.0f;
    for (int k = 0; k < 225; k++) { /* 4.5 s */
        rig_drive(&r, &poll, 0x01, 0.02f);
        /* Radius about the circle centre (-0.25, 0) of the start frame. */
        float rad = hypotf(r.rc.odom.pose.x + 0.25f, r.rc.odom.pose.y);
        if (k > 20 && k < 190) /* after the start transient (the figure starts at full speed) */
            worst = fmaxf(worst, fabsf(rad - 0.25f));
    }
    printf("robot on the circle: worst radial error %.1f mm\n", (double)(worst * 1000.0f));
    ck_assert_float_lt(worst, 0.005f);
    ck_assert_float_lt(hypotf(r.rc.odom.pose.x, r.rc.odom.pose.y), 0.005f); /* back at the start */
}
END_TEST

START_TEST(robot_drives_pirouette)
{
    /* The circle of robot_drives_circle while turning at 1.5 rad/s: the path
     * stays in the start frame, the heading follows rotation * t. */
    static rc_rig_t r;
    rig_init(&r, 0x01, RIG_BODY);
    xb_msg_t m = rig_msg(XB_CMD_LISSAJOUS);
    m.u.liss = figure(0.25f, 0.25f, (float)(M_PI / 2), 200, 200, 1);
    m.u.liss.rotation = 1.5f;
    rig_send(&r, &m, 0x01);
    xb_msg_t poll = rig_msg(XB_CMD_STATUS_REQUEST);
    float worst = 0.0f, worst_phi = 0.0f;
    for (int k = 0; k < 200; k++) {
        rig_drive(&r, &poll, 0x01, 0.02f);
        float rad = hypotf(r.rc.odom.pose.x + 0.25f, r.rc.odom.pose.y);
        if (k > 20 && k < 190) {
            worst = fmaxf(worst, fabsf(rad - 0.25f));
            worst_phi = fmaxf(worst_phi, fabsf(r.rc.odom.pose.phi - 1.5f * 0.02f * (float)(k + 1)));
        }
    }
    printf("pirouette: worst radial error %.1f mm, heading lag up to %.1f deg\n", (double)(worst * 1000.0f),
           (double)(worst_phi * 57.3f));
    ck_assert_float_lt(worst, 0.005f);
    ck_assert_float_lt(worst_phi, 0.06f); /* one 20 ms tick of rotation is 0.03 rad */
}
END_TEST

int main(void)
{
    Suite *s = suite_create("rc_lissajous");
    TCase *tc = tcase_create("generator");
    tcase_add_test(tc, circle_matches_formula);
    tcase_add_test(tc, two_to_one_matches_formula);
    tcase_add_test(tc, windows_and_pirouette);
    tcase_add_test(tc, robot_drives_circle);
    tcase_add_test(tc, robot_drives_pirouette);
    suite_add_tcase(s, tc);
    return rig_run_suite(s);
}
