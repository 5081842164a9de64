/* Names of numbered constants (names.hpp).  The numbers are the generated constants. */
#include "names.hpp"

#include "xb/formation_t.hpp"
#include "xb/referee_t.hpp"
#include "xb/robot_action_t.hpp"

namespace viewer {

namespace {
std::string lookup(const std::vector<std::pair<int, std::string>> &t, int v)
{
    for (const auto &e : t)
        if (e.first == v)
            return e.second;
    return "?";
}
} // namespace

const std::vector<std::pair<int, std::string>> &referee_commands()
{
    using R = xb::referee_t; /* +R::X: a value, not a reference to the (undefined) static member */
    static const std::vector<std::pair<int, std::string>> t = {
        {+R::COMMAND_HALT, "HALT"},
        {+R::COMMAND_STOP, "STOP"},
        {+R::COMMAND_NORMAL_START, "NORMAL_START"},
        {+R::COMMAND_FORCE_START, "FORCE_START"},
        {+R::COMMAND_PREPARE_KICKOFF_YELLOW, "PREPARE_KICKOFF_YELLOW"},
        {+R::COMMAND_PREPARE_KICKOFF_BLUE, "PREPARE_KICKOFF_BLUE"},
        {+R::COMMAND_PREPARE_PENALTY_YELLOW, "PREPARE_PENALTY_YELLOW"},
        {+R::COMMAND_PREPARE_PENALTY_BLUE, "PREPARE_PENALTY_BLUE"},
        {+R::COMMAND_DIRECT_FREE_YELLOW, "DIRECT_FREE_YELLOW"},
        {+R::COMMAND_DIRECT_FREE_BLUE, "DIRECT_FREE_BLUE"},
        {+R::COMMAND_INDIRECT_FREE_YELLOW, "INDIRECT_FREE_YELLOW"},
        {+R::COMMAND_INDIRECT_FREE_BLUE, "INDIRECT_FREE_BLUE"},
        {+R::COMMAND_TIMEOUT_YELLOW, "TIMEOUT_YELLOW"},
        {+R::COMMAND_TIMEOUT_BLUE, "TIMEOUT_BLUE"},
        {+R::COMMAND_GOAL_YELLOW, "GOAL_YELLOW"},
        {+R::COMMAND_GOAL_BLUE, "GOAL_BLUE"},
        {+R::COMMAND_BALL_PLACEMENT_YELLOW, "BALL_PLACEMENT_YELLOW"},
        {+R::COMMAND_BALL_PLACEMENT_BLUE, "BALL_PLACEMENT_BLUE"},
    };
    return t;
}

std::string referee_command_name(int c) { return lookup(referee_commands(), c); }

std::string referee_stage_name(int s)
{
    static const char *n[] = {"FIRST_HALF_PRE", "FIRST_HALF", "HALF_TIME", "SECOND_HALF_PRE", "SECOND_HALF",
                              "EXTRA_TIME_BREAK", "EXTRA_FIRST_HALF_PRE", "EXTRA_FIRST_HALF", "EXTRA_HALF_TIME",
                              "EXTRA_SECOND_HALF_PRE", "EXTRA_SECOND_HALF", "PENALTY_SHOOTOUT_BREAK",
                              "PENALTY_SHOOTOUT", "POST_GAME"};
    return s >= 0 && s < (int)(sizeof n / sizeof *n) ? n[s] : "?";
}

const std::vector<std::pair<int, std::string>> &actions()
{
    using A = xb::robot_action_t;
    static const std::vector<std::pair<int, std::string>> t = {
        {+A::ACTION_STOP, "STOP"},
        {+A::ACTION_GOTO, "GOTO"},
        {+A::ACTION_FOLLOW_OBJECT, "FOLLOW_OBJECT"},
        {+A::ACTION_FIND_SPACE, "FIND_SPACE"},
        {+A::ACTION_SHOOT, "SHOOT"},
        {+A::ACTION_RECEIVE_PASS, "RECEIVE_PASS"},
        {+A::ACTION_LINE_DEFENCE, "LINE_DEFENCE"},
        {+A::ACTION_FETCH_BALL, "FETCH_BALL"},
        {+A::ACTION_FOLLOW_PATH, "FOLLOW_PATH"},
        {+A::ACTION_FORMATION_MEMBER, "FORMATION_MEMBER"},
        {+A::ACTION_PASS, "PASS"},
    };
    return t;
}

std::string action_name(int a) { return lookup(actions(), a); }

const std::vector<std::string> &formation_structures()
{
    /* index = formation_t.STRUCTURE_* */
    static const std::vector<std::string> t = {"block", "line", "rout"};
    static_assert(xb::formation_t::STRUCTURE_BLOCK == 0 && xb::formation_t::STRUCTURE_LINE == 1 &&
                      xb::formation_t::STRUCTURE_ROUT == 2,
                  "structure names follow the constants");
    return t;
}

} // namespace viewer
