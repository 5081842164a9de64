#include "regie_vars.h"

#define REGIE_VAR_NAME(n) #n,
static const char *const names[] = {REGIE_VARS(REGIE_VAR_NAME)};
static const char *const actions[] = {"STOP", "GOTO", "FOLLOW_OBJECT", "FIND_SPACE", "SHOOT", "RECEIVE_PASS",
                                      "LINE_DEFENCE", "FETCH_BALL", "FOLLOW_PATH", "FORMATION_MEMBER", "PASS"};
static const double codes[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}; /* robot_action_t.ACTION_* */
const expr_vars_t regie_vars = {names, V_COUNT, actions, codes, 11};
