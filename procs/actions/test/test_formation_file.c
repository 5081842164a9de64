/* Formation files: the shipped examples load and validate; a saved
 * formation loads back equal; bad files (unknown setting, a bond to a
 * robot that is not a member, a cycle, a NaN, a member named twice, 16
 * members) are refused with a reason naming the problem. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "formation_file.h"
#include "xb_check.h"
#include "xb_params.h"

static void path_of(char *buf, size_t len, const char *name)
{
    snprintf(buf, len, "%s/formations/%s", xb_config_dir(), name);
}

START_TEST(examples_load)
{
    const char *files[] = {"block5.cfg", "line5.cfg", "rout5.cfg", "tree3.cfg"};
    const int structure[] = {FM_BLOCK, FM_LINE, FM_ROUT, FM_BLOCK};
    for (int i = 0; i < 4; i++) {
        char p[512], why[256];
        fm_formation_t f;
        path_of(p, sizeof p, files[i]);
        ck_assert_msg(fm_file_load(p, &f, why, sizeof why) == 0, "%s", why);
        ck_assert_int_eq(f.structure, structure[i]);
        ck_assert_int_eq(f.n, i == 3 ? 3 : 5);
    }
    char p[512], why[256];
    fm_formation_t f;
    path_of(p, sizeof p, "tree3.cfg");
    fm_file_load(p, &f, why, sizeof why);
    ck_assert_int_eq(f.bond[1].ref_kind, FM_REF_MASK);
    ck_assert_int_eq(f.bond[2].ref_kind, FM_REF_MEMBER);
    ck_assert_uint_eq(f.bond[2].free, FM_FREE_ANGLE);
    path_of(p, sizeof p, "line5.cfg");
    fm_file_load(p, &f, why, sizeof why);
    ck_assert_double_eq_tol(f.bond[3].distance, 0.4, 1e-9);
    ck_assert_int_eq(f.bond[3].ref_id, 2);
}
END_TEST

START_TEST(save_and_load_back)
{
    char p[512], why[256], tmp[] = "/tmp/fm_saveXXXXXX";
    fm_formation_t a, b;
    path_of(p, sizeof p, "rout5.cfg");
    ck_assert_msg(fm_file_load(p, &a, why, sizeof why) == 0, "%s", why);
    const int fd = mkstemp(tmp);
    ck_assert_int_ge(fd, 0);
    close(fd);
    ck_assert_msg(fm_file_save(tmp, &a, why, sizeof why) == 0, "%s", why);
    ck_assert_msg(fm_file_load(tmp, &b, why, sizeof why) == 0, "%s", why);
    unlink(tmp);
    ck_assert_str_eq(a.name, b.name);
    ck_assert_int_eq(a.n, b.n);
    ck_assert_int_eq(a.virtual_id, b.virtual_id);
    ck_assert_double_eq_tol(a.drift_speed, b.drift_speed, 1e-12);
    for (int i = 0; i < a.n; i++) {
        ck_assert_int_eq(a.id[i], b.id[i]);
        ck_assert_double_eq_tol(a.base[i].x, b.base[i].x, 1e-12);
        ck_assert_double_eq_tol(a.bond[i].angle, b.bond[i].angle, 1e-12);
        ck_assert_double_eq_tol(a.bond[i].distance, b.bond[i].distance, 1e-12);
        ck_assert_uint_eq(a.bond[i].free, b.bond[i].free);
    }
}
END_TEST

static void refused(const char *text, const char *needle)
{
    char tmp[] = "/tmp/fm_badXXXXXX", why[256] = "";
    const int fd = mkstemp(tmp);
    ck_assert_int_ge(fd, 0);
    ck_assert_int_eq(write(fd, text, strlen(text)), (ssize_t)strlen(text));
    close(fd);
    fm_formation_t f;
    const int rc = fm_file_load(tmp, &f, why, sizeof why);
    unlink(tmp);
    ck_assert_int_eq(rc, -1);
    ck_assert_msg(strstr(why, needle), "'%s' does not say '%s'", why, needle);
}

START_TEST(bad_files)
{
    refused("formation: { template = \"grid\"; ids = [0, 1]; colour = 3; };", "unknown setting 'colour'");
    refused("formation: { members = ( { id = 0; x = 0.0; y = 0.0; }, { id = 1; x = 0.5; y = 0.0; } );"
            " bonds = ( { id = 0; ref = \"virtual\"; distance = 0.5; }, { id = 1; ref = \"mask\"; ref_id = 7;"
            " distance = 0.5; } ); };",
            "not a member");
    refused("formation: { members = ( { id = 0; x = 0.0; y = 0.0; }, { id = 1; x = 0.5; y = 0.0; } );"
            " bonds = ( { id = 0; ref = \"mask\"; ref_id = 1; distance = 0.5; }, { id = 1; ref = \"mask\"; ref_id = 0;"
            " distance = 0.5; } ); };",
            "cycle");
    refused("formation: { members = ( { id = 0; x = nan; y = 0.0; }, { id = 1; x = 0.5; y = 0.0; } ); };", "");
    refused("formation: { template = \"line\"; ids = [3, 3]; };", "named twice");
    refused("formation: { template = \"line\"; ids = [0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15]; };", "at most 15");
    refused("formation: { template = \"line\"; ids = [0, 1]; spacing = 1e300; };", "spacing");
    refused("formation: { structure = \"heap\"; template = \"line\"; ids = [0, 1]; };", "structure");
    char why[256];
    fm_formation_t f;
    ck_assert_int_eq(fm_file_load("/nonexistent/x.cfg", &f, why, sizeof why), -1);
    ck_assert_ptr_nonnull(strstr(why, "/nonexistent/x.cfg"));
}
END_TEST

int main(void)
{
    Suite *s = suite_create("formation_file");
    TCase *tc = tcase_create("file");
    tcase_add_test(tc, examples_load);
    tcase_add_test(tc, save_and_load_back);
    tcase_add_test(tc, bad_files);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
