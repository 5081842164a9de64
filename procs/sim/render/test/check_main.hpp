/* One Check suite of one test case from a list of tests: the main() of the
 * renderer and vision unit tests.  Include after the test bodies. */
#ifndef XB_CHECK_MAIN_HPP
#define XB_CHECK_MAIN_HPP
#include <check.h>

#include <cstdio>
#include <initializer_list>

struct XbCheckOptions {
    int timeout = 60;
    bool nofork = false;              /* keep a fixture's state across tests */
    void (*setup)() = nullptr, (*teardown)() = nullptr;
};

static inline int xb_check_main(const char *name, std::initializer_list<const TTest *> tests, XbCheckOptions o = {})
{
    setvbuf(stdout, NULL, _IONBF, 0);
    Suite *s = suite_create(name);
    TCase *tc = tcase_create(name);
    tcase_set_timeout(tc, o.timeout);
    if (o.setup || o.teardown)
        tcase_add_unchecked_fixture(tc, o.setup, o.teardown);
    for (const TTest *t : tests)
        tcase_add_test(tc, t);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    if (o.nofork)
        srunner_set_fork_status(sr, CK_NOFORK);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}
#endif
