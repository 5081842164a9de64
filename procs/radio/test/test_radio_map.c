/* Unit tests: robot_command_t -> RoboCon messages (radio_map.c) and the
 * radio configuration (radio_config.c). */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "radio_config.h"
#include "radio_map.h"
#include "radio_test_util.h"

static xb_robot_command_t cmd_at(int level)
{
    xb_robot_command_t c;
    memset(&c, 0, sizeof c);
    c.id = 3;
    c.level = (int8_t)level;
    return c;
}

START_TEST(lissajous_seconds_to_ticks)
{
    xb_lissajous_t l = {.amp_x = 0.5, .amp_y = 0.25, .period_x = 2.0, .period_y = 1.0, .phase = 0.5,
                        .start_x = 0.25, .end_x = 0.75, .start_y = 0.0, .end_y = 1.0, .periods = 3, .rotation = 1.5};
    xb_lissajous_params_t p;
    ck_assert_int_eq(radio_map_lissajous(&l, &p), XB_OK);
    ck_assert_uint_eq(p.dur_x, 100); /* 2 s / 20 ms */
    ck_assert_uint_eq(p.dur_y, 50);
    ck_assert_uint_eq(p.x_min, 25);
    ck_assert_uint_eq(p.x_max, 75);
    ck_assert_uint_eq(p.y_min, 0);
    ck_assert_uint_eq(p.y_max, 50);
    ck_assert_uint_eq(p.periods, 3);
    ck_assert_float_eq_tol(p.amp_x, 0.5f, 1e-6f);
    ck_assert_float_eq_tol(p.rotation, 1.5f, 1e-6f);
    /* A period that is not a multiple of 20 ms rounds to the nearest tick. */
    l.period_x = 0.031;
    ck_assert_int_eq(radio_map_lissajous(&l, &p), XB_OK);
    ck_assert_uint_eq(p.dur_x, 2);
}
END_TEST

START_TEST(lissajous_out_of_range_refused)
{
    xb_lissajous_t ok = {.period_x = 1.0, .period_y = 1.0, .end_x = 1.0, .end_y = 1.0};
    xb_lissajous_params_t p;
    xb_lissajous_t l = ok;
    l.period_x = 0.005; /* under half a tick */
    ck_assert_int_eq(radio_map_lissajous(&l, &p), XB_ERR_RANGE);
    l = ok;
    l.period_y = 2000.0; /* beyond 65535 ticks */
    ck_assert_int_eq(radio_map_lissajous(&l, &p), XB_ERR_RANGE);
    l = ok;
    l.start_x = 0.8;
    l.end_x = 0.2;
    ck_assert_int_eq(radio_map_lissajous(&l, &p), XB_ERR_RANGE);
    l = ok;
    l.periods = -1;
    ck_assert_int_eq(radio_map_lissajous(&l, &p), XB_ERR_RANGE);
    l = ok;
    l.end_y = NAN;
    ck_assert_int_eq(radio_map_lissajous(&l, &p), XB_ERR_RANGE);
}
END_TEST

START_TEST(motion_levels_map_to_codes)
{
    static const int codes[] = {XB_CMD_STOP, XB_CMD_VOLTAGE, XB_CMD_WHEEL_SPEED, XB_CMD_WHEEL_POSITION,
                                XB_CMD_BODY_VELOCITY, XB_CMD_LOCAL_POSITION};
    for (int level = 0; level <= XB_ROBOT_COMMAND_T_LEVEL_LOCAL_POSITION; level++) {
        xb_robot_command_t c = cmd_at(level);
        c.wheel[0] = 1.25;
        c.vx = 0.5;
        c.dphi = -0.75;
        radio_want_t w;
        const char *why;
        ck_assert_int_eq(radio_map_command(&c, xb_robot_addr(1, 3), &w, &why), XB_OK);
        ck_assert_int_eq(w.motion.code, codes[level]);
        ck_assert_uint_eq(w.motion.dst, 0x13);
        ck_assert_uint_eq(w.motion.src, XB_ADDR_MASTER);
        ck_assert_int_eq(w.num_path, 0);
        ck_assert_int_eq(w.aux.code, XB_CMD_AUX);
    }
    xb_robot_command_t c = cmd_at(XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    c.vx = 0.5;
    c.vy = -0.25;
    c.omega = 2.0;
    radio_want_t w;
    const char *why;
    radio_map_command(&c, 3, &w, &why);
    ck_assert_float_eq_tol(w.motion.u.vel.vx, 0.5f, 1e-6f);
    ck_assert_float_eq_tol(w.motion.u.vel.vy, -0.25f, 1e-6f);
    ck_assert_float_eq_tol(w.motion.u.vel.omega, 2.0f, 1e-6f);
}
END_TEST

START_TEST(values_beyond_the_wire_refused)
{
    radio_want_t w;
    const char *why = NULL;
    xb_robot_command_t c = cmd_at(XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
    c.vx = 40.0; /* int16 mm/s holds +-32.767 m/s */
    ck_assert_int_eq(radio_map_command(&c, 3, &w, &why), XB_ERR_RANGE);
    ck_assert_ptr_nonnull(strstr(why, "motion"));
    c = cmd_at(XB_ROBOT_COMMAND_T_LEVEL_VOLTAGE);
    c.wheel[2] = -40.0;
    ck_assert_int_eq(radio_map_command(&c, 3, &w, &why), XB_ERR_RANGE);
    c = cmd_at(XB_ROBOT_COMMAND_T_LEVEL_NONE + 1);
    ck_assert_int_eq(radio_map_command(&c, 3, &w, &why), XB_ERR_CMD);
    c = cmd_at(XB_ROBOT_COMMAND_T_LEVEL_STOP);
    c.kick_mode = 7;
    ck_assert_int_eq(radio_map_command(&c, 3, &w, &why), XB_ERR_RANGE);
    c = cmd_at(XB_ROBOT_COMMAND_T_LEVEL_STOP);
    c.kick_speed = 9.0;
    ck_assert_int_eq(radio_map_command(&c, 3, &w, &why), XB_ERR_RANGE);
}
END_TEST

START_TEST(track_elements_and_aux)
{
    xb_track_element_t el[5];
    memset(el, 0, sizeof el);
    for (int i = 0; i < 5; i++) {
        el[i].kind = (int8_t)(i % XB_TRACK_KINDS);
        el[i].length = 0.5 + i;
        el[i].speed = 1.0;
        el[i].chain = i > 0;
    }
    xb_robot_command_t c = cmd_at(XB_ROBOT_COMMAND_T_LEVEL_TRACK);
    c.track = el;
    c.num_track = 3;
    c.kick_mode = XB_KICK_ON_BARRIER;
    c.kick_speed = 3.0;
    c.dribbler = XB_DRIBBLER_AUTO;
    c.stop_on_ball = 1;
    radio_want_t w;
    const char *why;
    ck_assert_int_eq(radio_map_command(&c, 3, &w, &why), XB_OK);
    ck_assert_int_eq(w.num_path, 3);
    for (int i = 0; i < 3; i++) {
        ck_assert_int_eq(w.path[i].code, XB_CMD_TRACK);
        ck_assert_uint_eq(w.path[i].u.track.kind, (unsigned)i);
        ck_assert_int_eq(w.path[i].u.track.chain, i > 0);
        ck_assert_float_eq_tol(w.path[i].u.track.length, 0.5f + (float)i, 1e-6f);
    }
    ck_assert_uint_eq(w.aux.u.aux.kick_mode, XB_KICK_ON_BARRIER);
    ck_assert_uint_eq(w.aux.u.aux.dribbler, XB_DRIBBLER_AUTO);
    ck_assert(w.aux.u.aux.stop_on_ball);
    c.num_track = 5; /* more than one burst can tag apart */
    ck_assert_int_eq(radio_map_command(&c, 3, &w, &why), XB_ERR_RANGE);
    c.num_track = 0;
    ck_assert_int_eq(radio_map_command(&c, 3, &w, &why), XB_ERR_RANGE);
    c.num_track = 1;
    el[0].kind = XB_TRACK_KINDS;
    ck_assert_int_eq(radio_map_command(&c, 3, &w, &why), XB_ERR_PARAM);
}
END_TEST

static char *write_tmp(const char *text)
{
    static char path[64];
    snprintf(path, sizeof path, "/tmp/radio-cfg-XXXXXX");
    int fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    ck_assert_int_eq(write(fd, text, strlen(text)), (ssize_t)strlen(text));
    close(fd);
    return path;
}

START_TEST(config_shipped_files_load)
{
    radio_config_t c;
    char err[512], path[1024];
    snprintf(path, sizeof path, "%s/radio-test.cfg", XB_SOURCE_CONFIG_DIR);
    ck_assert_msg(radio_config_load(path, &c, err, sizeof err) == 0, "%s", err);
    ck_assert_int_eq(c.num_owners, 3);
    const radio_owner_t *o = radio_owner_find(&c, "COMMANDS_YELLOW_B");
    ck_assert_ptr_nonnull(o);
    ck_assert_int_eq(o->team, 0);
    ck_assert_uint_eq(o->ids, 0x18);
    ck_assert(c.ack_all);
    snprintf(path, sizeof path, "%s/radio.cfg", XB_SOURCE_CONFIG_DIR);
    ck_assert_msg(radio_config_load(path, &c, err, sizeof err) == 0, "%s", err);
    ck_assert_uint_eq(radio_owner_find(&c, "COMMANDS_BLUE")->ids, 0xFFFF);
    ck_assert_ptr_null(radio_owner_find(&c, "COMMANDS_RED"));
}
END_TEST

START_TEST(config_errors_name_the_problem)
{
    radio_config_t c;
    char err[512];
    const char *overlap = "radio: { channels = ("
                          "{ channel = \"A\"; team = \"BLUE\"; ids = [1, 2]; },"
                          "{ channel = \"B\"; team = \"BLUE\"; ids = [2, 3]; }); };";
    char *p = write_tmp(overlap);
    ck_assert_int_eq(radio_config_load(p, &c, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "both claim"));
    unlink(p);
    p = write_tmp("radio: { channels = ({ channel = \"A\"; team = \"RED\"; ids = [1]; }); };");
    ck_assert_int_eq(radio_config_load(p, &c, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "radio.channels[0]"));
    unlink(p);
    p = write_tmp("radio: { cycle = \"fast\"; channels = ({ channel = \"A\"; team = \"BLUE\"; ids = [1]; }); };");
    ck_assert_int_eq(radio_config_load(p, &c, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "radio.cycle"));
    unlink(p);
    ck_assert_int_eq(radio_config_load("/nonexistent/radio.cfg", &c, err, sizeof err), -1);
    ck_assert_ptr_nonnull(strstr(err, "/nonexistent/radio.cfg"));
    /* Same ids on different teams are different robots. */
    radio_config_defaults(&c);
    ck_assert_int_eq(radio_config_add_owner(&c, "Y", 0, 0xFFFF, err, sizeof err), 0);
    ck_assert_int_eq(radio_config_add_owner(&c, "B", 1, 0xFFFF, err, sizeof err), 0);
}
END_TEST

int main(void)
{
    const TTest *tests[] = {
        lissajous_seconds_to_ticks,
        lissajous_out_of_range_refused,
        motion_levels_map_to_codes,
        values_beyond_the_wire_refused,
        track_elements_and_aux,
        config_shipped_files_load,
        config_errors_name_the_problem,
        NULL,
    };
    return rt_run_tests("radio_map", NULL, NULL, tests);
}
