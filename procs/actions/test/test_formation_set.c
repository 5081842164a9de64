/* The formations inside the actions core, without the simulator: the
 * virtual object takes GOTO on ACTIONS_<team> by its id and arrives in the
 * bang-bang time; FORMATION_<team> carries members, bonds and masks;
 * members get FORMATION_MEMBER commands; bad input: a robot in two
 * formations, a robot not ours, a cycle, an action the virtual object does
 * not take, an unknown structure on USER; a member that disappears keeps
 * its mask while the others go on. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "act_core.h"
#include "formation_set.h"
#include "xb_check.h"
#include "xb_params.h"

static int reports;
static void count_report(void *ctx, const char *msg)
{
    (void)ctx, (void)msg;
    reports++;
}

static act_core_t *make_core(fm_set_t *fs)
{
    act_config_t cfg;
    char err[256], path[512];
    snprintf(path, sizeof path, "%s/actions.cfg", xb_config_dir());
    ck_assert_msg(act_config_load(path, &cfg, err, sizeof err) == 0, "%s", err);
    act_core_t *c = calloc(1, sizeof *c);
    act_core_init(c, &cfg, 0, 0x001F, "test", count_report, NULL);
    fm_set_init(fs, 0);
    c->formations = fs;
    return c;
}

/* One OBJECTS frame with our robots at x[i], y[i] (valid[i]). */
static void frame(act_core_t *c, const double *x, const double *y, const bool *valid, int64_t t, act_output_t *out)
{
    xb_robot_state_t r[5];
    int n = 0;
    for (int i = 0; i < 5; i++) {
        if (!valid[i])
            continue;
        memset(&r[n], 0, sizeof r[n]);
        r[n].team = 0, r[n].id = (int8_t)i, r[n].x = x[i], r[n].y = y[i];
        r[n].track_state = XB_ROBOT_STATE_T_TRACK_CONFIRMED;
        n++;
    }
    xb_objects_t m = {0};
    m.utime = m.predict_utime = t;
    m.frame_utime = t - 30000;
    m.num_robots = n;
    m.robots = r;
    act_core_on_objects(c, &m, t, out);
}

START_TEST(virtual_object_goto_and_message)
{
    fm_set_t fs;
    act_core_t *c = make_core(&fs);
    double x[5] = {0, 0.5, 1.0, 0, 0}, y[5] = {0, 0, 0, 1, -1};
    bool valid[5] = {true, true, true, true, true};
    act_output_t out;
    int64_t t = 1000000;
    frame(c, x, y, valid, t, &out);
    char why[200];
    const int ids[3] = {0, 1, 2};
    ck_assert_int_eq(fm_set_group(&fs, c, "b", FM_BLOCK, -1, 3, ids, 0, why, sizeof why), 0);
    const fm_entry_t *e = fm_set_find(&fs, 16);
    ck_assert_ptr_nonnull(e);
    ck_assert_double_eq_tol(e->m.virt.x, 0.5, 1e-9); /* the centroid */
    /* GOTO for the virtual object by its id, 1 m in +y */
    xb_robot_action_t a = {0};
    a.id = 16, a.action = XB_ROBOT_ACTION_T_ACTION_GOTO, a.target_x = 0.5, a.target_y = 1.0;
    a.ref_team = a.ref_id = -1;
    xb_action_cmd_t m = {0};
    m.team = 0, m.source = (char *)"test", m.num_actions = 1, m.actions = &a;
    ck_assert_int_eq(act_core_on_actions(c, &m), 0);
    /* robots exactly on their masks: the virtual object runs at full rate */
    double arrived = -1;
    int member_cmds = 0;
    for (int k = 1; k <= 200 && arrived < 0; k++) {
        for (int i = 0; i < 3; i++)
            x[i] = e->m.mask[i].x, y[i] = e->m.mask[i].y;
        frame(c, x, y, valid, t + k * 20000, &out);
        for (int j = 0; j < out.cmd.num_commands; j++)
            member_cmds += out.cmd.commands[j].id < 3;
        if (e->move == FM_MOVE_NONE)
            arrived = k * 0.02;
    }
    /* bang-bang at 0.6 m/s, 1.5 m/s^2 over 1 m: 1/0.6 + 0.6/1.5 = 2.07 s */
    printf("virtual object GOTO 1 m: arrived after %.2f s (bang-bang 2.07 s)\n", arrived);
    ck_assert_double_ge(arrived, 2.0);
    ck_assert_double_le(arrived, 2.2);
    ck_assert_int_gt(member_cmds, 3 * 90);
    ck_assert_double_eq_tol(e->m.virt.y, 1.0, 1e-4);
    ck_assert_double_eq_tol(e->m.mask[2].x, 1.0, 1e-4);
    ck_assert_double_eq_tol(e->m.mask[2].y, 1.0, 1e-4);
    xb_formation_t fm;
    ck_assert(fm_set_message(&fs, 0, t, true, &fm));
    ck_assert_int_eq(fm.num_bonds, 3);
    ck_assert_int_eq(fm.virtual_id, 16);
    ck_assert_int_eq(fm.bonds[2].ref_id, -1);
    ck_assert_double_eq_tol(fm.bonds[2].distance, 0.5, 1e-9);
    ck_assert_double_eq_tol(fm.bonds[2].mask_y, 1.0, 1e-4);
    ck_assert(!fm_set_message(&fs, 0, t + 50000, false, &fm)); /* 10 Hz */
    ck_assert(fm_set_message(&fs, 0, t + 100000, false, &fm));
    fm_set_free(&fs);
    act_core_free(c);
    free(c);
}
END_TEST

START_TEST(bad_input_and_a_lost_member)
{
    fm_set_t fs;
    act_core_t *c = make_core(&fs);
    double x[5] = {0, 0.5, 1.0, 0, 1}, y[5] = {0, 0, 0, 1, 1};
    bool valid[5] = {true, true, true, true, true};
    act_output_t out;
    int64_t t = 1000000;
    frame(c, x, y, valid, t, &out);
    char why[200];
    ck_assert_int_eq(fm_set_group(&fs, c, "a", FM_BLOCK, FM_TEMPLATE_LINE, 3, (int[]){0, 1, 2}, 0.5, why, sizeof why),
                     0);
    /* robot 2 in a second formation */
    ck_assert_int_eq(fm_set_group(&fs, c, "b", FM_ROUT, -1, 2, (int[]){2, 3}, 0, why, sizeof why), -1);
    ck_assert_ptr_nonnull(strstr(why, "member of formation 'a'"));
    /* a robot not ours (the core has 0..4) */
    ck_assert_int_eq(fm_set_group(&fs, c, "c", FM_BLOCK, -1, 2, (int[]){3, 9}, 0, why, sizeof why), -1);
    /* a cycle of references */
    fm_formation_t f;
    fm_init(&f, "cyc", FM_BLOCK, 20);
    f.n = 2, f.id[0] = 3, f.id[1] = 4;
    f.bond[0] = (fm_bond_t){FM_REF_MASK, 4, 0, 0.5, 0, 0};
    f.bond[1] = (fm_bond_t){FM_REF_MASK, 3, 0, 0.5, 0, 0};
    ck_assert_int_eq(fm_set_define(&fs, c, &f, NULL, why, sizeof why), -1);
    ck_assert_ptr_nonnull(strstr(why, "cycle"));
    /* an action the virtual object does not take; a virtual id nobody has */
    xb_robot_action_t a = {0};
    a.id = 16, a.action = XB_ROBOT_ACTION_T_ACTION_SHOOT, a.ref_team = a.ref_id = -1;
    xb_action_cmd_t m = {0};
    m.team = 0, m.source = (char *)"test", m.num_actions = 1, m.actions = &a;
    ck_assert_int_eq(act_core_on_actions(c, &m), 1);
    a.id = 40, a.action = XB_ROBOT_ACTION_T_ACTION_GOTO;
    ck_assert_int_eq(act_core_on_actions(c, &m), 1);
    /* USER: an unknown structure; a formation move of robots in no formation */
    int8_t uid[2] = {3, 4};
    xb_user_cmd_t u = {0};
    u.team = 0, u.kind = XB_USER_CMD_T_KIND_FORMATION, u.num_ids = 2, u.ids = uid, u.name = (char *)"heap";
    ck_assert_int_eq(act_core_on_user(c, &u), 1);
    u.kind = XB_USER_CMD_T_KIND_FORMATION_MOVE, u.name = (char *)"";
    ck_assert_int_eq(act_core_on_user(c, &u), 1);
    u.kind = XB_USER_CMD_T_KIND_FORMATION, u.name = (char *)"rout:wedge";
    ck_assert_int_eq(act_core_on_user(c, &u), 0);
    ck_assert_int_eq(fm_set_of_member(&fs, 4, NULL)->f.structure, FM_ROUT);
    ck_assert_int_ge(fs.refused, 5);
    /* robot 1 disappears while the block moves: its mask stays, the others go on */
    a.id = 16, a.action = XB_ROBOT_ACTION_T_ACTION_GOTO, a.target_x = 0.5 + 1.0, a.target_y = 0;
    ck_assert_int_eq(act_core_on_actions(c, &m), 0);
    valid[1] = false;
    const fm_entry_t *e = fm_set_find(&fs, 16);
    int cmds_0 = 0, cmds_1 = 0;
    for (int k = 1; k <= 150; k++) {
        for (int i = 0; i < 3; i++) /* robots 0 and 2 on their masks (the places went to the nearest robots) */
            if (e->f.id[i] != 1)
                x[e->f.id[i]] = e->m.mask[i].x, y[e->f.id[i]] = e->m.mask[i].y;
        frame(c, x, y, valid, t + k * 20000, &out);
        for (int j = 0; j < out.cmd.num_commands; j++)
            cmds_0 += out.cmd.commands[j].id == 0, cmds_1 += out.cmd.commands[j].id == 1;
    }
    fm_state_t mk;
    uint16_t mates;
    ck_assert(fm_set_mask(&fs, 1, &mk, &mates));
    ck_assert_uint_eq(mates, 0x5);
    ck_assert_double_eq_tol(e->m.virt.x, 1.5, 1e-3); /* the others went on: arrived */
    ck_assert_int_eq(cmds_1, 0);                     /* no command to a robot not seen */
    ck_assert_int_eq(cmds_0, 150);
    ck_assert_int_gt(reports, 5);
    fm_set_free(&fs);
    act_core_free(c);
    free(c);
}
END_TEST

START_TEST(formation_from_a_file_by_name)
{
    fm_set_t fs;
    act_core_t *c = make_core(&fs);
    snprintf(fs.dir, sizeof fs.dir, "%s/formations", xb_config_dir());
    double x[5] = {0, 0.5, 1.0, 0, 1}, y[5] = {0, 0, 0, 1, 1};
    bool valid[5] = {true, true, true, true, true};
    act_output_t out;
    frame(c, x, y, valid, 1000000, &out);
    /* line5.cfg for robots 4, 3, 2, 1, 0 (in the file's order): robot 4 is the head */
    int8_t ids[5] = {4, 3, 2, 1, 0};
    xb_user_cmd_t u = {0};
    u.team = 0, u.kind = XB_USER_CMD_T_KIND_FORMATION, u.num_ids = 5, u.ids = ids, u.name = (char *)"line5";
    ck_assert_int_eq(act_core_on_user(c, &u), 0);
    const fm_entry_t *e = fm_set_of_member(&fs, 0, NULL);
    ck_assert_ptr_nonnull(e);
    ck_assert_int_eq(e->f.structure, FM_LINE);
    ck_assert_int_eq(e->f.virtual_id, 17);
    ck_assert_int_eq(e->f.id[0], 4);
    ck_assert_int_eq(e->f.pivot_member, 4);
    ck_assert_int_eq(e->f.bond[1].ref_id, 4);   /* robot 3 follows robot 4's mask */
    ck_assert_double_eq_tol(e->m.virt.x, 1, 1e-9); /* the head's pose */
    ck_assert_double_eq_tol(e->m.virt.y, 1, 1e-9);
    /* a name that is no file, and one that leaves the directory */
    u.name = (char *)"nothing-here";
    ck_assert_int_eq(act_core_on_user(c, &u), 1);
    u.name = (char *)"../actions";
    ck_assert_int_eq(act_core_on_user(c, &u), 1);
    fm_set_free(&fs);
    act_core_free(c);
    free(c);
}
END_TEST

START_TEST(nesting_rules)
{
    fm_set_t fs;
    act_core_t *c = make_core(&fs);
    double x[5] = {0, 0.5, 1.0, 1.5, 2.0}, y[5] = {0, 0, 0, 0, 0};
    bool valid[5] = {true, true, true, true, true};
    act_output_t out;
    frame(c, x, y, valid, 1000000, &out);
    char why[200];
    ck_assert_int_eq(fm_set_group(&fs, c, "a", FM_BLOCK, -1, 2, (int[]){0, 1}, 0, why, sizeof why), 0);    /* 16 */
    ck_assert_int_eq(fm_set_group(&fs, c, "l", FM_LINE, -1, 3, (int[]){2, 3, 4}, 0, why, sizeof why), 0); /* 17 */
    ck_assert_int_eq(fm_set_group(&fs, c, "x", FM_BLOCK, -1, 2, (int[]){16, 17}, 0, why, sizeof why), -1);
    ck_assert_ptr_nonnull(strstr(why, "cannot be a member"));
    ck_assert_int_eq(fm_set_group(&fs, c, "x", FM_BLOCK, -1, 2, (int[]){16, 40}, 0, why, sizeof why), -1);
    ck_assert_int_eq(fm_set_dissolve(&fs, c, 17), 0);
    ck_assert_int_eq(fm_set_group(&fs, c, "b", FM_BLOCK, -1, 3, (int[]){2, 3, 4}, 0, why, sizeof why), 0); /* 17 */
    ck_assert_int_eq(fm_set_group(&fs, c, "x", FM_ROUT, -1, 2, (int[]){16, 17}, 0, why, sizeof why), -1);
    ck_assert_ptr_nonnull(strstr(why, "only a block"));
    ck_assert_int_eq(fm_set_group(&fs, c, "ab", FM_BLOCK, -1, 2, (int[]){16, 17}, 0, why, sizeof why), 0); /* 18 */
    const fm_entry_t *ab = fm_set_find(&fs, 18);
    ck_assert_double_eq_tol(ab->m.virt.x, (0.25 + 1.5) / 2, 1e-9); /* centroid of the two virtual objects */
    /* a formation in two formations */
    ck_assert_int_eq(fm_set_group(&fs, c, "y", FM_BLOCK, -1, 2, (int[]){16, 18}, 0, why, sizeof why), -1);
    /* the parent's move carries the children; dissolving it sets them free */
    xb_formation_t msg;
    ck_assert(fm_set_message(&fs, (int)(fm_set_find(&fs, 16) - fs.e), 0, true, &msg));
    ck_assert_int_eq(msg.parent_id, 18);
    ck_assert_int_eq(fm_set_dissolve(&fs, c, 18), 0);
    ck_assert_int_eq(fm_set_find(&fs, 16)->parent, -1);
    fm_set_free(&fs);
    act_core_free(c);
    free(c);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("formation_set");
    TCase *tc = tcase_create("set");
    tcase_add_test(tc, virtual_object_goto_and_message);
    tcase_add_test(tc, bad_input_and_a_lost_member);
    tcase_add_test(tc, formation_from_a_file_by_name);
    tcase_add_test(tc, nesting_rules);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
