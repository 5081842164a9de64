/* The probe generator (test/robustness/probe_gen.h): for every probed
 * channel's base message, every probe but the time probes is refused by the
 * harness's check (so a process that counts nothing fails the suite), every
 * time probe passes it (only the clock can refuse it), and every kind is
 * there. */
#include <check.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "probe_gen.h"
#include "probe_targets.h"
#include "xb_check.h"

START_TEST(every_probe_is_malformed_or_off_the_clock)
{
    static uint8_t buf[1 << 20];
    char names[256];
    snprintf(names, sizeof names, "%s", probe_target_names());
    int inputs = 0;
    for (char *save, *name = strtok_r(names, " ", &save); name; name = strtok_r(NULL, " ", &save)) {
        const probe_target_t *t = probe_target(name);
        ck_assert_ptr_nonnull(t);
        for (int k = 0; k < t->num_inputs; k++, inputs++) {
            const xb_msg_type_t *type = t->inputs[k].type;
            int n = t->base(k, 1700000000000000, buf, sizeof buf);
            probe_list_t l = {0};
            ck_assert_int_eq(probe_generate(&l, type, buf, n, 600, 1), 0);
            int kinds[PROBE_KINDS] = {0};
            for (int i = 0; i < l.n; i++) {
                char why[256];
                int rc = xb_msg_check_values(type, l.p[i].data, l.p[i].len, why, sizeof why);
                kinds[l.p[i].kind]++;
                if (l.p[i].kind == PROBE_TIME)
                    ck_assert_msg(rc == 0, "%s %s: time probe refused: %s", name, t->inputs[k].channel, why);
                else
                    ck_assert_msg(rc < 0, "%s %s: probe '%s' passes the check", name, t->inputs[k].channel,
                                  l.p[i].what);
            }
            bool counted = false; /* not every type has arrays, strings or doubles */
            for (int f = 0; f < type->num_fields; f++)
                counted |= type->fields[f].fixed_count == 0;
            for (int kind = 0; kind < PROBE_KINDS; kind++)
                if (kind != PROBE_STRING && kind != PROBE_NONFINITE && kind != PROBE_VALUE &&
                    (kind != PROBE_COUNT || counted))
                    ck_assert_msg(kinds[kind] > 0, "%s %s: no %s probe", name, t->inputs[k].channel,
                                  probe_kind_names[kind]);
            ck_assert_int_ge(kinds[PROBE_TRUNCATED], n < 600 ? n : 300);
            /* value probes are well-formed: only the process's own checks can count them */
            for (int v = 1; t->value; v++) {
                const char *what = "";
                int vn = t->value(k, v, 1700000000000000, buf, sizeof buf, &what);
                if (!vn)
                    break;
                char why[256];
                ck_assert_msg(xb_msg_check(type, buf, vn, why, sizeof why) == 0, "%s value probe '%s': %s", name,
                              what, why);
            }
            probe_list_free(&l);
        }
    }
    ck_assert_int_ge(inputs, 9);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("probe_gen");
    TCase *tc = tcase_create("probe_gen");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, every_probe_is_malformed_or_off_the_clock);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
