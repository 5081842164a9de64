/* Shared by the closed-loop tests: Check with C++ first, random field
 * poses, action builders, numbers printed as the test goes. */
#ifndef ACT_TEST_UTIL_H
#define ACT_TEST_UTIL_H
#include <Eigen/Dense>
#include <iostream>
#include <check.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "loop.h"

namespace acttest {

inline xb_robot_action_t action(int id, int code, double x = 0, double y = 0, double phi = 0,
                                std::vector<double> *params = nullptr, int ref_team = -1, int ref_id = -1)
{
    xb_robot_action_t a = {};
    a.id = (int8_t)id;
    a.action = (int16_t)code;
    a.target_x = x;
    a.target_y = y;
    a.target_phi = phi;
    a.ref_team = (int8_t)ref_team;
    a.ref_id = (int8_t)ref_id;
    a.num_params = params ? (int32_t)params->size() : 0;
    a.params = params ? params->data() : nullptr;
    return a;
}

inline double wrap(double a) { return std::remainder(a, 2 * M_PI); }

inline int run_suite(const char *name, std::initializer_list<const TTest *> tests, int timeout = 600)
{
    setvbuf(stdout, nullptr, _IOLBF, 0);  // a failing check ends the forked test: its lines must be out by then
    Suite *s = suite_create(name);
    TCase *tc = tcase_create("loop");
    tcase_set_timeout(tc, timeout);
    for (const TTest *t : tests)
        tcase_add_test(tc, t);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}

}  // namespace acttest
#endif
