/* Loading robot, field and camera parameters from the shipped config files,
 * and the errors for missing files, syntax errors and missing settings. */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "xb_params.h"
#include "xb_check.h"

#define CFG(name) XB_SOURCE_CONFIG_DIR "/" name

START_TEST(robot_config_loads)
{
    xb_robot_params_t p;
    char err[256] = "";
    ck_assert_msg(xb_load_robot_params(CFG("robot-lukas.cfg"), &p, err, sizeof err) == 0, "%s", err);
    ck_assert_double_eq_tol(p.mass, 1.5, 1e-12);
    ck_assert_double_eq_tol(p.wheel_radius, 0.032, 1e-12);
    ck_assert_double_eq_tol(p.cog_height, 0.033, 1e-12);
    ck_assert_double_eq_tol(p.battery_voltage, 14.8, 1e-12);
    ck_assert_double_eq_tol(p.kicker.ball_speed, 1.8, 1e-12);
    ck_assert_double_eq_tol(p.control.loop_period, 0.0016, 1e-12);
    ck_assert_int_eq(p.control.watchdog_ms, 200);
    ck_assert_int_gt(p.motor.encoder_cpr, 0);
}
END_TEST

START_TEST(field_presets_load)
{
    xb_field_params_t f;
    xb_camera_params_t c;
    char err[256] = "";
    ck_assert_msg(xb_load_field_params(CFG("field-ssl2008.cfg"), &f, &c, err, sizeof err) == 0, "%s", err);
    ck_assert_str_eq(f.name, "ssl-2008");
    ck_assert_double_eq_tol(f.length, 6.05, 1e-12);
    ck_assert_double_eq_tol(f.width, 4.05, 1e-12);
    ck_assert_int_eq(c.width, 768);
    ck_assert_int_eq(c.height, 576);
    ck_assert_double_eq_tol(c.fps, 50.0, 1e-12);
    ck_assert_msg(xb_load_field_params(CFG("field-divb.cfg"), &f, &c, err, sizeof err) == 0, "%s", err);
    ck_assert_double_eq_tol(f.length, 9.0, 1e-12);
    ck_assert_int_eq(c.width, 1920);
}
END_TEST

static char *write_temp(const char *text)
{
    static char path[64];
    snprintf(path, sizeof path, "/tmp/xb-params-XXXXXX");
    int fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    ck_assert_int_eq(write(fd, text, strlen(text)), (ssize_t)strlen(text));
    close(fd);
    return path;
}

START_TEST(errors_name_file_and_setting)
{
    xb_robot_params_t p;
    char err[256];
    ck_assert_int_eq(xb_load_robot_params("/nonexistent/robot.cfg", &p, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "/nonexistent/robot.cfg"));
    ck_assert_ptr_nonnull(strstr(err, "cannot read"));

    char *bad = write_temp("robot: { mass = 1.5 ");
    ck_assert_int_eq(xb_load_robot_params(bad, &p, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, bad));
    unlink(bad);

    char *missing = write_temp("robot: { mass = 2; };\n");
    ck_assert_int_eq(xb_load_robot_params(missing, &p, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "robot.inertia"));
    unlink(missing);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("params");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, robot_config_loads);
    tcase_add_test(tc, field_presets_load);
    tcase_add_test(tc, errors_name_file_and_setting);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
