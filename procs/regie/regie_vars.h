/* The variables a play or strategy file may name (docs/regie.md lists them).
 * Positions and angles are in the team's own frame: +x toward the opponent's
 * goal, +y to its left, so a play reads the same for either team and side.
 * Distances m, speeds m/s, times s; truth values 1/0.  The action names
 * (STOP, GOTO, ... PASS) are constants with their codes, for me_action. */
#ifndef REGIE_VARS_H
#define REGIE_VARS_H

#define REGIE_VARS(X)                                                                                      \
    /* field */                                                                                            \
    X(hl) X(hw) X(gw) X(gd) X(dr) X(ds) X(cc) X(rr)                                                        \
    /* ball */                                                                                             \
    X(ball_x) X(ball_y) X(ball_vx) X(ball_vy) X(ball_speed) X(ball_valid) X(ball_moving) X(ball_out)       \
    X(ball_in_our_area) X(ball_in_their_area) X(ball_in_our_half) X(bg_x) X(bg_y)                                          \
    /* who has it */                                                                                       \
    X(possession) X(our_near_ball) X(their_near_ball) X(held_by_us)                                        \
    /* opponents nearest the ball, nearest our goal */                                                      \
    X(opp1_x) X(opp1_y) X(opp2_x) X(opp2_y) X(opp3_x) X(opp3_y) X(opp_goalie_y) X(aim_y)                   \
    /* the open goal (aim.h): from the ball, from the robot */                                           \
    X(open_y) X(open_angle) X(me_open_y) X(me_open_angle)                                                  \
    /* match */                                                                                            \
    X(our_score) X(their_score) X(score_diff) X(time_left) X(half) X(stance) X(may_kick) X(stop)           \
    X(designated_x) X(designated_y) X(designated_valid) X(n_ours) X(n_theirs) X(play_time)                 \
    /* strategy averages over its period */                                                                \
    X(poss_avg) X(ball_x_avg)                                                                              \
    /* the robot a role is evaluated for */                                                                \
    X(me_x) X(me_y) X(me_phi) X(me_ball) X(me_id) X(me_keeper) X(me_action) X(k) X(kn)

#define REGIE_VAR_ENUM(n) V_##n,
enum { REGIE_VARS(REGIE_VAR_ENUM) V_COUNT };
#undef REGIE_VAR_ENUM

#include "expr.h"
extern const expr_vars_t regie_vars;
#endif
