/* control: command parsing, scripts, the pose-sequence controller against a
 * kinematic robot with vision latency, and step sequencing. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "control_cmd.h"
#include "control_run.h"
#include "pose_seq.h"
#include "script.h"
#include "teleop.h"
#include "xb_check.h"

static int parse(const char *line, xb_robot_command_t *c, xb_track_element_t *t, char *err)
{
    char buf[256], *words[16];
    int n = 0;
    snprintf(buf, sizeof buf, "%s", line);
    for (char *w = strtok(buf, " "); w && n < 16; w = strtok(NULL, " "))
        words[n++] = w;
    return control_parse_command(n, words, c, t, err, 200);
}

START_TEST(parses_every_level)
{
    xb_robot_command_t c;
    xb_track_element_t t;
    char err[200];
    ck_assert_int_eq(parse("velocity 1.5 -0.2 3", &c, &t, err), 0);
    ck_assert_int_eq(c.level, XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    ck_assert_double_eq(c.vx, 1.5);
    ck_assert_double_eq(c.vy, -0.2);
    ck_assert_double_eq(c.omega, 3);
    ck_assert_int_eq(parse("voltage 12 -12 0", &c, &t, err), 0);
    ck_assert_int_eq(c.level, XB_ROBOT_COMMAND_T_LEVEL_VOLTAGE);
    ck_assert_double_eq(c.wheel[1], -12);
    ck_assert_int_eq(parse("wheel-position 1 2 3", &c, &t, err), 0);
    ck_assert_int_eq(c.level, XB_ROBOT_COMMAND_T_LEVEL_WHEEL_POSITION);
    ck_assert_int_eq(parse("position 0.5 0 1.57", &c, &t, err), 0);
    ck_assert_double_eq(c.dx, 0.5);
    ck_assert_int_eq(parse("circle 1.0 4 rotation=1.5", &c, &t, err), 0);
    ck_assert_int_eq(c.level, XB_ROBOT_COMMAND_T_LEVEL_LISSAJOUS);
    ck_assert_double_eq(c.lissajous.amp_x, 0.5);
    ck_assert_double_eq(c.lissajous.period_y, 4);
    ck_assert_double_eq(c.lissajous.rotation, 1.5);
    ck_assert_double_eq_tol(c.lissajous.phase, M_PI / 2, 1e-12);
    ck_assert_int_eq(c.lissajous.periods, 1);
    ck_assert_int_eq(parse("lissajous 0.4 0.2 2 4 phase=1.57 periods=3", &c, &t, err), 0);
    ck_assert_double_eq(c.lissajous.period_x, 2);
    ck_assert_int_eq(c.lissajous.periods, 3);
    ck_assert_int_eq(parse("track arc 1.0 0.3 0.78 width=0.2 speed=1.2 chain", &c, &t, err), 0);
    ck_assert_int_eq(c.level, XB_ROBOT_COMMAND_T_LEVEL_TRACK);
    ck_assert_int_eq(c.num_track, 1);
    ck_assert_int_eq(c.track[0].kind, XB_TRACK_ELEMENT_T_KIND_ARC);
    ck_assert_double_eq(c.track[0].width, 0.2);
    ck_assert(c.track[0].chain);
    ck_assert_int_eq(parse("kick 3.0", &c, &t, err), 0);
    ck_assert_int_eq(c.kick_mode, XB_ROBOT_COMMAND_T_KICK_NOW);
    ck_assert_double_eq(c.kick_speed, 3.0);
    ck_assert_int_eq(parse("dribble auto", &c, &t, err), 0);
    ck_assert_int_eq(c.dribbler, XB_ROBOT_COMMAND_T_DRIBBLER_AUTO);
    ck_assert_int_eq(parse("stop", &c, &t, err), 0);
    ck_assert_int_eq(c.level, XB_ROBOT_COMMAND_T_LEVEL_STOP);
}
END_TEST

START_TEST(rejects_bad_words)
{
    xb_robot_command_t c;
    xb_track_element_t t;
    char err[200];
    ck_assert_int_eq(parse("velocity 1 2", &c, &t, err), -1);
    ck_assert_ptr_nonnull(strstr(err, "3 numbers"));
    ck_assert_int_eq(parse("velocity 1 x 2", &c, &t, err), -1);
    ck_assert_ptr_nonnull(strstr(err, "'x'"));
    ck_assert_int_eq(parse("track spiral 1 0 0", &c, &t, err), -1);
    ck_assert_int_eq(parse("circle 1 4 speed=3", &c, &t, err), -1);
    ck_assert_ptr_nonnull(strstr(err, "speed=3"));
    ck_assert_int_eq(parse("circle 1 4 rotation=fast", &c, &t, err), -1);
    ck_assert_int_eq(parse("circle 1 0", &c, &t, err), -1);
    ck_assert_int_eq(parse("fly 1", &c, &t, err), -1);
    ck_assert_ptr_nonnull(strstr(err, "unknown command"));
}
END_TEST

/* A robot that does exactly what it was told, seen by a camera 3 frames late. */
START_TEST(pose_sequence_reaches_every_pose_with_latency)
{
    xb_pose_t goals[3] = {{0.8, 0.3, M_PI / 2}, {-0.5, 0.6, -2.5}, {0.0, 0.0, 0.0}};
    pose_seq_limits_t lim;
    pose_seq_default_limits(&lim);
    pose_seq_t s;
    ck_assert_int_eq(pose_seq_init(&s, &lim, goals, 3), 0);
    enum { DELAY = 3 };
    xb_pose_t truth = {-1.0, -0.8, 0.3}, seen[DELAY + 1];
    for (int i = 0; i <= DELAY; i++)
        seen[i] = truth;
    int64_t t = 1000000;
    double dt = 0.02, max_speed = 0;
    int reached_at[3] = {-1, -1, -1}, last = 0;
    for (int k = 0; k < 3000 && !pose_seq_done(&s); k++, t += 20000) {
        double vx, vy, w;
        int idx = pose_seq_step(&s, seen[0], t, &vx, &vy, &w);
        if (idx != last && last >= 0 && last < 3) {
            reached_at[last] = k;
            double e = hypot(truth.x - goals[last].x, truth.y - goals[last].y);
            ck_assert_msg(e < 0.02, "pose %d reached %.1f mm off", last, e * 1000);
            ck_assert_msg(fabs(xb_angle_diff(truth.phi, goals[last].phi)) < 3 * M_PI / 180, "pose %d angle", last);
        }
        last = idx;
        xb_vec2_t v = xb_rotate((xb_vec2_t){vx, vy}, truth.phi);
        max_speed = fmax(max_speed, hypot(vx, vy));
        truth.x += v.x * dt, truth.y += v.y * dt, truth.phi = xb_wrap_angle(truth.phi + w * dt);
        memmove(seen, seen + 1, sizeof seen[0] * DELAY);
        seen[DELAY] = truth;
    }
    ck_assert(pose_seq_done(&s));
    for (int i = 0; i < 3; i++)
        ck_assert_int_ge(reached_at[i], 0);
    ck_assert_double_le(max_speed, lim.v_max + 1e-9);
}
END_TEST

static const char *write_script(const char *text)
{
    static char path[64];
    snprintf(path, sizeof path, "/tmp/control-script-XXXXXX");
    int fd = mkstemp(path);
    ck_assert_int_eq(write(fd, text, strlen(text)), (ssize_t)strlen(text));
    close(fd);
    return path;
}

START_TEST(script_runs_steps_in_order)
{
    script_t sc;
    char err[256];
    const char *path = write_script("# demo\n0.5 velocity 1 0 0\n2 poses 0.1,0,0\n0.2 kick\n");
    ck_assert_msg(script_load(path, &sc, err, sizeof err) == 0, "%s", err);
    unlink(path);
    ck_assert_int_eq(sc.n, 3);
    control_run_t r;
    control_run_init(&r, &sc);
    xb_robot_command_t c;
    int64_t t0 = 5000000;
    ck_assert(control_run_tick(&r, t0, &c));
    ck_assert_int_eq(c.level, XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    ck_assert_double_eq(c.vx, 1);
    /* pose step without a fresh robot pose: stop */
    ck_assert(control_run_tick(&r, t0 + 600000, &c));
    ck_assert_int_eq(c.level, XB_ROBOT_COMMAND_T_LEVEL_STOP);
    /* with one: drive toward it */
    control_run_observe(&r, (xb_pose_t){0, 0, 0}, t0 + 610000);
    ck_assert(control_run_tick(&r, t0 + 620000, &c));
    ck_assert_int_eq(c.level, XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    ck_assert_double_gt(c.vx, 0);
    /* reached and settled: next step is the kick */
    for (int64_t t = t0 + 700000; t < t0 + 1200000; t += 20000) {
        control_run_observe(&r, (xb_pose_t){0.1, 0, 0}, t);
        ck_assert(control_run_tick(&r, t, &c));
    }
    ck_assert_int_eq(c.kick_mode, XB_ROBOT_COMMAND_T_KICK_NOW);
    ck_assert_int_eq(r.timeouts, 0);
    ck_assert(!control_run_tick(&r, t0 + 5000000, &c));
}
END_TEST

/* Every command carries the last measured pose (for the firmware's
 * odometry correction) while it is fresh; a coasted pose moves the pose
 * sequence but is no correction; a stale fix is not sent. */
START_TEST(commands_carry_the_measured_pose)
{
    script_t sc;
    char err[256];
    const char *path = write_script("10 circle 1.0 4\n");
    ck_assert_msg(script_load(path, &sc, err, sizeof err) == 0, "%s", err);
    unlink(path);
    control_run_t r;
    control_run_init(&r, &sc);
    xb_robot_command_t c;
    const int64_t t0 = 1000000;
    ck_assert(control_run_tick(&r, t0, &c));
    ck_assert(!c.pose_valid); /* nothing seen yet */
    control_run_observe(&r, (xb_pose_t){0.5, 0.2, 0.1}, t0 + 10000); /* coasted: no fix */
    ck_assert(control_run_tick(&r, t0 + 20000, &c));
    ck_assert(!c.pose_valid);
    control_run_observe_fix(&r, (xb_pose_t){0.51, 0.21, 0.12}, t0 + 30000, t0 + 28000);
    ck_assert(control_run_tick(&r, t0 + 40000, &c));
    ck_assert_int_eq(c.level, XB_ROBOT_COMMAND_T_LEVEL_LISSAJOUS);
    ck_assert(c.pose_valid);
    ck_assert_double_eq(c.pose_x, 0.51);
    ck_assert_double_eq(c.pose_y, 0.21);
    ck_assert_double_eq(c.pose_phi, 0.12);
    ck_assert_int_eq(c.pose_utime, t0 + 28000); /* the time the pose refers to, not its arrival */
    ck_assert(control_run_tick(&r, t0 + 30000 + (int64_t)(r.stale_s * 1e6) + 1, &c));
    ck_assert(!c.pose_valid); /* stale */
}
END_TEST

START_TEST(script_errors_name_the_line)
{
    script_t sc;
    char err[256];
    const char *path = write_script("1 stop\n\nabc velocity 1 0 0\n");
    ck_assert_int_eq(script_load(path, &sc, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, ":3:"));
    unlink(path);
    path = write_script("2 poses 1,2\n");
    ck_assert_int_eq(script_load(path, &sc, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "1,2"));
    unlink(path);
    ck_assert_int_eq(script_load("/nonexistent/x.txt", &sc, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "cannot read"));
}
END_TEST

START_TEST(teleop_keys)
{
    teleop_t t;
    teleop_init(&t);
    for (int i = 0; i < 20; i++)
        teleop_key(&t, 'w');
    teleop_key(&t, 'q');
    xb_robot_command_t c;
    teleop_command(&t, &c);
    ck_assert_int_eq(c.level, XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    ck_assert_double_eq(c.vx, t.v_max);
    ck_assert_double_eq(c.omega, 1.0);
    teleop_key(&t, 'k');
    teleop_command(&t, &c);
    ck_assert_int_eq(c.kick_mode, XB_ROBOT_COMMAND_T_KICK_NOW);
    teleop_command(&t, &c);
    ck_assert_int_eq(c.kick_mode, XB_ROBOT_COMMAND_T_KICK_OFF);
    teleop_key(&t, ' ');
    teleop_command(&t, &c);
    ck_assert_int_eq(c.level, XB_ROBOT_COMMAND_T_LEVEL_STOP);
    ck_assert(!teleop_key(&t, 'z'));
}
END_TEST

int main(void)
{
    Suite *s = suite_create("control");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, parses_every_level);
    tcase_add_test(tc, rejects_bad_words);
    tcase_add_test(tc, pose_sequence_reaches_every_pose_with_latency);
    tcase_add_test(tc, script_runs_steps_in_order);
    tcase_add_test(tc, script_errors_name_the_line);
    tcase_add_test(tc, commands_carry_the_measured_pose);
    tcase_add_test(tc, teleop_keys);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
