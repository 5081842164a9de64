/* Names of the referee's stages, commands and events, as in the SSL protocol. */
#ifndef MATCH_NAMES_H
#define MATCH_NAMES_H
const char *match_stage_name(int stage);
const char *match_command_name(int command);
const char *match_event_name(int event);
#endif
