/* The regie engine: expressions, the Hungarian method against brute force,
 * play files (and their errors), game states, play choice, role assignment
 * with hysteresis, the STOP/HALT flags, the ping-pong cascade of Tab. 4.6,
 * the strategy agent, pinning, and the frames of the two teams. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "aim.h"
#include "hungarian.h"
#include "regie.h"
#include "xb_check.h"
#include "xb_robot_action_t.h"

#define T0 1700000000000000LL
#define CONFIG XB_SOURCE_CONFIG_DIR

static double eval(const char *text)
{
    expr_t e;
    char err[200];
    double vals[V_COUNT] = {0};
    vals[V_ball_x] = 1.5, vals[V_ball_y] = -0.5, vals[V_hl] = 3.025;
    ck_assert_msg(expr_compile(&e, text, &regie_vars, err, sizeof err) == 0, "%s: %s", text, err);
    double v = expr_eval(&e, vals);
    expr_free(&e);
    return v;
}

START_TEST(expressions)
{
    ck_assert_double_eq_tol(eval("1 + 2 * 3"), 7, 1e-12);
    ck_assert_double_eq_tol(eval("(1 + 2) * 3 - -1"), 10, 1e-12);
    ck_assert_double_eq(eval("ball_x > 1 && ball_y < 0"), 1);
    ck_assert_double_eq(eval("ball_x > 2 || !(ball_y < 0)"), 0);
    ck_assert_double_eq_tol(eval("ball_x >= 1.5 ? hl : -hl"), 3.025, 1e-12);
    ck_assert_double_eq_tol(eval("clamp(ball_y * 10, -1, 1) + max(2, 3) + min(2, 3) + abs(-4)"), 8, 1e-12);
    ck_assert_double_eq_tol(eval("hypot(3, 4) + sqrt(9) + sign(-2) + atan2(1, 0)"), 7 + M_PI / 2, 1e-12);
    ck_assert_double_eq(eval("1 / 0"), 0);
    ck_assert_double_eq(eval("(2 <= 2) == 1"), 1);
    ck_assert_double_eq_tol(eval("pi"), M_PI, 1e-15);
    expr_t e;
    char err[200];
    const char *bad[] = {"ball_z", "2 <= 2 == 1", "1 +", "max(1)", "(1", "1 2", "foo(1)", "1 $ 2", ""};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        ck_assert_msg(expr_compile(&e, bad[i], &regie_vars, err, sizeof err) == -1, "'%s' compiled", bad[i]);
    expr_compile(&e, "ball_x + ball_z", &regie_vars, err, sizeof err);
    ck_assert_msg(strstr(err, "unknown name at column 10"), "%s", err);
}
END_TEST

static double brute(int n, int m, const double *c, int row, bool *used)
{
    if (row == n)
        return 0;
    double best = INFINITY;
    for (int j = 0; j < m; j++)
        if (!used[j]) {
            used[j] = true;
            best = fmin(best, c[row * m + j] + brute(n, m, c, row + 1, used));
            used[j] = false;
        }
    return best;
}

START_TEST(hungarian_matches_brute_force)
{
    srand(7);
    for (int trial = 0; trial < 300; trial++) {
        int m = 1 + rand() % 7, n = 1 + rand() % m;
        double c[64];
        for (int i = 0; i < n * m; i++)
            c[i] = (rand() % 1000) / 100.0 - (trial % 3 == 0 ? 5 : 0);
        int col[16];
        double total = hungarian_solve(n, m, c, col);
        bool used[16] = {false};
        double sum = 0;
        for (int i = 0; i < n; i++) {
            ck_assert(col[i] >= 0 && col[i] < m && !used[col[i]]);
            used[col[i]] = true;
            sum += c[i * m + col[i]];
        }
        bool u2[16] = {false};
        ck_assert_double_eq_tol(total, sum, 1e-9);
        ck_assert_double_eq_tol(total, brute(n, m, c, 0, u2), 1e-9);
    }
}
END_TEST

/* ---- a scene for the engine ---- */

typedef struct {
    xb_objects_t o;
    xb_robot_state_t r[32];
    xb_referee_t ref;
    int64_t t;
} world_t;

static void world_init(world_t *w)
{
    memset(w, 0, sizeof *w);
    w->t = T0;
    w->o.robots = w->r;
    w->o.ball = (xb_ball_state_t){.valid = true, .visible = true, .last_touch_team = -1, .last_touch_id = -1};
    w->ref.stage = XB_REFEREE_T_STAGE_NORMAL_FIRST_HALF;
    w->ref.stage_time_left = 200000000;
    w->ref.command = XB_REFEREE_T_COMMAND_FORCE_START;
    w->ref.blue_on_positive_half = true;
    w->ref.yellow.name = w->ref.blue.name = (char *)"";
    w->ref.reason = (char *)"";
    w->ref.next_command = -1;
}

static void add_robot(world_t *w, int team, int id, double x, double y)
{
    w->r[w->o.num_robots++] = (xb_robot_state_t){.team = (int8_t)team, .id = (int8_t)id, .x = x, .y = y,
                                                 .track_state = XB_ROBOT_STATE_T_TRACK_CONFIRMED};
}

static void step(regie_t *g, world_t *w, int frames)
{
    for (int i = 0; i < frames; i++) {
        w->t += 20000;
        w->o.frame_utime = w->o.utime = w->t;
        regie_referee(g, &w->ref);
        regie_frame(g, &w->o);
    }
}

static void command(world_t *w, int c)
{
    w->ref.command = (int8_t)c;
    w->ref.command_counter++;
}

static xb_field_params_t field_2008(void)
{
    return (xb_field_params_t){.length = 6.05, .width = 4.05, .goal_width = 0.7, .goal_depth = 0.18,
                               .center_circle_radius = 0.5, .defense_radius = 0.5, .defense_stretch = 0.35,
                               .ball_radius = 0.0215};
}

static team_config_t *load_team(const char *name)
{
    static team_config_t t[2];
    static int next;
    team_config_t *c = &t[next++ % 2];
    char path[600], err[400];
    snprintf(path, sizeof path, "%s/teams/%s.cfg", CONFIG, name);
    ck_assert_msg(team_config_load(c, path, err, sizeof err) == 0, "%s", err);
    return c;
}

static const xb_robot_action_t *action_of(const regie_t *g, int id)
{
    for (int i = 0; i < g->num_actions; i++)
        if (g->actions[i].id == id)
            return &g->actions[i];
    ck_abort_msg("no action for robot %d", id);
    return NULL;
}

static const char *role_of(const regie_t *g, int id)
{
    for (int i = 0; i < g->num_roles; i++)
        if (g->roles[i].id == id)
            return g->roles[i].role;
    return "";
}

static const char *play_of(const regie_t *g) { return g->play >= 0 ? g->cfg->book.plays[g->play].name : "none"; }

static int flags_of(const xb_robot_action_t *a)
{
    int idx = a->action == XB_ROBOT_ACTION_T_ACTION_LINE_DEFENCE ? 4
              : (a->action == XB_ROBOT_ACTION_T_ACTION_FIND_SPACE || a->action == XB_ROBOT_ACTION_T_ACTION_FETCH_BALL) ? 5
                                                                                                                  : 3;
    return idx < a->num_params ? (int)a->params[idx] : 0;
}


/* A regie of `team` with the team file `file` on the 2008 field. */
static regie_t *new_regie(const char *file, int team, team_config_t **t)
{
    *t = load_team(file);
    xb_field_params_t f = field_2008();
    regie_t *g = calloc(1, sizeof *g);
    regie_init(g, *t, &f, 0.09, team);
    return g;
}

static void end_regie(regie_t *g, team_config_t *t)
{
    free(g);
    team_config_free(t);
}

/* Five robots a side in their own halves. */
static void five_a_side(world_t *w)
{
    for (int i = 0; i < 5; i++)
        add_robot(w, 0, i, -1.0 - 0.3 * i, 0.4 * i - 0.8), add_robot(w, 1, i, 1.0 + 0.3 * i, 0.4 * i - 0.8);
}

START_TEST(shipped_team_files_load)
{
    team_config_t *a = load_team("bold"), *b = load_team("cautious");
    ck_assert_int_ge(a->book.count, 12);
    ck_assert_int_ge(b->book.count, 11);
    ck_assert_int_ge(playbook_find(&a->book, "pingpong"), 0);
    ck_assert_int_ge(playbook_find(&a->book, "attack"), 0);
    ck_assert_int_lt(playbook_find(&b->book, "attack"), 0);
    ck_assert_int_ge(playbook_find(&b->book, "swarm"), 0);
    team_config_free(a);
    team_config_free(b);
}
END_TEST

static int load_text(const char *text, char *err, size_t errlen)
{
    char path[] = "/tmp/test_regie_XXXXXX";
    int fd = mkstemp(path);
    ck_assert(fd >= 0);
    ck_assert(write(fd, text, strlen(text)) == (ssize_t)strlen(text));
    close(fd);
    playbook_t *b = calloc(1, sizeof *b);
    int rc = playbook_load_file(b, path, err, errlen);
    playbook_free(b);
    free(b);
    unlink(path);
    return rc;
}

START_TEST(play_file_errors_name_the_place)
{
    char err[400];
    ck_assert_int_eq(load_text("plays = ( { name = \"p\"; roles = ( { name = \"r\"; actions = ( { action = \"STOP\"; } ); } ); } );",
                               err, sizeof err), 0);
    ck_assert_int_eq(load_text("plays = ( { name = \"p\"; roles = ( { name = \"r\"; actions = ( { action = \"JUMP\"; } ); } ); } );",
                               err, sizeof err), -1);
    ck_assert_msg(strstr(err, "play p, role r, action rule 1: 'action' missing or unknown (JUMP)"), "%s", err);
    ck_assert_int_eq(load_text("plays = ( { name = \"p\"; roles = ( { name = \"r\"; actions = ( { action = \"GOTO\"; target = [\"ball_q\", \"0\"]; } ); } ); } );",
                               err, sizeof err), -1);
    ck_assert_msg(strstr(err, "'target': unknown name at column 1"), "%s", err);
    ck_assert_int_eq(load_text("plays = ( { name = \"p\"; game = [\"running\", \"dancing\"]; roles = ( { name = \"r\"; actions = ( { action = \"STOP\"; } ); } ); } );",
                               err, sizeof err), -1);
    ck_assert_msg(strstr(err, "unknown entry 'dancing'"), "%s", err);
    ck_assert_int_eq(load_text("plays = ( { name = \"p\"; roles = ( { name = \"r\"; actions = ( { action = \"PASS\"; ref = \"role:nobody\"; } ); } ); } );",
                               err, sizeof err), -1);
    ck_assert_msg(strstr(err, "role:nobody is not a role"), "%s", err);
    ck_assert_int_eq(load_text("plays = ( { name = \"p\"; roles = ( { name = \"r\"; actions = ( { action = \"LINE_DEFENCE\"; } ); } ); } );",
                               err, sizeof err), -1);
    ck_assert_msg(strstr(err, "needs 'line'"), "%s", err);
    ck_assert_int_eq(load_text("plays = ( { name = \"p\" roles }", err, sizeof err), -1);
    ck_assert_msg(strstr(err, ":1: "), "%s", err);
}
END_TEST

START_TEST(game_states_and_restart_plays)
{
    team_config_t *t;
    regie_t *g = new_regie("bold", 0, &t);
    world_t w;
    world_init(&w);
    five_a_side(&w);
    struct {
        int command, game;
        const char *play;
    } cases[] = {
        {XB_REFEREE_T_COMMAND_HALT, GAME_HALT, "halt"},
        {XB_REFEREE_T_COMMAND_STOP, GAME_STOP, "stop"},
        {XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_YELLOW, GAME_KICKOFF_OURS, "kickoff-ours"},
        {XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_BLUE, GAME_KICKOFF_THEIRS, "kickoff-theirs"},
        {XB_REFEREE_T_COMMAND_DIRECT_FREE_YELLOW, GAME_FREE_OURS, "free-ours"},
        {XB_REFEREE_T_COMMAND_INDIRECT_FREE_BLUE, GAME_FREE_THEIRS, "free-theirs"},
        {XB_REFEREE_T_COMMAND_PREPARE_PENALTY_YELLOW, GAME_PENALTY_OURS, "penalty-ours"},
        {XB_REFEREE_T_COMMAND_PREPARE_PENALTY_BLUE, GAME_PENALTY_THEIRS, "penalty-theirs"},
        {XB_REFEREE_T_COMMAND_BALL_PLACEMENT_YELLOW, GAME_PLACEMENT_OURS, "placement"},
        {XB_REFEREE_T_COMMAND_BALL_PLACEMENT_BLUE, GAME_PLACEMENT_THEIRS, "stop"},
        {XB_REFEREE_T_COMMAND_FORCE_START, GAME_RUNNING, "attack"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        command(&w, cases[i].command);
        step(g, &w, 2);
        ck_assert_msg(g->game == cases[i].game, "command %d: game %d", cases[i].command, g->game);
        ck_assert_str_eq(play_of(g), cases[i].play);
        ck_assert_int_eq(g->num_actions, 5);
    }
    /* a REFEREE message takes effect at the next frame, whichever came first */
    command(&w, XB_REFEREE_T_COMMAND_STOP);
    regie_referee(g, &w.ref);
    ck_assert_int_eq(g->game, GAME_RUNNING);
    w.t += 20000, w.o.frame_utime = w.t;
    regie_frame(g, &w.o);
    ck_assert_int_eq(g->game, GAME_STOP);
    /* a kick-off: PREPARE then NORMAL_START = may kick; the ball moving 5 cm puts it in play */
    command(&w, XB_REFEREE_T_COMMAND_PREPARE_KICKOFF_YELLOW);
    step(g, &w, 2);
    ck_assert_double_eq(g->vals[V_may_kick], 0);
    command(&w, XB_REFEREE_T_COMMAND_NORMAL_START);
    step(g, &w, 2);
    ck_assert_int_eq(g->game, GAME_KICKOFF_OURS);
    ck_assert_double_eq(g->vals[V_may_kick], 1);
    const xb_robot_action_t *kick = NULL;
    for (int i = 0; i < g->num_roles; i++)
        if (!strcmp(g->roles[i].role, "kicker"))
            kick = action_of(g, g->roles[i].id);
    ck_assert(kick && kick->action == XB_ROBOT_ACTION_T_ACTION_SHOOT);
    w.o.ball.x = 0.06;
    step(g, &w, 1);
    ck_assert_int_eq(g->game, GAME_RUNNING);
    end_regie(g, t);
}
END_TEST

START_TEST(stop_and_halt_flags)
{
    team_config_t *t;
    regie_t *g = new_regie("bold", 1, &t);
    world_t w;
    world_init(&w);
    for (int i = 0; i < 5; i++)
        add_robot(&w, 1, i, 0.5 + 0.4 * i, 0.3 * i), add_robot(&w, 0, i, -0.5 - 0.4 * i, 0.3 * i);
    w.o.ball.x = 0.8, w.o.ball.y = 0.1;
    command(&w, XB_REFEREE_T_COMMAND_STOP);
    step(g, &w, 2);
    for (int i = 0; i < g->num_actions; i++) {
        const xb_robot_action_t *a = &g->actions[i];
        if (a->action == XB_ROBOT_ACTION_T_ACTION_STOP)
            continue;
        int fl = flags_of(a);
        ck_assert_msg((fl & 28) == 28, "robot %d flags %d in STOP", a->id, fl);
        /* a robot near the ball is sent 0.8 m away from it */
        if (a->action == XB_ROBOT_ACTION_T_ACTION_GOTO && a->id != 0)
            ck_assert(hypot(a->target_x - 0.8, a->target_y - 0.1) > 0.75);
    }
    /* the keeper may enter the defence area, nobody else */
    for (int i = 0; i < g->num_actions; i++)
        ck_assert_int_eq(!!(flags_of(&g->actions[i]) & 2), g->actions[i].id == 0 && g->actions[i].action != 0);
    command(&w, XB_REFEREE_T_COMMAND_HALT);
    step(g, &w, 1);
    for (int i = 0; i < g->num_actions; i++)
        ck_assert_int_eq(g->actions[i].action, XB_ROBOT_ACTION_T_ACTION_STOP);
    end_regie(g, t);
}
END_TEST

START_TEST(assignment_is_stable_against_flicker)
{
    team_config_t *t;
    regie_t *g = new_regie("bold", 0, &t);
    world_t w;
    world_init(&w);
    add_robot(&w, 0, 0, -2.8, 0);
    add_robot(&w, 0, 1, 0.0, 0.5);   /* two robots equally far from the ball */
    add_robot(&w, 0, 2, 0.0, -0.5);
    add_robot(&w, 0, 3, -2.0, 0.3);
    add_robot(&w, 1, 0, 2.8, 0);
    w.o.ball.x = 0.5, w.o.ball.y = 0;
    step(g, &w, 1);
    ck_assert_str_eq(role_of(g, 0), "keeper");
    int attacker = !strcmp(role_of(g, 1), "attacker") ? 1 : 2;
    ck_assert_str_eq(role_of(g, attacker), "attacker");
    /* the ball wobbles between them: the attacker keeps the role within the hysteresis */
    int changes = 0;
    for (int i = 0; i < 100; i++) {
        w.o.ball.y = (i % 2 ? 1 : -1) * 0.1 * (attacker == 1 ? -1 : 1);
        step(g, &w, 1);
        changes += strcmp(role_of(g, attacker), "attacker") != 0;
    }
    ck_assert_int_eq(changes, 0);
    /* at the other robot: the swap saves more than both robots' hysteresis, the role changes hands */
    w.o.ball.x = 0.05, w.o.ball.y = attacker == 1 ? -0.5 : 0.5;
    step(g, &w, 1);
    ck_assert_str_eq(role_of(g, 3 - attacker), "attacker");
    /* minimum total cost: the defenders go to the robots near our goal */
    ck_assert(!strncmp(role_of(g, 3), "defender", 8));
    end_regie(g, t);
}
END_TEST

START_TEST(pingpong_cascade_of_tab_4_6)
{
    team_config_t *t = load_team("bold");
    xb_field_params_t f = field_2008();
    regie_t *g = calloc(1, sizeof *g);
    regie_init(g, t, &f, 0.09, 1); /* blue, defending +x: own frame is the field turned by pi */
    world_t w;
    world_init(&w);
    add_robot(&w, 1, 0, 2.85, 0);
    add_robot(&w, 0, 0, -2.85, 0);
    struct {
        double bx, by, vx;
        int action;
    } cases[] = {
        {-1.0, 0.2, 0, XB_ROBOT_ACTION_T_ACTION_LINE_DEFENCE},  /* ball in the opponent's half */
        {1.5, 0.2, 0, XB_ROBOT_ACTION_T_ACTION_SHOOT},          /* lying in our half */
        {1.5, 0.2, 1.0, XB_ROBOT_ACTION_T_ACTION_LINE_DEFENCE}, /* rolling at us, far */
        {2.5, 0.0, 1.0, XB_ROBOT_ACTION_T_ACTION_SHOOT},        /* near */
        {1.0, 2.3, 0, XB_ROBOT_ACTION_T_ACTION_FOLLOW_OBJECT},  /* off the field, far */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        w.o.ball.x = cases[i].bx, w.o.ball.y = cases[i].by, w.o.ball.vx = cases[i].vx;
        step(g, &w, 1);
        ck_assert_str_eq(play_of(g), "pingpong");
        ck_assert_msg(action_of(g, 0)->action == cases[i].action, "case %zu: action %d", i, action_of(g, 0)->action);
    }
    /* a ball lying on the centre line, the tracker's noise around it: no flicker */
    int changes = 0, last = -1;
    for (int i = 0; i < 50; i++) {
        w.o.ball.x = (i % 2 ? 1 : -1) * 0.004, w.o.ball.y = 0, w.o.ball.vx = 0;
        step(g, &w, 1);
        changes += i >= 2 && action_of(g, 0)->action != last; /* from the second frame on */
        last = action_of(g, 0)->action;
    }
    ck_assert_int_eq(changes, 0);
    ck_assert_int_eq(last, XB_ROBOT_ACTION_T_ACTION_SHOOT);
    /* off the field and near: fetch it */
    w.o.ball.x = 1.0, w.o.ball.y = 2.3;
    w.r[0].x = 1.0, w.r[0].y = 1.95;
    step(g, &w, 1);
    ck_assert_int_eq(action_of(g, 0)->action, XB_ROBOT_ACTION_T_ACTION_FETCH_BALL);
    /* line defence in the field frame: blue's goal line at +x, facing -x */
    w.r[0].x = 2.85, w.r[0].y = 0;
    w.o.ball.x = -1.0, w.o.ball.y = 0, w.o.ball.vx = 0;
    step(g, &w, 1);
    const xb_robot_action_t *a = action_of(g, 0);
    ck_assert_int_eq(a->action, XB_ROBOT_ACTION_T_ACTION_LINE_DEFENCE);
    ck_assert_double_eq_tol(a->params[0], 3.025 - 0.15, 1e-9);
    ck_assert_double_eq_tol(a->params[2], 3.025 - 0.15, 1e-9);
    ck_assert_double_eq_tol(fabs(a->params[1] - a->params[3]), 0.7, 1e-9);
    ck_assert_double_eq_tol(fabs(a->target_phi), M_PI, 1e-9);
    ck_assert_int_eq(a->ref_team, -1);
    /* a shot aims at the opponent's goal (-x for blue), beside its keeper */
    w.o.ball.x = 1.5;
    w.r[1].y = 0.2; /* yellow keeper slightly to +y: aim at -y of the field */
    step(g, &w, 1);
    a = action_of(g, 0);
    ck_assert_int_eq(a->action, XB_ROBOT_ACTION_T_ACTION_SHOOT);
    ck_assert_double_eq_tol(a->target_x, -3.025, 1e-9);
    ck_assert(a->target_y < -0.2);
    end_regie(g, t);
}
END_TEST

START_TEST(strategy_agent_chooses_the_stance)
{
    team_config_t *t;
    regie_t *g = new_regie("bold", 0, &t);
    world_t w;
    world_init(&w);
    five_a_side(&w);
    w.o.ball.x = -0.5, w.o.ball.y = 1.5; /* nobody at the ball */
    step(g, &w, 60);
    ck_assert_int_eq(g->strategy.stance, XB_REGIE_STATE_T_STANCE_MODERATE);
    ck_assert_str_eq(play_of(g), "attack");
    /* behind: attacking, decided at the next period, not at once */
    w.ref.blue.score = 1;
    step(g, &w, 1);
    int64_t since = g->now - g->strategy.last_utime;
    ck_assert(since < 1000000);
    step(g, &w, 55);
    ck_assert_int_eq(g->strategy.stance, XB_REGIE_STATE_T_STANCE_ATTACKING);
    /* two goals ahead late in the second half: defensive, and the play changes with it */
    w.ref.yellow.score = 3;
    w.ref.stage = XB_REFEREE_T_STAGE_NORMAL_SECOND_HALF;
    w.ref.stage_time_left = 30000000;
    step(g, &w, 55);
    ck_assert_int_eq(g->strategy.stance, XB_REGIE_STATE_T_STANCE_DEFENSIVE);
    ck_assert_str_eq(play_of(g), "defend");
    ck_assert(strstr(g->strategy.why, "score_diff > 1"));
    end_regie(g, t);
}
END_TEST

START_TEST(a_person_pins_a_play)
{
    team_config_t *t;
    regie_t *g = new_regie("bold", 0, &t);
    world_t w;
    world_init(&w);
    for (int i = 0; i < 4; i++)
        add_robot(&w, 0, i, -1.0 - 0.3 * i, 0.4 * i - 0.8);
    step(g, &w, 2);
    ck_assert_str_eq(play_of(g), "attack");
    xb_user_cmd_t u = {.team = 0, .kind = XB_USER_CMD_T_KIND_REGIE, .name = (char *)"defend"};
    char err[200];
    ck_assert_int_eq(regie_user(g, &u, err, sizeof err), 0);
    step(g, &w, 100);
    ck_assert_str_eq(play_of(g), "defend");
    ck_assert(g->pinned);
    xb_regie_state_t s;
    regie_state_msg(g, &s);
    ck_assert(s.pinned);
    ck_assert_str_eq(s.why, "pinned by user");
    u.name = (char *)"nonsense";
    ck_assert_int_eq(regie_user(g, &u, err, sizeof err), -1);
    u.name = (char *)"defend", u.team = 1;
    ck_assert_int_eq(regie_user(g, &u, err, sizeof err), -1);
    u.team = 0, u.name = (char *)"auto";
    ck_assert_int_eq(regie_user(g, &u, err, sizeof err), 0);
    step(g, &w, 1);
    ck_assert_str_eq(play_of(g), "attack");
    end_regie(g, t);
}
END_TEST

/* ---- the open goal (aim.h) ---- */

/* A shot from (1.5, 0) at a goal 0.6 wide (|y| <= 0.3) at x = 3. */
START_TEST(open_goal_aims_into_the_largest_gap)
{
    const double gx = 3.0, hw = 0.3, r = 0.11;
    /* empty goal: the middle, the whole angle between the posts */
    aim_open_t o = aim_open_goal(1.5, 0, gx, hw, NULL, 0, NAN);
    ck_assert_double_eq_tol(o.y, 0, 1e-9);
    ck_assert_double_eq_tol(o.angle, 2 * atan2(0.3, 1.5), 1e-9);
    /* keeper 0.1 left of the middle on its line: the right gap is larger,
     * the aim is its middle (between the keeper's shadow and the right post) */
    aim_blocker_t k = {2.85, 0.1, r};
    o = aim_open_goal(1.5, 0, gx, hw, &k, 1, NAN);
    const double c = atan2(0.1, 1.35), w = asin(r / hypot(1.35, 0.1)), lo = atan2(-0.3, 1.5);
    ck_assert_double_eq_tol(o.angle, c - w - lo, 1e-9);
    ck_assert_double_eq_tol(o.y, 1.5 * tan(0.5 * (c - w + lo)), 1e-9);
    ck_assert(o.y < 0 && o.y > -0.3);
    /* mirrored keeper: mirrored aim */
    k.y = -0.1;
    aim_open_t m = aim_open_goal(1.5, 0, gx, hw, &k, 1, NAN);
    ck_assert_double_eq_tol(m.y, -o.y, 1e-9);
    /* a keeper in the middle leaves two equal gaps: last frame's aim keeps its
     * side even when the other is a little larger */
    k.y = 0.01;
    const aim_open_t right = aim_open_goal(1.5, 0, gx, hw, &k, 1, NAN);
    ck_assert(right.y < 0);
    const aim_open_t kept = aim_open_goal(1.5, 0, gx, hw, &k, 1, 0.2);
    ck_assert(kept.y > 0);
    /* keeper at -0.1 (the larger gap is on +y) and a defender in that gap:
     * the smaller gap between the keeper and the -y post is the aim */
    aim_blocker_t two[2] = {{2.85, -0.1, r}, {2.2, 0.1, r}};
    o = aim_open_goal(1.5, 0, gx, hw, two, 2, NAN);
    ck_assert_msg(o.y < -0.1 && o.y > -0.3 && o.angle > 0.02, "aim %.3f angle %.3f", o.y, o.angle);
    /* robots behind the shooter or behind the goal line are not in the way */
    aim_blocker_t behind[2] = {{1.2, 0, r}, {3.3, 0, r}};
    o = aim_open_goal(1.5, 0, gx, hw, behind, 2, NAN);
    ck_assert_double_eq_tol(o.angle, 2 * atan2(0.3, 1.5), 1e-9);
    /* a wall of three: closed */
    aim_blocker_t wall[3] = {{2.5, -0.2, r}, {2.5, 0, r}, {2.5, 0.2, r}};
    o = aim_open_goal(1.5, 0, gx, hw, wall, 3, NAN);
    ck_assert_double_eq(o.angle, 0);
    /* a robot on the ball, or a point beyond the goal line: closed */
    aim_blocker_t on = {1.55, 0, r};
    ck_assert_double_eq(aim_open_goal(1.5, 0, gx, hw, &on, 1, NAN).angle, 0);
    ck_assert_double_eq(aim_open_goal(3.1, 0, gx, hw, NULL, 0, NAN).angle, 0);
}
END_TEST

START_TEST(open_goal_grows_opponents_by_their_reach)
{
    const aim_model_t *m = &aim_default_model;
    ck_assert_double_eq(aim_reach(m, m->react), 0);
    ck_assert_double_eq_tol(aim_reach(m, m->react + 0.2), 0.5 * m->accel * 0.04, 1e-12);
    const double ta = m->vmax / m->accel;
    ck_assert_double_eq_tol(aim_reach(m, m->react + ta + 1), 0.5 * m->accel * ta * ta + m->vmax, 1e-12);
    /* in the engine: a goalie 0.12 m beside the middle of its line.  From
     * 0.9 m the gap beside it stays open; from 2.8 m the goalie has the time
     * to close either side and the goal counts as (nearly) closed. */
    team_config_t *t;
    regie_t *g = new_regie("bold", 0, &t);
    world_t w;
    world_init(&w);
    w.ref.blue_on_positive_half = true; /* yellow attacks +x */
    add_robot(&w, 0, 0, -2.8, 0);
    add_robot(&w, 1, 0, 3.025 - 0.15, 0.12);
    w.o.ball.x = 3.025 - 0.9, w.o.ball.y = 0;
    step(g, &w, 1);
    const double near_angle = g->vals[V_open_angle], near_y = g->vals[V_open_y];
    ck_assert_msg(near_angle > 0.1, "open angle from 0.9 m %.3f", near_angle);
    ck_assert_msg(near_y < -0.05 && near_y > -0.35 + 0.0215, "aim %.3f beside the goalie, inside the post", near_y);
    w.o.ball.x = 3.025 - 2.8;
    step(g, &w, 1);
    ck_assert_msg(g->vals[V_open_angle] < 0.3 * near_angle, "open angle from 2.8 m %.3f", g->vals[V_open_angle]);
    end_regie(g, t);
}
END_TEST

START_TEST(messages_and_change_detection)
{
    team_config_t *t;
    regie_t *g = new_regie("cautious", 0, &t);
    world_t w;
    world_init(&w);
    for (int i = 0; i < 5; i++)
        add_robot(&w, 0, i, -1.0 - 0.3 * i, 0.4 * i - 0.8);
    add_robot(&w, 0, 7, NAN, 0);
    w.t += 20000, w.o.frame_utime = w.t;
    regie_referee(g, &w.ref);
    ck_assert_int_eq(regie_frame(g, &w.o), 1);
    xb_action_cmd_t m;
    regie_action_msg(g, &m);
    ck_assert_int_eq(m.num_actions, 5);
    ck_assert_int_eq(m.frame_utime, w.t);
    ck_assert_int_eq(m.team, 0);
    xb_robot_action_t copy[16];
    double params[16][8];
    for (int i = 0; i < m.num_actions; i++) {
        copy[i] = m.actions[i];
        memcpy(params[i], m.actions[i].params, sizeof params[i]);
        copy[i].params = params[i];
    }
    ck_assert(!regie_actions_differ(copy, 5, m.actions, 5));
    copy[2].target_x += 0.01;
    ck_assert(!regie_actions_differ(copy, 5, m.actions, 5));
    copy[2].target_x += 0.05;
    ck_assert(regie_actions_differ(copy, 5, m.actions, 5));
    ck_assert(regie_actions_differ(copy, 4, m.actions, 5));
    xb_regie_state_t s;
    regie_state_msg(g, &s);
    ck_assert_str_eq(s.play, "swarm");
    ck_assert_int_eq(s.num_roles, 5);
    ck_assert_int_eq(s.stance, XB_REGIE_STATE_T_STANCE_MODERATE); /* the first decision, ball at the centre */
    end_regie(g, t);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("regie");
    TCase *tc = tcase_create("engine");
    tcase_add_test(tc, expressions);
    tcase_add_test(tc, hungarian_matches_brute_force);
    tcase_add_test(tc, shipped_team_files_load);
    tcase_add_test(tc, play_file_errors_name_the_place);
    tcase_add_test(tc, game_states_and_restart_plays);
    tcase_add_test(tc, stop_and_halt_flags);
    tcase_add_test(tc, assignment_is_stable_against_flicker);
    tcase_add_test(tc, pingpong_cascade_of_tab_4_6);
    tcase_add_test(tc, strategy_agent_chooses_the_stance);
    tcase_add_test(tc, a_person_pins_a_play);
    tcase_add_test(tc, messages_and_change_detection);
    tcase_add_test(tc, open_goal_aims_into_the_largest_gap);
    tcase_add_test(tc, open_goal_grows_opponents_by_their_reach);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
