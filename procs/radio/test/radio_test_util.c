#include "radio_test_util.h"

#include <check.h>
#include <stdlib.h>
#include <string.h>

void rt_decode(const uint8_t *bytes, size_t n, rt_decoded_t *out)
{
    memset(out, 0, sizeof *out);
    xb_assembler_t *as = out->as;
    for (int i = 0; i < 256; i++)
        xb_assembler_init(&as[i]);
    xb_deframer_t d;
    xb_deframer_init(&d);
    for (size_t i = 0; i < n; i++) {
        xb_packet_t p;
        if (!xb_deframer_push(&d, bytes[i], &p))
            continue;
        out->packets++;
        xb_msg_t m;
        int rc = xb_decode(&as[p.dst], &p, &m);
        if (rc < 0)
            out->bad++;
        if (rc == 1 && out->n < RT_MAX_MSGS) {
            out->cmd_byte[out->n] = p.cmd;
            out->param[out->n] = p.param;
            out->msg[out->n++] = m;
        }
    }
    out->bad += (int)d.rejected;
}

int rt_count(const rt_decoded_t *d, int code, int dst)
{
    int k = 0;
    for (int i = 0; i < d->n; i++)
        k += d->msg[i].code == code && (dst < 0 || d->msg[i].dst == dst);
    return k;
}

int rt_find(const rt_decoded_t *d, int code, int dst)
{
    for (int i = 0; i < d->n; i++)
        if (d->msg[i].code == code && d->msg[i].dst == dst)
            return i;
    return -1;
}

void rt_cmd_init(xb_robot_cmd_t *m, xb_robot_command_t *cmds, int n, int team, int level)
{
    memset(m, 0, sizeof *m);
    memset(cmds, 0, sizeof cmds[0] * (size_t)n);
    m->team = (int8_t)team;
    m->source = (char *)"test";
    m->num_commands = n;
    m->commands = cmds;
    for (int i = 0; i < n; i++) {
        cmds[i].id = (int8_t)i;
        cmds[i].level = (int8_t)level;
    }
}

xb_msg_t rt_reply_msg(int code, uint8_t robot)
{
    xb_msg_t m;
    memset(&m, 0, sizeof m);
    m.code = (uint8_t)code;
    m.dst = XB_ADDR_MASTER;
    m.src = robot;
    return m;
}

int rt_run_tests(const char *name, void (*setup)(void), void (*teardown)(void), const TTest *tests[])
{
    Suite *s = suite_create(name);
    TCase *tc = tcase_create(name);
    if (setup || teardown)
        tcase_add_checked_fixture(tc, setup, teardown);
    for (int i = 0; tests[i]; i++)
        tcase_add_test(tc, tests[i]);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
