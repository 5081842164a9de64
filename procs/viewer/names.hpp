/* Names of the numbered constants the viewer shows and offers in menus:
 * referee commands and stages (SSL numbering, xb_referee_t.lcm), robot actions
 * (xb_robot_action_t.lcm), formation structures (xb_formation_t.lcm). */
#ifndef VIEWER_NAMES_HPP
#define VIEWER_NAMES_HPP
#include <string>
#include <vector>

namespace viewer {

std::string referee_command_name(int command); /* "HALT", ..., "?" */
std::string referee_stage_name(int stage);
/* The referee commands a person may give from the menu, in menu order. */
const std::vector<std::pair<int, std::string>> &referee_commands();
std::string action_name(int action); /* "STOP", "GOTO", ... */
const std::vector<std::pair<int, std::string>> &actions();
/* "block", "line", "rout" (the names USER_<team> KIND_FORMATION carries). */
const std::vector<std::string> &formation_structures();

} // namespace viewer
#endif
