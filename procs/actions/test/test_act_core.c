/* The actions core without the simulator: inputs checked entry by entry
 * (the other team's message, an unknown code, a non-finite target, paths of
 * 0 and 100 000 points, a bad id) are refused and counted, and the robot
 * keeps its last valid action; idle robots get no command; every OBJECTS
 * frame is answered with COMMANDS (frame_utime set) and ACTION_STATE; the
 * referee flags limit speed and kicking; actions-cmd's words give the
 * parameters of docs/actions.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "act_cli.h"
#include "act_core.h"
#include "xb_check.h"

static int reports;
static void count_report(void *ctx, const char *msg)
{
    (void)ctx, (void)msg;
    reports++;
}

static act_core_t *make_core(void)
{
    act_config_t cfg;
    char err[256], path[512];
    snprintf(path, sizeof path, "%s/actions.cfg", xb_config_dir());
    ck_assert_msg(act_config_load(path, &cfg, err, sizeof err) == 0, "%s", err);
    act_core_t *c = calloc(1, sizeof *c);
    act_core_init(c, &cfg, 0, 0x000F, "test", count_report, NULL);
    return c;
}

static xb_robot_state_t robot(int team, int id, double x, double y, double phi)
{
    xb_robot_state_t r = {0};
    r.team = (int8_t)team, r.id = (int8_t)id, r.x = x, r.y = y, r.phi = phi;
    r.track_state = XB_ROBOT_STATE_T_TRACK_CONFIRMED;
    return r;
}

static void frame(act_core_t *c, xb_robot_state_t *robots, int n, int64_t t, act_output_t *out)
{
    xb_objects_t m = {0};
    m.utime = m.predict_utime = t;
    m.frame_utime = t - 30000;
    m.num_robots = n;
    m.robots = robots;
    act_core_on_objects(c, &m, t, out);
}

static int give(act_core_t *c, int team, xb_robot_action_t *a, int n)
{
    xb_action_cmd_t m = {0};
    m.team = (int8_t)team;
    m.source = (char *)"test";
    m.num_actions = n;
    m.actions = a;
    return act_core_on_actions(c, &m);
}

static const xb_robot_command_t *cmd_for(const act_output_t *o, int id)
{
    for (int i = 0; i < o->cmd.num_commands; i++)
        if (o->cmd.commands[i].id == id)
            return &o->cmd.commands[i];
    return NULL;
}

START_TEST(bad_input_is_refused_and_counted)
{
    act_core_t *c = make_core();
    xb_robot_state_t rs[2] = {robot(0, 0, -1, 0, 0), robot(0, 1, 1, 0, 0)};
    act_output_t out;
    xb_robot_action_t a = {.id = 0, .action = XB_ROBOT_ACTION_T_ACTION_GOTO, .target_x = 0.5, .ref_team = -1,
                           .ref_id = -1};
    ck_assert_int_eq(give(c, 0, &a, 1), 0);
    reports = 0;
    /* the other team's message on our channel */
    ck_assert_int_eq(give(c, 1, &a, 1), 1);
    /* unknown code, NaN target, bad id */
    xb_robot_action_t bad[3] = {a, a, a};
    bad[0].action = 42;
    bad[1].target_y = NAN;
    bad[2].id = 17;
    ck_assert_int_eq(give(c, 0, bad, 3), 3);
    /* paths of 0 and of 100 000 points */
    static double pts[4 + 200000];
    xb_robot_action_t path = {.id = 0, .action = XB_ROBOT_ACTION_T_ACTION_FOLLOW_PATH, .ref_team = -1,
                              .ref_id = -1, .num_params = 4, .params = pts};
    ck_assert_int_eq(give(c, 0, &path, 1), 1);
    path.num_params = 4 + 200000;
    ck_assert_int_eq(give(c, 0, &path, 1), 1);
    ck_assert_int_eq(reports, 6);
    ck_assert_int_eq(c->st.foreign_team, 1);
    ck_assert_int_eq(c->st.unknown_code, 1);
    ck_assert_int_eq(c->st.bad_path, 2);
    ck_assert_int_eq(c->st.bad_value, 2);
    /* robot 0 still does its last valid GOTO */
    frame(c, rs, 2, 1000000, &out);
    ck_assert_int_eq(out.state.num_robots, 2);
    const xb_robot_action_state_t *st = &out.state.robots[0];
    ck_assert_int_eq(st->action, XB_ROBOT_ACTION_T_ACTION_GOTO);
    ck_assert_double_eq(st->target_x, 0.5);
    /* robot 1 never had a valid action: idle, no command */
    ck_assert_ptr_nonnull(cmd_for(&out, 0));
    ck_assert_ptr_null(cmd_for(&out, 1));
    ck_assert_int_eq(out.state.robots[1].status, XB_ROBOT_ACTION_STATE_T_STATUS_IDLE);
    act_core_free(c);
    free(c);
}
END_TEST

START_TEST(frames_are_answered)
{
    act_core_t *c = make_core();
    xb_robot_state_t rs[3] = {robot(0, 2, 0, 0, 0), robot(1, 0, 1, 0, 0), robot(0, 9, 2, 0, 0)};
    xb_robot_action_t a = {.id = 2, .action = XB_ROBOT_ACTION_T_ACTION_GOTO, .target_x = 1.5, .ref_team = -1,
                           .ref_id = -1};
    give(c, 0, &a, 1);
    act_output_t out;
    for (int k = 0; k < 10; k++) {
        frame(c, rs, 3, 1000000 + k * 20000, &out);
        ck_assert_int_eq(out.cmd.frame_utime, 1000000 + k * 20000 - 30000);
        ck_assert_int_eq(out.state.frame_utime, out.cmd.frame_utime);
        ck_assert_int_eq(out.cmd.team, 0);
        ck_assert_int_eq(out.cmd.seq, k);
        ck_assert_int_eq(out.paths_due, (k + 1) % 5 == 0);
    }
    /* robot 9 is not in this process's group (ids 0..3) */
    ck_assert_int_eq(out.cmd.num_commands, 1);
    const xb_robot_command_t *m = cmd_for(&out, 2);
    ck_assert_int_eq(m->level, XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    ck_assert_double_gt(m->vx, 0); /* toward the goal, which lies ahead */
    /* planned path of robot 2 on PATHS: from the robot toward the goal */
    ck_assert_int_eq(out.paths.num_paths, 1);
    ck_assert_int_eq(out.paths.paths[0].kind, XB_PATH_T_KIND_PLANNED);
    ck_assert_int_ge(out.paths.paths[0].num_points, 2);
    act_core_free(c);
    free(c);
}
END_TEST

START_TEST(referee_flags)
{
    act_core_t *c = make_core();
    xb_robot_state_t rs[1] = {robot(0, 0, -2, 0, 0)};
    double p[4] = {0, 0, 0, 8 | 16}; /* at most 1.5 m/s, no kicking */
    xb_robot_action_t a = {.id = 0, .action = XB_ROBOT_ACTION_T_ACTION_GOTO, .target_x = 2, .ref_team = -1,
                           .ref_id = -1, .num_params = 4, .params = p};
    give(c, 0, &a, 1);
    act_output_t out;
    double top = 0;
    for (int k = 0; k < 150; k++) {
        rs[0].x += rs[0].vx * 0.02; /* an ideal robot: does what it is told */
        frame(c, rs, 1, 1000000 + k * 20000, &out);
        const xb_robot_command_t *m = cmd_for(&out, 0);
        if (m->level == XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY) {
            rs[0].vx = m->vx;
            top = fmax(top, hypot(m->vx, m->vy));
        }
        ck_assert_int_eq(m->kick_mode, XB_ROBOT_COMMAND_T_KICK_OFF);
    }
    printf("flag 'at most 1.5 m/s': top command %.3f m/s\n", top);
    ck_assert_double_le(top, 1.5 + 1e-9);
    ck_assert_double_gt(top, 1.3);
    act_core_free(c);
    free(c);
}
END_TEST

START_TEST(cli_words)
{
    act_cli_action_t a;
    char err[128];
    char *goto_args[] = {"goto", "1.5", "-0.5", "90", "speed=1.2", "flags=8"};
    ck_assert_int_eq(act_cli_parse(6, goto_args, 0, 3, &a, err, sizeof err), 0);
    ck_assert_int_eq(a.a.action, XB_ROBOT_ACTION_T_ACTION_GOTO);
    ck_assert_double_eq(a.a.target_x, 1.5);
    ck_assert_double_lt(fabs(a.a.target_phi - M_PI / 2), 1e-12);
    ck_assert_double_eq(a.params[0], 1.2);
    ck_assert_double_eq(a.params[3], 8);
    char *path_args[] = {"follow-path", "0,0", "1,0", "1,1", "speed=0.8"};
    ck_assert_int_eq(act_cli_parse(5, path_args, 0, 3, &a, err, sizeof err), 0);
    ck_assert_int_eq(a.a.num_params, 10);
    ck_assert_double_eq(a.params[0], 0);
    ck_assert_double_eq(a.params[1], 0.8);
    ck_assert_double_eq(a.params[9], 1);
    char *line_args[] = {"line-defence", "-2.9,-0.3", "-2.9,0.3", "0", "ref=ball", "flags=2"};
    ck_assert_int_eq(act_cli_parse(6, line_args, 1, 0, &a, err, sizeof err), 0);
    ck_assert_double_eq(a.params[4], 2); /* LINE_DEFENCE's flags at [4] */
    ck_assert_int_eq(a.a.ref_id, -1);
    char *pass_args[] = {"pass", "4", "speed=1.5"};
    ck_assert_int_eq(act_cli_parse(3, pass_args, 1, 0, &a, err, sizeof err), 0);
    ck_assert_int_eq(a.a.ref_team, 1);
    ck_assert_int_eq(a.a.ref_id, 4);
    char *bad1[] = {"fly", "1"};
    ck_assert_int_eq(act_cli_parse(2, bad1, 0, 0, &a, err, sizeof err), -1);
    char *bad2[] = {"follow-object", "GREEN:2"};
    ck_assert_int_eq(act_cli_parse(2, bad2, 0, 0, &a, err, sizeof err), -1);
    printf("cli error: %s\n", err);
}
END_TEST

/* The phase of robot id in this frame's ACTION_STATE. */
static const char *phase_of(const act_output_t *o, int id)
{
    for (int i = 0; i < o->state.num_robots; i++)
        if (o->state.robots[i].id == id)
            return o->state.robots[i].phase_name;
    return "-";
}

static void ball_frame(act_core_t *c, xb_robot_state_t *r, double bx, double bvx, int64_t t, act_output_t *out)
{
    xb_objects_t m = {0};
    m.utime = m.predict_utime = t;
    m.frame_utime = t - 30000;
    m.num_robots = 1;
    m.robots = r;
    m.ball = (xb_ball_state_t){.valid = true, .visible = true, .x = bx, .y = 0, .vx = bvx, .moving = bvx != 0,
                               .last_touch_team = 0, .last_touch_id = 0};
    act_core_on_objects(c, &m, t, out);
}

/* A regie repeats its SHOOT every frame: after the kick the robot waits while
 * the ball runs toward the aim, and plays it again once it lies still (a
 * saved or blocked shot) instead of braking beside it for good. */
START_TEST(shoot_plays_a_stopped_ball_again)
{
    act_core_t *c = make_core();
    xb_robot_state_t r = robot(0, 0, 0.8, 0, 0); /* lined up 0.2 m behind the ball, facing the goal */
    xb_robot_action_t a = {.id = 0, .action = XB_ROBOT_ACTION_T_ACTION_SHOOT, .target_x = 3.025, .ref_team = -1,
                           .ref_id = -1};
    act_output_t out;
    int64_t t = 1000000;
    give(c, 0, &a, 1);
    ball_frame(c, &r, 1.0, 0, t, &out);
    ck_assert_str_eq(phase_of(&out, 0), "kick");
    /* kicked: the ball leaves toward the goal at 2.5 m/s */
    give(c, 0, &a, 1);
    ball_frame(c, &r, 1.2, 2.5, t += 20000, &out);
    ck_assert_str_eq(phase_of(&out, 0), "kicked");
    for (int k = 0; k < 50; k++) { /* 1 s running toward the goal: it waits */
        give(c, 0, &a, 1);
        ball_frame(c, &r, 1.25 + 0.025 * k, 1.25, t += 20000, &out);
        ck_assert_msg(!strcmp(phase_of(&out, 0), "kicked"), "frame %d: %s", k, phase_of(&out, 0));
    }
    /* saved: the ball lies still in front of the goal; 0.3 s later the robot goes for it */
    for (int k = 0; k < 20; k++) {
        give(c, 0, &a, 1);
        ball_frame(c, &r, 2.5, 0, t += 20000, &out);
    }
    ck_assert_str_eq(phase_of(&out, 0), "behind ball");
    const xb_robot_command_t *m = cmd_for(&out, 0);
    ck_assert(m != NULL);
    /* a goal: the ball lies in the net, past the aim, and the SHOOT stays done */
    ball_frame(c, &r, 1.0, 0, t += 20000, &out);
    for (int k = 0; k < 10 && strcmp(phase_of(&out, 0), "kick"); k++)
        ball_frame(c, &r, 1.0, 0, t += 20000, &out);
    ck_assert_str_eq(phase_of(&out, 0), "kick");
    ball_frame(c, &r, 1.2, 2.5, t += 20000, &out);
    ck_assert_str_eq(phase_of(&out, 0), "kicked");
    for (int k = 0; k < 30; k++)
        ball_frame(c, &r, 3.1, 0, t += 20000, &out);
    ck_assert_str_eq(phase_of(&out, 0), "kicked");
    act_core_free(c);
    free(c);
}
END_TEST

START_TEST(wedged_robot_gets_out)
{
    /* a scene of the 5v5 match (mirrored to our team 0): robot 1 stands inside
     * the ball's STOP circle (flag 4), its goal behind a wall of robots; no
     * motion to the goal is free.  It used to brake in place for ever (a STOP
     * foul); now it goes to the free point nearest the goal, frame by frame,
     * without touching anybody.  An ideal robot: does what it is told. */
    act_core_t *c = make_core();
    xb_robot_state_t rs[10] = {robot(1, 0, -2.90, -0.30, 0), robot(1, 1, 2.03, 0.29, 0), robot(1, 2, -2.22, -0.33, 0),
                               robot(1, 3, -2.22, 0.32, 0),  robot(1, 4, 2.73, -0.74, 0), robot(0, 0, 2.91, -0.30, 3.14),
                               robot(0, 1, 2.26, -0.30, -1.45), robot(0, 2, 3.32, -1.17, 2.44),
                               robot(0, 3, 2.29, 0.19, -1.56), robot(0, 4, 2.41, 0.44, -2.43)};
    const double bx = 2.274, by = -0.456, gx = 2.19, gy = 0.34;
    double p[4] = {1.2, 0, 0, 28};
    xb_robot_action_t a = {.id = 1, .action = XB_ROBOT_ACTION_T_ACTION_GOTO, .target_x = gx, .target_y = gy,
                           .target_phi = -1.47, .ref_team = -1, .ref_id = -1, .num_params = 4, .params = p};
    give(c, 0, &a, 1);
    act_output_t out;
    xb_robot_state_t *me = &rs[6];
    const double d0 = hypot(gx - me->x, gy - me->y);
    double closest = INFINITY;
    for (int k = 0; k < 100; k++) {
        xb_objects_t m = {0};
        m.utime = m.predict_utime = 1000000 + k * 20000;
        m.frame_utime = m.utime - 30000;
        m.num_robots = 10;
        m.robots = rs;
        m.ball = (xb_ball_state_t){.valid = true, .visible = true, .x = bx, .y = by, .last_touch_team = -1,
                                   .last_touch_id = -1};
        act_core_on_objects(c, &m, m.utime, &out);
        const xb_robot_command_t *cmd = cmd_for(&out, 1);
        ck_assert_ptr_nonnull(cmd);
        double vx = 0, vy = 0;
        if (cmd->level == XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY) {
            vx = cos(me->phi) * cmd->vx - sin(me->phi) * cmd->vy;
            vy = sin(me->phi) * cmd->vx + cos(me->phi) * cmd->vy;
            me->phi += cmd->omega * 0.02, me->omega = cmd->omega;
        }
        me->x += vx * 0.02, me->y += vy * 0.02, me->vx = vx, me->vy = vy;
        for (int i = 0; i < 10; i++)
            if (i != 6)
                closest = fmin(closest, hypot(rs[i].x - me->x, rs[i].y - me->y));
    }
    const double d1 = hypot(gx - me->x, gy - me->y), ball = hypot(bx - me->x, by - me->y);
    printf("wedged robot after 2 s: %.2f m nearer its goal, %.2f m from the ball (STOP: 0.5), closest robot %.3f m\n",
           d0 - d1, ball, closest);
    ck_assert_double_ge(ball, 0.45); /* the referee's STOP distance (0.5 m, 0.05 m tolerance) */
    ck_assert_double_ge(closest, 0.18);
    act_core_free(c);
    free(c);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("act_core");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, bad_input_is_refused_and_counted);
    tcase_add_test(tc, frames_are_answered);
    tcase_add_test(tc, referee_flags);
    tcase_add_test(tc, cli_words);
    tcase_add_test(tc, wedged_robot_gets_out);
    tcase_add_test(tc, shoot_plays_a_stopped_ball_again);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
