/* Shared tail of every Check test program: run the suite, exit 0 only if
 * every test passed. */
#ifndef XB_CHECK_H
#define XB_CHECK_H
#include <check.h>
#include <stdlib.h>

static inline int xb_check_run(Suite *s)
{
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
#endif
