/* Wheel speed PI (§3.5.3) on a first-order motor model through the whole
 * firmware path (encoder counts, speed filter, PI, PWM): step response
 * within 2 % after the stated settling time, no windup after saturation,
 * and the position cascade (Abb. 3.24). */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rc_test_rig.h"

static const uint8_t ADDR = 0x02;
/* Stated settling time into the 2 % band (measured 0.066 s from rest, 0.032 s after saturation). */
static const float SETTLE_S = 0.10f;

static xb_msg_t wheels(uint8_t code, float a, float b, float c)
{
    xb_msg_t m = rig_msg(code);
    m.u.wheels[0] = a;
    m.u.wheels[1] = b;
    m.u.wheels[2] = c;
    return m;
}

/* Drive `target` for `seconds`; returns the last time any wheel was outside
 * the 2 % band (relative to the start), and the extremes of wheel 0. */
static float band_exit(rc_rig_t *r, const float target[3], float seconds, float *wmax, float *wmin)
{
    xb_msg_t m = wheels(XB_CMD_WHEEL_SPEED, target[0], target[1], target[2]);
    float last_out = 0.0f, t = 0.0f;
    *wmax = *wmin = r->w[0];
    int n = (int)lroundf(seconds / 0.02f);
    for (int k = 0; k < n; k++) {
        xb_msg_t c = m;
        rig_send(r, &c, ADDR);
        for (int j = 0; j < 25; j += 2) { /* 20 ms in 1.6 ms cycles, 12 or 13 */
            rig_cycle(r);
            t += r->rc.prm.dt;
            for (int i = 0; i < 3; i++)
                if (fabsf(r->w[i] - target[i]) > 0.02f * fabsf(target[i]))
                    last_out = t;
            *wmax = fmaxf(*wmax, r->w[0]);
            *wmin = fminf(*wmin, r->w[0]);
            if (t >= 0.02f * (float)(k + 1))
                break;
        }
    }
    return last_out;
}

START_TEST(step_settles_within_2_percent)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_WHEELS);
    const float target[3] = {40.0f, -25.0f, 60.0f};
    float hi, lo;
    float settle = band_exit(&r, target, 0.6f, &hi, &lo);
    printf("step: settled into 2 %% after %.3f s, peak %.2f of 40 rad/s\n", (double)settle, (double)hi);
    ck_assert_float_le(settle, SETTLE_S);
    ck_assert_float_lt(hi, 40.0f * 1.05f);
    for (int i = 0; i < 3; i++)
        ck_assert_float_eq_tol(r.rc.wheel[i].speed, target[i], 0.02f * fabsf(target[i]));
}
END_TEST

START_TEST(no_windup_after_saturation)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_WHEELS);
    /* 300 rad/s is beyond the free-running speed (~120 rad/s at 14.8 V):
     * the output sits at the battery limit for a whole second. */
    const float too_fast[3] = {300.0f, -300.0f, 300.0f}, target[3] = {40.0f, -40.0f, 40.0f};
    float hi, lo;
    band_exit(&r, too_fast, 1.0f, &hi, &lo);
    ck_assert_float_gt(hi, 100.0f); /* really at full speed */
    ck_assert_float_eq_tol(fabsf(r.host.pwm[0]), 1.0f, 1e-6f);
    ck_assert_float_le(fabsf(r.rc.wheel[0].pi.integ), r.host.battery);
    float settle = band_exit(&r, target, 0.6f, &hi, &lo);
    printf("after saturation: settled into 2 %% after %.3f s, lowest %.2f of 40 rad/s\n", (double)settle,
           (double)lo);
    ck_assert_float_le(settle, SETTLE_S);
    ck_assert_float_gt(lo, 40.0f * 0.95f); /* no undershoot from a charged integrator */
}
END_TEST

START_TEST(position_cascade_reaches_angle)
{
    static rc_rig_t r;
    rig_init(&r, ADDR, RIG_WHEELS);
    xb_msg_t m = wheels(XB_CMD_WHEEL_POSITION, 6.0f, -3.0f, 1.0f);
    rig_send(&r, &m, ADDR);
    rig_run(&r, 0.1f);
    xb_msg_t poll = rig_msg(XB_CMD_STATUS_REQUEST);
    float max_speed = 0.0f;
    for (int k = 0; k < 50; k++) { /* 1 s, link kept alive by polls */
        xb_msg_t c = poll;
        rig_send(&r, &c, ADDR);
        rig_run(&r, 0.02f);
        max_speed = fmaxf(max_speed, fabsf(r.w[0]));
    }
    ck_assert_float_eq_tol(r.rc.wheel[0].angle, 6.0f, 0.01f);
    ck_assert_float_eq_tol(r.rc.wheel[1].angle, -3.0f, 0.01f);
    ck_assert_float_eq_tol(r.rc.wheel[2].angle, 1.0f, 0.01f);
    /* The outer loop limits the wheel speed to max_speed / r. */
    ck_assert_float_le(max_speed, r.rc.prm.max_speed / r.rc.prm.wheel_r * 1.05f);
}
END_TEST

START_TEST(pi_clamps_and_recovers)
{
    rc_pi_t pi = {.kp = 1.0f, .ki = 10.0f, .limit = 5.0f, .integ = 0.0f};
    for (int i = 0; i < 1000; i++)
        ck_assert_float_eq(rc_pi_step(&pi, 100.0f, 0.0f, 0.01f), 5.0f);
    ck_assert_float_le(pi.integ, 5.0f);
    /* A reversed error leaves saturation at once. */
    ck_assert_float_lt(rc_pi_step(&pi, -2.0f, 0.0f, 0.01f), 5.0f);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("rc_wheel");
    TCase *tc = tcase_create("pi");
    tcase_add_test(tc, step_settles_within_2_percent);
    tcase_add_test(tc, no_windup_after_saturation);
    tcase_add_test(tc, position_cascade_reaches_angle);
    tcase_add_test(tc, pi_clamps_and_recovers);
    suite_add_tcase(s, tc);
    return rig_run_suite(s);
}
