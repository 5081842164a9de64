#include "regie_vars.h"

#define REGIE_VAR_NAME(n) #n,
static const char *const names[] = {REGIE_VARS(REGIE_VAR_NAME)};
const expr_vars_t regie_vars = {names, V_COUNT};
