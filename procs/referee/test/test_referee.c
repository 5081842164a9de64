/* The referee on scripted situations: every rule it enforces is triggered once,
 * through the same entry points the process uses (OBJECTS frames, contacts,
 * a person's commands). */
#include <math.h>
#include <string.h>

#include "referee.h"
#include "xb_check.h"
#include "xb_field.h"

#define FRAME_US 20000
#define T0 1700000000000000LL

typedef struct {
    xb_objects_t o;
    xb_robot_state_t robots[8];
    int64_t t;
} scene_t;

static xb_field_params_t field_2008(void)
{
    xb_field_params_t f = {.length = 6.05, .width = 4.05, .goal_width = 0.7, .goal_depth = 0.18,
                           .center_circle_radius = 0.5, .defense_radius = 0.5, .defense_stretch = 0.35,
                           .ball_radius = 0.0215};
    return f;
}

static void scene_init(scene_t *s)
{
    memset(s, 0, sizeof *s);
    s->t = T0;
    /* yellow defends -x (blue on the positive half), both keepers id 0 */
    double pos[4][3] = {{0, 0, -2.8}, {0, 1, -1.0}, {1, 0, 2.8}, {1, 1, 1.0}};
    for (int i = 0; i < 4; i++) {
        s->robots[i] = (xb_robot_state_t){.team = (int8_t)pos[i][0], .id = (int8_t)pos[i][1], .x = pos[i][2],
                                          .track_state = XB_ROBOT_STATE_T_TRACK_CONFIRMED};
    }
    s->o.num_robots = 4;
    s->o.robots = s->robots;
    s->o.ball = (xb_ball_state_t){.valid = true, .visible = true, .last_touch_team = -1, .last_touch_id = -1};
}

static xb_robot_state_t *robot(scene_t *s, int team, int id)
{
    for (int i = 0; i < s->o.num_robots; i++)
        if (s->robots[i].team == team && s->robots[i].id == id)
            return &s->robots[i];
    ck_abort_msg("no robot %d/%d", team, id);
    return NULL;
}

static void frames(referee_t *r, scene_t *s, double seconds)
{
    int n = (int)lround(seconds * 1e6 / FRAME_US);
    for (int i = 0; i < n; i++) {
        s->t += FRAME_US;
        s->o.frame_utime = s->o.utime = s->t;
        /* moving things move */
        for (int k = 0; k < s->o.num_robots; k++) {
            s->robots[k].x += s->robots[k].vx * FRAME_US / 1e6;
            s->robots[k].y += s->robots[k].vy * FRAME_US / 1e6;
        }
        s->o.ball.x += s->o.ball.vx * FRAME_US / 1e6;
        s->o.ball.y += s->o.ball.vy * FRAME_US / 1e6;
        referee_frame(r, &s->o);
        s->o.ball.kicked = false;
    }
}

static void setup(referee_t *r, scene_t *s, referee_config_t *cfg_out)
{
    xb_field_params_t f = field_2008();
    referee_config_t cfg;
    referee_config_default(&cfg, &f);
    cfg.half_s = 60;
    cfg.break_s = 5;
    if (cfg_out)
        *cfg_out = cfg;
    referee_init(r, &cfg);
    scene_init(s);
}

/* From the start to the ball in play after the first kick-off (yellow). */
static void start_play(referee_t *r, scene_t *s)
{
    frames(r, s, 1.1);
    ck_assert_int_eq(r->command, XB_REFEREE_T_COMMAND_STOP);
    ck_assert_int_eq(r->next_command, XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_YELLOW);
    frames(r, s, 2.1);
    ck_assert_int_eq(r->command, XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_YELLOW);
    frames(r, s, 1.1);
    ck_assert_int_eq(r->command, XB_REFEREE_T_COMMAND_NORMAL_START);
    ck_assert_int_eq(r->stage, XB_REFEREE_T_STAGE_NORMAL_FIRST_HALF);
    ck_assert(!r->in_play);
    /* yellow 1 kicks off */
    robot(s, 0, 1)->x = -0.11;
    s->o.ball.vx = 1.0;
    s->o.ball.kicked = true;
    s->o.ball.kick_utime = s->t;
    s->o.ball.kick_speed = 1.0;
    s->o.ball.last_touch_team = 0, s->o.ball.last_touch_id = 1;
    frames(r, s, 0.1);
    ck_assert(r->in_play);
    s->o.ball.vx = 0;
    robot(s, 0, 1)->x = -1.0;
}

START_TEST(kickoff_sequence_and_match_time)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_HALT);
    start_play(&r, &s);
    int64_t before = r.match_us;
    frames(&r, &s, 2.0);
    ck_assert_int_eq(r.match_us - before, 2000000);
    ck_assert_int_eq(r.touch_team, 0);
}
END_TEST

START_TEST(goal_scores_and_gives_kickoff_to_the_other_team)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    s.o.ball.x = 3.025 + 0.05, s.o.ball.y = 0.1; /* into blue's goal at +x */
    frames(&r, &s, 0.02);
    ck_assert_int_eq(r.score[0], 1);
    ck_assert_int_eq(r.score[1], 0);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_STOP);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_BLUE);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_GOAL);
    ck_assert_int_eq(r.event_team, 0);
    ck_assert(r.designated_valid && r.dx == 0 && r.dy == 0);
    /* the ball is in the goal: the simulator is asked to put it on the centre spot */
    frames(&r, &s, 0.02);
    ck_assert(r.place_ball);
    ck_assert_double_eq_tol(r.place_x, 0, 1e-9);
    s.o.ball.x = 0, s.o.ball.y = 0;
    frames(&r, &s, 2.1);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_BLUE);
}
END_TEST

START_TEST(ball_over_touch_line_free_kick_for_the_other_team)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s); /* yellow 1 touched last */
    s.o.ball.x = 1.0, s.o.ball.y = -2.025 - 0.03;
    frames(&r, &s, 0.02);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_BALL_LEFT_TOUCH_LINE);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_DIRECT_FREE_BLUE);
    ck_assert_double_eq_tol(r.dx, 1.0, 1e-9);
    ck_assert_double_eq_tol(r.dy, -(2.025 - 0.2), 1e-9);
    ck_assert_int_eq(r.fouls[0] + r.fouls[1], 0);
    /* placement, robots clear: the free kick is given, then taken */
    s.o.ball.x = r.dx, s.o.ball.y = r.dy;
    frames(&r, &s, 2.1);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_DIRECT_FREE_BLUE);
    ck_assert(!r.in_play);
    ck_assert(r.action_left_us <= 10000000 && r.action_left_us > 9800000);
    s.o.ball.y += 0.06;
    frames(&r, &s, 0.02);
    ck_assert(r.in_play);
}
END_TEST

START_TEST(ball_over_goal_line_corner_or_goal_kick)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    /* yellow (attacking +x) touched last: goal kick for blue */
    s.o.ball.x = 3.025 + 0.05, s.o.ball.y = 1.0;
    frames(&r, &s, 0.02);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_BALL_LEFT_GOAL_LINE);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_DIRECT_FREE_BLUE);
    ck_assert_double_eq_tol(r.dx, 3.025 - 0.5, 1e-9);
    /* blue (the defender) touches last: corner for yellow */
    referee_manual(&r, "force-start", (char[80]){0}, 80);
    s.o.ball.x = 2.9, s.o.ball.y = -1.0;
    robot(&s, 1, 1)->x = 2.9 + 0.1, robot(&s, 1, 1)->y = -1.0;
    frames(&r, &s, 0.02);
    robot(&s, 1, 1)->x = 1.0, robot(&s, 1, 1)->y = 0;
    s.o.ball.x = 3.1;
    frames(&r, &s, 0.02);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_DIRECT_FREE_YELLOW);
    ck_assert_double_eq_tol(r.dx, 3.025 - 0.2, 1e-9);
    ck_assert_double_eq_tol(r.dy, -(2.025 - 0.2), 1e-9);
}
END_TEST

START_TEST(ball_too_fast_is_a_foul_of_the_kicker)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    s.o.ball.x = -0.5, s.o.ball.y = 0.3;
    robot(&s, 0, 1)->x = -0.6, robot(&s, 0, 1)->y = 0.3;
    frames(&r, &s, 0.02);
    s.o.ball.vx = 7.0;
    s.o.ball.kicked = true, s.o.ball.kick_utime = s.t + FRAME_US, s.o.ball.kick_speed = 7.0;
    frames(&r, &s, 0.02);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_BALL_TOO_FAST);
    ck_assert_int_eq(r.event_team, 0);
    ck_assert_int_eq(r.fouls[0], 1);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_DIRECT_FREE_BLUE);
    ck_assert_double_eq_tol(r.dx, -0.5, 0.01);
}
END_TEST

START_TEST(crash_from_contacts_faster_robot_at_fault)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    xb_robot_state_t *y = robot(&s, 0, 1), *b = robot(&s, 1, 1);
    y->x = 0.5, y->y = 1.0, y->vx = 2.0;
    b->x = 0.68, b->y = 1.0, b->vx = 0;
    frames(&r, &s, 0.0); /* positions only through the next frame */
    s.t += FRAME_US, s.o.frame_utime = s.t;
    referee_frame(&r, &s.o);
    /* below the limit: nothing */
    referee_contact(&r, 0, 1, 1, 1, 1.4, 0.59, 1.0);
    ck_assert(r.in_play);
    referee_contact(&r, 0, 1, 1, 1, 2.0, 0.59, 1.0);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_BOT_CRASH);
    ck_assert_int_eq(r.event_team, 0);
    ck_assert_int_eq(r.event_robot, 1);
    ck_assert_int_eq(r.fouls[0], 1);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_DIRECT_FREE_BLUE);
    /* both as fast: drawn, both fouled, no free kick */
    referee_manual(&r, "force-start", (char[80]){0}, 80);
    b->vx = -2.0;
    s.t += FRAME_US, s.o.frame_utime = s.t;
    referee_frame(&r, &s.o);
    referee_contact(&r, 0, 1, 1, 1, 4.0, 0.59, 1.0);
    ck_assert_int_eq(r.fouls[0], 2);
    ck_assert_int_eq(r.fouls[1], 1);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_FORCE_START);
}
END_TEST

START_TEST(crash_found_in_objects)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    xb_robot_state_t *y = robot(&s, 0, 1), *b = robot(&s, 1, 1);
    y->x = 0.0, y->y = 1.0, y->vx = 0.0;
    b->x = 0.5, b->y = 1.0, b->vx = -2.5;   /* blue drives into the standing yellow */
    frames(&r, &s, 0.24);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_BOT_CRASH);
    ck_assert_int_eq(r.event_team, 1);
    ck_assert_int_eq(r.fouls[1], 1);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_DIRECT_FREE_YELLOW);
}
END_TEST

START_TEST(attacker_in_defence_area)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    /* yellow 1 at the ball inside blue's area (+x) */
    s.o.ball.x = 2.75, s.o.ball.y = 0.0;
    robot(&s, 0, 1)->x = 2.64, robot(&s, 0, 1)->y = 0.0;
    frames(&r, &s, 0.02);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_KEEPER_AREA);
    ck_assert_int_eq(r.event_team, 0);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_DIRECT_FREE_BLUE);
    /* the free kick spot is outside the area */
    ck_assert(xb_field_defense_distance(&r.cfg.field, 1, r.dx, r.dy) >= 0.3 - 1e-6);
}
END_TEST

START_TEST(defender_in_own_area_gives_a_penalty_but_the_keeper_may)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    /* the blue keeper (id 0) at the ball in its area: fine */
    s.o.ball.x = 2.75, s.o.ball.y = 0.1;
    robot(&s, 1, 0)->x = 2.86, robot(&s, 1, 0)->y = 0.1;
    frames(&r, &s, 0.1);
    ck_assert(r.in_play);
    s.o.ball.x += 0.1;  /* progress */
    robot(&s, 1, 0)->x = 2.8, robot(&s, 1, 0)->y = 0.6;
    /* blue 1 (a defender) at the ball inside the area */
    robot(&s, 1, 1)->x = 2.95, robot(&s, 1, 1)->y = 0.1;
    frames(&r, &s, 0.02);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_DEFENDER_IN_AREA);
    ck_assert_int_eq(r.event_team, 1);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_PREPARE_PENALTY_YELLOW);
    ck_assert_double_eq_tol(r.dx, 3.025 - 0.75, 1e-9);
    /* ball on the mark, everyone but the kicker behind it: prepare, then start */
    s.o.ball.x = r.dx, s.o.ball.y = 0;
    for (int i = 0; i < s.o.num_robots; i++)
        if (!(s.robots[i].team == 1 && s.robots[i].id == 0))
            s.robots[i].x = s.robots[i].team == 0 && s.robots[i].id == 1 ? r.dx - 0.6 : 1.0, s.robots[i].y = 1.0;
    robot(&s, 1, 0)->x = 3.0, robot(&s, 1, 0)->y = 0;
    frames(&r, &s, 2.1);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_PREPARE_PENALTY_YELLOW);
    frames(&r, &s, 1.1);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_NORMAL_START);
    ck_assert_int_eq(r.restart_kind, XB_REFEREE_T_COMMAND_PREPARE_PENALTY_YELLOW);
}
END_TEST

START_TEST(no_progress_stops_then_force_start)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    s.o.ball.x = 0.5, s.o.ball.y = 0.5;
    frames(&r, &s, 9.8);
    ck_assert(r.in_play);
    frames(&r, &s, 0.4);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_NO_PROGRESS);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_STOP);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_FORCE_START);
    frames(&r, &s, 2.1);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_FORCE_START);
    ck_assert(r.in_play);
}
END_TEST

START_TEST(stop_distance_and_speed_fouls_once_per_robot)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    referee_manual(&r, "stop", (char[80]){0}, 80);
    s.o.ball.x = 1.0, s.o.ball.y = 1.0;
    xb_robot_state_t *y = robot(&s, 0, 1), *b = robot(&s, 1, 1);
    y->x = 1.3, y->y = 1.0;             /* 0.3 m from the ball */
    frames(&r, &s, 1.9);                /* within the grace time: no foul */
    ck_assert_int_eq(r.fouls[0], 0);
    frames(&r, &s, 0.3);                /* the breach lasts 0.1 s: a foul */
    ck_assert_int_eq(r.fouls[0], 1);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_STOP_TOO_CLOSE);
    frames(&r, &s, 1.0);
    ck_assert_int_eq(r.fouls[0], 1);    /* still there: the same foul */
    /* one frame of a vision glitch is no foul */
    b->x = -1.0, b->y = -1.5, b->vx = 20.0;
    frames(&r, &s, 0.02);
    b->vx = 0;
    frames(&r, &s, 0.04);
    ck_assert_int_eq(r.fouls[1], 0);
    b->vx = 2.0;
    frames(&r, &s, 0.14);
    ck_assert_int_eq(r.fouls[1], 1);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_STOP_TOO_FAST);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_STOP);   /* counted, play stays stopped */
    ck_assert_int_eq(r.next_command, -1);                     /* a person's STOP waits for the person */
}
END_TEST

START_TEST(motion_in_halt_is_counted)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    referee_manual(&r, "halt", (char[80]){0}, 80);
    robot(&s, 1, 1)->vy = 0.5;
    frames(&r, &s, 1.0);
    ck_assert_int_eq(r.fouls[1], 0); /* grace */
    int64_t m = r.match_us;
    frames(&r, &s, 1.2);
    ck_assert_int_eq(r.fouls[1], 1);
    ck_assert_int_eq(r.match_us, m); /* the clock stands in HALT */
    robot(&s, 1, 1)->vy = 0;
    char err[120];
    ck_assert_int_eq(referee_manual(&r, "resume", err, sizeof err), 0);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_FORCE_START);
    ck_assert(r.in_play);
}
END_TEST

START_TEST(restart_not_taken_in_time_force_start)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    char err[120];
    ck_assert_int_eq(referee_manual(&r, "free blue 1.0 -1.0", err, sizeof err), 0);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_DIRECT_FREE_BLUE);
    s.o.ball.x = 1.0, s.o.ball.y = -1.0;
    frames(&r, &s, 2.1);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_DIRECT_FREE_BLUE);
    frames(&r, &s, 9.8);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_DIRECT_FREE_BLUE);
    frames(&r, &s, 0.3);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_FORCE_START);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_RESTART_TIMEOUT);
}
END_TEST

START_TEST(defender_too_close_at_a_free_kick)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    referee_manual(&r, "free blue 1.0 -1.0", (char[80]){0}, 80);
    s.o.ball.x = 1.0, s.o.ball.y = -1.0;
    frames(&r, &s, 2.1);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_DIRECT_FREE_BLUE);
    robot(&s, 0, 1)->x = 1.2, robot(&s, 0, 1)->y = -1.0; /* yellow 0.2 m from the ball */
    frames(&r, &s, 2.1);
    ck_assert_int_eq(r.fouls[0], 1);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_STOP_TOO_CLOSE);
}
END_TEST

/* Seconds of play with the ball moving each second (no no-progress stops). */
static void play_with_progress(referee_t *r, scene_t *s, int seconds)
{
    for (int i = 0; i < seconds; i++) {
        s->o.ball.x = (i % 2) ? 0.3 : -0.3;
        frames(r, s, 1.0);
    }
}

START_TEST(halves_break_and_end)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    play_with_progress(&r, &s, 61);
    ck_assert_int_eq(r.stage, XB_REFEREE_T_STAGE_NORMAL_HALF_TIME);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_STOP);
    frames(&r, &s, 5.1);
    ck_assert_int_eq(r.stage, XB_REFEREE_T_STAGE_NORMAL_SECOND_HALF_PRE);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_BLUE);
    s.o.ball.x = 0, s.o.ball.y = 0;
    frames(&r, &s, 3.3);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_NORMAL_START);
    ck_assert_int_eq(r.stage, XB_REFEREE_T_STAGE_NORMAL_SECOND_HALF);
    play_with_progress(&r, &s, 61);
    ck_assert_int_eq(r.stage, XB_REFEREE_T_STAGE_POST_GAME);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_HALT);
    ck_assert_int_eq(r.match_us / 1000000, 120);
}
END_TEST

START_TEST(ball_placement_by_the_team)
{
    referee_t r;
    scene_t s;
    referee_config_t cfg;
    setup(&r, &s, &cfg);
    cfg.placement_by_team = true;
    referee_init(&r, &cfg);
    start_play(&r, &s);
    s.o.ball.x = 1.0, s.o.ball.y = -2.1; /* out, yellow touched last */
    frames(&r, &s, 0.04);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_BALL_PLACEMENT_BLUE);
    ck_assert(!r.place_ball);
    /* blue carries it to the spot and leaves it */
    s.o.ball.x = r.dx + 0.05, s.o.ball.y = r.dy;
    robot(&s, 1, 1)->x = r.dx + 0.16, robot(&s, 1, 1)->y = r.dy;
    frames(&r, &s, 0.1);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_BALL_PLACEMENT_BLUE); /* still at the ball */
    robot(&s, 1, 1)->x = r.dx + 0.6;
    frames(&r, &s, 0.04);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_STOP);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_PLACEMENT_DONE);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_DIRECT_FREE_BLUE);
    /* a placement that does not happen: foul and the simulator places it */
    referee_manual(&r, "place yellow -1.0 1.0", (char[80]){0}, 80);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_BALL_PLACEMENT_YELLOW);
    frames(&r, &s, 30.1);
    ck_assert_int_eq(r.event, XB_REFEREE_T_EVENT_RESTART_TIMEOUT);
    ck_assert_int_eq(r.fouls[0], 1);
    ck_assert(r.place_ball);
    ck_assert_double_eq_tol(r.place_x, -1.0, 1e-9);
    /* the simulator places it from now on: no second BALL_PLACEMENT for the team */
    r.place_ball = false;
    frames(&r, &s, 1.1);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_STOP);
    ck_assert(r.place_ball);
    /* nobody places it (a simulator without SIM_CONTROL): after stop_max the restart goes on */
    frames(&r, &s, 9.0);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_DIRECT_FREE_YELLOW);
}
END_TEST

START_TEST(unplaced_ball_goes_to_the_team)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    s.o.ball.x = 1.0, s.o.ball.y = -2.1; /* out; the simulator never places it */
    frames(&r, &s, 9.9);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_STOP);
    frames(&r, &s, 0.2);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_BALL_PLACEMENT_BLUE);
}
END_TEST

START_TEST(manual_commands_and_errors)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    char err[200];
    ck_assert_int_eq(referee_manual(&r, "halt", err, sizeof err), 0);
    frames(&r, &s, 3.0);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_HALT); /* no automatic start while a person holds it */
    ck_assert_int_eq(referee_manual(&r, "resume", err, sizeof err), 0);
    frames(&r, &s, 1.1);
    ck_assert_int_eq(r.command, XB_REFEREE_T_COMMAND_STOP);
    ck_assert_int_eq(referee_manual(&r, "kickoff blue", err, sizeof err), 0);
    ck_assert_int_eq(r.next_command, XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_BLUE);
    ck_assert_int_eq(referee_manual(&r, "penalty yellow", err, sizeof err), 0);
    ck_assert_double_eq_tol(r.dx, 3.025 - 0.75, 1e-9);
    ck_assert_int_eq(referee_manual(&r, "goal blue", err, sizeof err), 0);
    ck_assert_int_eq(r.score[1], 1);
    int counter = r.counter;
    ck_assert_int_eq(referee_manual(&r, "jump", err, sizeof err), -1);
    ck_assert_int_eq(referee_manual(&r, "free green", err, sizeof err), -1);
    ck_assert_int_eq(referee_manual(&r, "place blue 1.0 nan", err, sizeof err), -1);
    ck_assert_int_eq(referee_manual(&r, "place blue 1.0", err, sizeof err), -1);
    ck_assert_int_eq(referee_manual(&r, "resume", err, sizeof err), -1);
    ck_assert_int_eq(referee_manual(&r, "", err, sizeof err), -1);
    ck_assert_int_eq(r.counter, counter);
}
END_TEST

START_TEST(message_and_bad_values)
{
    referee_t r;
    scene_t s;
    setup(&r, &s, NULL);
    start_play(&r, &s);
    s.robots[3].x = NAN;
    s.o.ball.vx = INFINITY;
    s.t += FRAME_US, s.o.frame_utime = s.t;
    ck_assert_int_eq(referee_frame(&r, &s.o), 2);
    ck_assert(!r.ball_valid);
    s.robots[3].x = 1.0, s.o.ball.vx = 0;
    xb_referee_t m;
    xb_referee_team_t teams[2];
    referee_message(&r, &m, teams);
    ck_assert_int_eq(m.stage, XB_REFEREE_T_STAGE_NORMAL_FIRST_HALF);
    ck_assert_int_eq(m.command, XB_REFEREE_T_COMMAND_NORMAL_START);
    ck_assert_str_eq(m.yellow.name, "YELLOW");
    ck_assert(m.blue_on_positive_half);
    ck_assert_int_eq(m.command_counter, r.counter);
    ck_assert(m.stage_time_left < 60000000 && m.stage_time_left > 59000000);
    /* an older frame changes nothing */
    int64_t now = r.now;
    s.o.frame_utime = s.t - 10 * FRAME_US;
    referee_frame(&r, &s.o);
    ck_assert_int_eq(r.now, now);
}
END_TEST

START_TEST(field_geometry)
{
    xb_field_params_t f = field_2008();
    ck_assert_double_eq_tol(xb_field_defense_distance(&f, 1, 3.025 - 0.5, 0), 0, 1e-9);
    ck_assert_double_eq_tol(xb_field_defense_distance(&f, 1, 3.025 - 0.3, 0.175 + 0.4), hypot(0.3, 0.4) - 0.5, 1e-9);
    ck_assert(xb_field_defense_distance(&f, -1, -2.9, 0.1) < 0);
    ck_assert(xb_field_defense_distance(&f, 1, -2.9, 0.1) > 5);
    f.defense_rect = 1, f.defense_radius = 1.0, f.defense_stretch = 2.0, f.length = 9;
    ck_assert_double_eq_tol(xb_field_defense_distance(&f, 1, 4.5 - 1.5, 0), 0.5, 1e-9);
    ck_assert_double_eq_tol(xb_field_defense_distance(&f, 1, 4.5 - 0.5, 0.9), -0.1, 1e-9);
    double x = 4.3, y = 0.2;
    xb_field_restart_spot(&f, 0.2, 0.3, &x, &y);
    ck_assert(xb_field_defense_distance(&f, 1, x, y) >= 0.3 - 1e-6);
    ck_assert(xb_field_inside(&f, x, y, 0.2 - 1e-9));
    ck_assert(xb_field_in_goal(&f, 1, 4.6, 0.1));
    ck_assert(!xb_field_in_goal(&f, 1, 4.6, 0.6));
}
END_TEST

int main(void)
{
    Suite *s = suite_create("referee");
    TCase *tc = tcase_create("rules");
    tcase_add_test(tc, kickoff_sequence_and_match_time);
    tcase_add_test(tc, goal_scores_and_gives_kickoff_to_the_other_team);
    tcase_add_test(tc, ball_over_touch_line_free_kick_for_the_other_team);
    tcase_add_test(tc, ball_over_goal_line_corner_or_goal_kick);
    tcase_add_test(tc, ball_too_fast_is_a_foul_of_the_kicker);
    tcase_add_test(tc, crash_from_contacts_faster_robot_at_fault);
    tcase_add_test(tc, crash_found_in_objects);
    tcase_add_test(tc, attacker_in_defence_area);
    tcase_add_test(tc, defender_in_own_area_gives_a_penalty_but_the_keeper_may);
    tcase_add_test(tc, no_progress_stops_then_force_start);
    tcase_add_test(tc, stop_distance_and_speed_fouls_once_per_robot);
    tcase_add_test(tc, motion_in_halt_is_counted);
    tcase_add_test(tc, restart_not_taken_in_time_force_start);
    tcase_add_test(tc, defender_too_close_at_a_free_kick);
    tcase_add_test(tc, halves_break_and_end);
    tcase_add_test(tc, ball_placement_by_the_team);
    tcase_add_test(tc, unplaced_ball_goes_to_the_team);
    tcase_add_test(tc, manual_commands_and_errors);
    tcase_add_test(tc, message_and_bad_values);
    tcase_add_test(tc, field_geometry);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
