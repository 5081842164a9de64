/* Shared by the sim unit tests: the LUKAS parameters from config/. */
#ifndef SIM_TEST_UTIL_H
#define SIM_TEST_UTIL_H
// Check defines a macro fail(): C++ headers that declare fail() come first.
#include <Eigen/Dense>
#include <iostream>
#include <check.h>

#include <cstdio>
#include <string>

extern "C" {
#include "xb_params.h"
}

static inline xb_robot_params_t lukas_params()
{
    xb_robot_params_t p;
    char err[256];
    const std::string path = std::string(xb_config_dir()) + "/robot-lukas.cfg";
    if (xb_load_robot_params(path.c_str(), &p, err, sizeof err) != 0)
        ck_abort_msg("%s", err);
    return p;
}

static inline xb_field_params_t field_2008()
{
    xb_field_params_t f;
    xb_camera_params_t c;
    char err[256];
    const std::string path = std::string(xb_config_dir()) + "/field-ssl2008.cfg";
    if (xb_load_field_params(path.c_str(), &f, &c, err, sizeof err) != 0)
        ck_abort_msg("%s", err);
    return f;
}

// Runs one suite; the exit status of a test binary.
static inline int run_suite(Suite *s)
{
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}

// The whole main() of a test binary: one suite, one case, these tests;
// each test may take `timeout` seconds (Check's default is 4).
template <typename... Tests>
static inline int run_tests_timeout(const char *name, double timeout, Tests... tests)
{
    Suite *s = suite_create(name);
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, timeout);
    (tcase_add_test(tc, tests), ...);
    suite_add_tcase(s, tc);
    return run_suite(s);
}

template <typename... Tests>
static inline int run_tests(const char *name, Tests... tests)
{
    return run_tests_timeout(name, 4.0, tests...);
}
#endif
