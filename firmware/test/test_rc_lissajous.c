/* Lissajous generator (Tab. 3.3): the set-points of the circle and of a 2:1
 * figure against x(t) = A sin(a t + delta), y(t) = B sin(b t) (Abb. 3.27) at
 * every 20 ms tick, the end after the requested periods, tick windows,
 * the pirouette; the speed profile and its bound from the robot's reach; and
 * the robot following a circle through robocon_step. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rc_lissajous.h"
#include "rc_pathspeed.h"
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

/* The speed profile: sigma ramps up by at most `ramp` per tick, never
 * exceeds sigma_max, comes down to the end exactly, and every set-point is
 * the figure at the generator's (fractional) clock. */
START_TEST(profile_keeps_the_path)
{
    xb_lissajous_params_t p = figure(0.5f, 0.5f, (float)(M_PI / 2), 157, 157, 3);
    rc_liss_t g;
    ck_assert(rc_liss_start(&g, &p));
    rc_liss_profile(&g, 0.6f, 0.02f);
    float prev = 0.0f, peak = 0.0f;
    int n = 0;
    while (rc_liss_tick(&g)) {
        n++;
        ck_assert_float_le(g.sigma, 0.6f + 1e-6f);
        ck_assert_float_le(fabsf(g.sigma - prev), 0.02f + 1e-5f);
        prev = g.sigma;
        peak = fmaxf(peak, g.sigma);
        /* On the circle about (-A, 0) of the start frame, whatever the clock. */
        ck_assert_float_eq_tol(hypotf(g.x + 0.5f, g.y), 0.5f, 1e-4f);
        float pos[2], vel[2], acc[2];
        rc_liss_eval(&g, (float)g.clock + g.clock_frac, pos, vel, acc);
        ck_assert_float_eq_tol(pos[0], g.x, 1e-6f);
        ck_assert_float_eq_tol(pos[1], g.y, 1e-6f);
        ck_assert_int_le(n, 10000);
    }
    ck_assert_uint_eq(g.clock, 3u * 157u);   /* all three periods */
    ck_assert_float_le(g.sigma, 0.02f + 1e-6f); /* slowed down to the end */
    ck_assert_float_eq_tol(peak, 0.6f, 1e-6f);
    ck_assert_float_lt(hypotf(g.x, g.y), 1e-4f); /* back at the start point */
    /* 3 x 157 ticks of clock at 0.6 plus a ramp up and down of 30 ticks each. */
    printf("profile: %d ticks for %u ticks of figure clock\n", n, 3u * 157u);
    ck_assert_int_gt(n, (int)(3 * 157 / 0.6f));
    ck_assert_int_lt(n, (int)(3 * 157 / 0.6f) + 40);
}
END_TEST

/* The speed bound from the robot's reach: a circle of 1 m at 2 m/s needs
 * 8 m/s^2, beyond adhesion; at 0.4 m/s 0.32 m/s^2, within it. */
START_TEST(speed_bound_from_adhesion)
{
    rc_params_t prm;
    rc_params_default(&prm);
    rc_liss_t g;
    xb_lissajous_params_t fast = figure(0.5f, 0.5f, (float)(M_PI / 2), 79, 79, 1); /* 1.58 s per turn */
    ck_assert(rc_liss_start(&g, &fast));
    float sigma, ramp;
    rc_liss_speed(&g, &prm, &sigma, &ramp);
    float need = 0.5f * powf(2.0f * (float)M_PI / (79 * 0.02f), 2.0f), reach = prm.max_accel;
    for (int d = 0; d < 360; d += 5)
        reach = fminf(reach, rc_accel_reach(&prm, cosf(d * (float)M_PI / 180), sinf(d * (float)M_PI / 180)));
    printf("circle 1 m at %.2f m/s: needs %.2f m/s^2, weakest direction reaches %.2f: clock x %.3f, ramp %.4f/tick\n",
           (double)(M_PI / (79 * 0.02)), (double)need, (double)reach, (double)sigma, (double)ramp);
    ck_assert_float_lt(sigma, 1.0f);
    ck_assert_float_eq_tol(sigma * sigma * need, RC_PATH_SHARE * reach, 0.03f * reach); /* sampled directions */
    ck_assert_float_gt(ramp, 0.0f);
    xb_lissajous_params_t slow = figure(0.5f, 0.5f, (float)(M_PI / 2), 393, 393, 1); /* 0.4 m/s */
    ck_assert(rc_liss_start(&g, &slow));
    rc_liss_speed(&g, &prm, &sigma, &ramp);
    ck_assert_float_eq(sigma, 1.0f);
    /* Frontal reach (wheels 1 and 2) exceeds the lateral one (wheel 3 alone). */
    ck_assert_float_gt(rc_accel_reach(&prm, 1.0f, 0.0f), rc_accel_reach(&prm, 0.0f, 1.0f));
}
END_TEST

/* Runs a figure through robocon_step on the no-slip rig until it is done;
 * the worst radial error about (-A, 0) and the worst heading error against
 * the target the generator set. */
static void drive_figure(rc_rig_t *r, const xb_lissajous_params_t *p, float A, float *worst, float *worst_phi)
{
    xb_msg_t m = rig_msg(XB_CMD_LISSAJOUS);
    m.u.liss = *p;
    rig_send(r, &m, 0x01);
    rig_cycle(r);
    ck_assert_int_eq(r->rc.level, XB_LEVEL_LISSAJOUS);
    xb_msg_t poll = rig_msg(XB_CMD_STATUS_REQUEST);
    *worst = *worst_phi = 0.0f;
    for (int k = 0; k < 1000 && (r->rc.liss.running || k < 10); k++) {
        rig_drive(r, &poll, 0x01, 0.02f);
        *worst = fmaxf(*worst, fabsf(hypotf(r->rc.odom.pose.x + A, r->rc.odom.pose.y) - A));
        *worst_phi = fmaxf(*worst_phi, fabsf(r->rc.odom.pose.phi - r->rc.position.target.phi));
    }
    ck_assert(!r->rc.liss.running);
    rig_drive(r, &poll, 0x01, 0.5f); /* settle on the last set-point */
}

START_TEST(robot_drives_circle)
{
    static rc_rig_t r;
    rig_init(&r, 0x01, RIG_BODY);
    float worst, worst_phi;
    xb_lissajous_params_t p = figure(0.25f, 0.25f, (float)(M_PI / 2), 200, 200, 1); /* 4 s per lap, 0.39 m/s */
    drive_figure(&r, &p, 0.25f, &worst, &worst_phi);
    printf("robot on the circle: worst radial error %.1f mm (start to end, ramps included)\n",
           (double)(worst * 1000.0f));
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
    xb_lissajous_params_t p = figure(0.25f, 0.25f, (float)(M_PI / 2), 200, 200, 1);
    p.rotation = 1.5f;
    float worst, worst_phi;
    drive_figure(&r, &p, 0.25f, &worst, &worst_phi);
    printf("pirouette: worst radial error %.1f mm, heading within %.2f deg of the target\n",
           (double)(worst * 1000.0f), (double)(worst_phi * 57.3f));
    ck_assert_float_lt(worst, 0.005f);
    ck_assert_float_lt(worst_phi, 0.02f);
    ck_assert_float_eq_tol(r.rc.odom.pose.phi, 1.5f * 4.0f, 0.02f); /* turned by rotation x figure time */
}
END_TEST

int main(void)
{
    Suite *s = suite_create("rc_lissajous");
    TCase *tc = tcase_create("generator");
    tcase_add_test(tc, circle_matches_formula);
    tcase_add_test(tc, two_to_one_matches_formula);
    tcase_add_test(tc, windows_and_pirouette);
    tcase_add_test(tc, profile_keeps_the_path);
    tcase_add_test(tc, speed_bound_from_adhesion);
    tcase_add_test(tc, robot_drives_circle);
    tcase_add_test(tc, robot_drives_pirouette);
    suite_add_tcase(s, tc);
    return rig_run_suite(s);
}
