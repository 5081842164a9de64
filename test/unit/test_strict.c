/* Strict options and configs: xb_opt_* take a whole number in range or
 * refuse it; xb_cfg_check_known names the file, line and setting of every
 * unknown name, however deep. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "xb_cfg.h"
#include "xb_check.h"
#include "xb_opt.h"

START_TEST(numbers)
{
    double d;
    long l;
    int i;
    ck_assert_int_eq(xb_parse_double("1.5", 0, 2, &d), 0);
    ck_assert(d == 1.5);
    ck_assert_int_eq(xb_parse_double("1e-3", 0, 2, &d), 0);
    const char *bad_d[] = {"", "abc", "1.5x", " ", "nan", "inf", "-inf", "1e400", "3", "-0.1", NULL};
    for (int k = 0; bad_d[k]; k++)
        ck_assert_msg(xb_parse_double(bad_d[k], 0, 2, &d) == -1, "'%s' accepted", bad_d[k]);
    ck_assert_int_eq(xb_parse_long("15", 0, 15, &l), 0);
    ck_assert_int_eq(l, 15);
    const char *bad_l[] = {"", "abc", "16", "-1", "1.0", "0x3", "7 ", "99999999999999999999", NULL};
    for (int k = 0; bad_l[k]; k++)
        ck_assert_msg(xb_parse_long(bad_l[k], 0, 15, &l) == -1, "'%s' accepted", bad_l[k]);
    i = 42;
    ck_assert_int_eq(xb_opt_int("test", "--id", "abc", 0, 15, &i), -1);
    ck_assert_int_eq(i, 42);
    ck_assert_int_eq(xb_opt_int("test", "--id", "7", 0, 15, &i), 0);
    ck_assert_int_eq(i, 7);
    ck_assert_int_eq(xb_opt_double("test", "--rate", "50", 0.1, 1000, &d), 0);
    ck_assert(d == 50);
}
END_TEST

static int load(const char *text, config_t *cfg, char *path, size_t n)
{
    snprintf(path, n, "/tmp/test_strict_%d.cfg", (int)getpid());
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
    config_init(cfg);
    int rc = config_read_file(cfg, path) == CONFIG_TRUE ? 0 : -1;
    unlink(path);
    return rc;
}

static const char *const known[] = {"radio", "radio.cycle", "radio.channels", "radio.channels.[].channel",
                                    "radio.channels.[].ids", "robot.*", NULL};

START_TEST(unknown_keys)
{
    config_t cfg;
    char path[64], err[256];
    ck_assert_int_eq(load("radio: { cycle = 0.02; channels = ( { channel = \"A\"; ids = [1, 2]; } ); };\n"
                          "robot: { anything = 1; deep: { x = 2; }; };\n",
                          &cfg, path, sizeof path),
                     0);
    ck_assert_int_eq(xb_cfg_check_known(&cfg, path, known, err, sizeof err), 0);
    config_destroy(&cfg);

    struct { const char *text, *name; int line; } bad[] = {
        {"radio: {\n cycle = 0.02;\n comand_timeout = 1; };\n", "radio.comand_timeout", 3},
        {"radio: { channels = ( { channel = \"A\"; },\n { chanel = \"B\"; } ); };\n", "radio.channels.[].chanel", 2},
        {"radios: { };\n", "radios", 1},
        {"cycle = 1;\n", "cycle", 1},
    };
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        ck_assert_int_eq(load(bad[k].text, &cfg, path, sizeof path), 0);
        ck_assert_int_eq(xb_cfg_check_known(&cfg, path, known, err, sizeof err), -1);
        char want[128];
        snprintf(want, sizeof want, "%s:%d: unknown setting '%s'", path, bad[k].line, bad[k].name);
        ck_assert_str_eq(err, want);
        config_destroy(&cfg);
    }
}
END_TEST

START_TEST(number_settings)
{
    config_t cfg;
    char path[64], err[256];
    ck_assert_int_eq(load("g: { a = 1; b = 2.5; c = \"3\"; };\n", &cfg, path, sizeof path), 0);
    const config_setting_t *g = config_lookup(&cfg, "g");
    double v = 0;
    ck_assert_int_eq(xb_cfg_number(g, "a", &v, path, err, sizeof err), 1);
    ck_assert(v == 1);
    ck_assert_int_eq(xb_cfg_number(g, "b", &v, path, err, sizeof err), 1);
    ck_assert(v == 2.5);
    ck_assert_int_eq(xb_cfg_number(g, "z", &v, path, err, sizeof err), 0);
    ck_assert(v == 2.5);
    ck_assert_int_eq(xb_cfg_number(g, "c", &v, path, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "'c' is not a number"));
    config_destroy(&cfg);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("strict");
    TCase *tc = tcase_create("strict");
    tcase_add_test(tc, numbers);
    tcase_add_test(tc, unknown_keys);
    tcase_add_test(tc, number_settings);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
