#include "match_names.h"

static const char *pick(const char *const *names, int n, int i) { return i >= 0 && i < n ? names[i] : "?"; }

const char *match_stage_name(int stage)
{
    static const char *const n[] = {"pre-game",       "1st half",  "half time",   "pre 2nd half", "2nd half",
                                    "extra break",    "pre extra", "extra 1st",   "extra break",  "pre extra 2nd",
                                    "extra 2nd",      "shootout break", "shootout", "match over"};
    return pick(n, (int)(sizeof n / sizeof n[0]), stage);
}

const char *match_command_name(int command)
{
    static const char *const n[] = {"HALT", "STOP", "NORMAL_START", "FORCE_START", "PREPARE_KICKOFF_YELLOW",
                                    "PREPARE_KICKOFF_BLUE", "PREPARE_PENALTY_YELLOW", "PREPARE_PENALTY_BLUE",
                                    "DIRECT_FREE_YELLOW", "DIRECT_FREE_BLUE", "INDIRECT_FREE_YELLOW",
                                    "INDIRECT_FREE_BLUE", "TIMEOUT_YELLOW", "TIMEOUT_BLUE", "GOAL_YELLOW",
                                    "GOAL_BLUE", "BALL_PLACEMENT_YELLOW", "BALL_PLACEMENT_BLUE"};
    return pick(n, (int)(sizeof n / sizeof n[0]), command);
}

const char *match_event_name(int event)
{
    static const char *const n[] = {"none", "goal", "ball left touch line", "ball left goal line", "ball too fast",
                                    "bot crash", "attacker in defence area", "defender in defence area",
                                    "too close in STOP", "too fast in STOP", "no progress", "half end", "manual",
                                    "placement done", "restart timeout"};
    return pick(n, (int)(sizeof n / sizeof n[0]), event);
}
