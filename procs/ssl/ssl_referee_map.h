/* REFEREE (referee_t) <-> the SSL Referee message.  Stage and command have
 * the same numbers on both sides; times are microseconds on both sides,
 * positions metres here and millimetres there.
 *
 * Mapped besides: score, cards, timeouts, keeper, fouls, allowed robots per
 * team; the designated position; the direction of play; the next command;
 * the action time left (none = -1 here, absent there); our event (why the
 * last command came) as one game event of the matching type with the team
 * and robot; the reason text as status_message.  Not in the SSL message:
 * match_ms (decoded as 0).  Not in ours: the time left of each yellow card
 * (we send one entry per running card with the rule's full card time),
 * game event proposals, the match type. */
#ifndef SSL_REFEREE_MAP_H
#define SSL_REFEREE_MAP_H
#include <string>

#include "ssl_map.h"
#include "ssl_referee.pb.h"
#include "xb/referee_t.hpp"

namespace sslb {

struct RefereeParams {
    std::string source_identifier;         // our uuid
    int64_t yellow_card_time = 120000000;  // us, sent for each running card
};

void referee_to_ssl(const xb::referee_t &r, const RefereeParams &p, ssl::Referee *o, Problems *pr);

/* false (reason in pr) for a stage or command outside the enums we know. */
bool ssl_to_referee(const ssl::Referee &m, int64_t seq, xb::referee_t *r, Problems *pr);

/* Our EVENT_* <-> the SSL game event type (0 = none). */
int event_to_ssl_type(int event);
int ssl_type_to_event(int type);

} // namespace sslb
#endif
