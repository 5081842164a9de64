/* REFEREE <-> SSL Referee: see ssl_referee_map.h. */
#include "ssl_referee_map.h"

namespace sslb {

namespace {

using R = xb::referee_t;
using GE = ssl::GameEvent;

/* One row per SSL event type we map: our event, theirs, the name of its
 * member in GameEvent's oneof and of the robot field in that member ("" =
 * none).  Ours -> theirs takes an event's first row, theirs -> ours any. */
struct EventRow {
    int ours;
    int theirs;
    const char *member;
    const char *bot;
};

const EventRow kEvents[] = {
    {R::EVENT_GOAL, GE::GOAL, "goal", "kicking_bot"},
    {R::EVENT_BALL_LEFT_TOUCH_LINE, GE::BALL_LEFT_FIELD_TOUCH_LINE, "ball_left_field_touch_line", "by_bot"},
    {R::EVENT_BALL_LEFT_GOAL_LINE, GE::BALL_LEFT_FIELD_GOAL_LINE, "ball_left_field_goal_line", "by_bot"},
    {R::EVENT_BALL_LEFT_GOAL_LINE, GE::AIMLESS_KICK, "", ""},
    {R::EVENT_BALL_TOO_FAST, GE::BOT_KICKED_BALL_TOO_FAST, "bot_kicked_ball_too_fast", "by_bot"},
    {R::EVENT_BOT_CRASH, GE::BOT_CRASH_UNIQUE, "bot_crash_unique", "violator"},
    {R::EVENT_BOT_CRASH, GE::BOT_CRASH_DRAWN, "", ""},
    {R::EVENT_KEEPER_AREA, GE::ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA, "attacker_touched_ball_in_defense_area", "by_bot"},
    {R::EVENT_KEEPER_AREA, GE::ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA, "", ""},
    {R::EVENT_DEFENDER_IN_AREA, GE::DEFENDER_IN_DEFENSE_AREA, "defender_in_defense_area", "by_bot"},
    {R::EVENT_STOP_TOO_CLOSE, GE::DEFENDER_TOO_CLOSE_TO_KICK_POINT, "defender_too_close_to_kick_point", "by_bot"},
    {R::EVENT_STOP_TOO_FAST, GE::BOT_TOO_FAST_IN_STOP, "bot_too_fast_in_stop", "by_bot"},
    {R::EVENT_NO_PROGRESS, GE::NO_PROGRESS_IN_GAME, "no_progress_in_game", ""},
    {R::EVENT_PLACEMENT_DONE, GE::PLACEMENT_SUCCEEDED, "placement_succeeded", ""},
    {R::EVENT_RESTART_TIMEOUT, GE::KICK_TIMEOUT, "kick_timeout", ""},
};

const EventRow *row_of_ours(int event)
{
    for (const EventRow &e : kEvents)
        if (e.ours == event)
            return &e;
    return nullptr;
}

const EventRow *row_of_theirs(int type)
{
    for (const EventRow &e : kEvents)
        if (e.theirs == type)
            return &e;
    return nullptr;
}

void team_info_to_ssl(const xb::referee_team_t &t, int64_t card_time, ssl::Referee::TeamInfo *o)
{
    o->set_name(t.name);
    o->set_score(clamp_u32(t.score));
    o->set_red_cards(clamp_u32(t.red_cards));
    for (int i = 0; i < t.yellow_card_active && i < 64; i++)
        o->add_yellow_card_times(clamp_u32(card_time));
    o->set_yellow_cards(clamp_u32(t.yellow_cards));
    o->set_timeouts(clamp_u32(t.timeouts));
    o->set_timeout_time(clamp_u32(t.timeout_time));
    o->set_goalkeeper(clamp_u32(t.goalkeeper));
    o->set_foul_counter(clamp_u32(t.foul_counter));
    o->set_max_allowed_bots(clamp_u32(t.max_allowed_bots));
}

int32_t to_i32(uint32_t v) { return v > (uint32_t)INT32_MAX ? INT32_MAX : (int32_t)v; }

void team_info_from_ssl(const ssl::Referee::TeamInfo &t, xb::referee_team_t *o)
{
    o->name = t.name();
    o->score = to_i32(t.score());
    o->red_cards = to_i32(t.red_cards());
    o->yellow_cards = to_i32(t.yellow_cards());
    o->yellow_card_active = t.yellow_card_times_size();
    o->timeouts = to_i32(t.timeouts());
    o->timeout_time = t.timeout_time();
    o->goalkeeper = to_i32(t.goalkeeper());
    o->foul_counter = to_i32(t.foul_counter());
    o->max_allowed_bots = to_i32(t.max_allowed_bots());
}

/* The event's body through reflection: every member we map has a by_team
 * (where it has a team at all) and the robot field of its row. */
void fill_event(const EventRow &row, ssl::Team team, int robot, GE *e)
{
    const google::protobuf::FieldDescriptor *member = GE::descriptor()->FindFieldByName(row.member);
    if (!member)
        return;
    google::protobuf::Message *body = e->GetReflection()->MutableMessage(e, member);
    const google::protobuf::Reflection *rf = body->GetReflection();
    const google::protobuf::Descriptor *d = body->GetDescriptor();
    if (const auto *t = d->FindFieldByName("by_team"))
        rf->SetEnumValue(body, t, team);
    const auto *b = d->FindFieldByName(row.bot);
    if (b && robot >= 0)
        rf->SetUInt32(body, b, (uint32_t)robot);
}

/* Team and robot of a decoded event (-1 where it has none). */
void event_actor(const GE &e, int *team, int *robot)
{
    *team = *robot = -1;
    const EventRow *row = row_of_theirs(e.type());
    const google::protobuf::FieldDescriptor *member =
        row && *row->member ? GE::descriptor()->FindFieldByName(row->member) : nullptr;
    if (!member || !e.GetReflection()->HasField(e, member))
        return;
    const google::protobuf::Message &body = e.GetReflection()->GetMessage(e, member);
    const google::protobuf::Reflection *rf = body.GetReflection();
    const google::protobuf::Descriptor *d = body.GetDescriptor();
    if (const auto *t = d->FindFieldByName("by_team"))
        *team = team_from_ssl(rf->GetEnumValue(body, t));
    const auto *b = d->FindFieldByName(row->bot);
    if (b && rf->HasField(body, b) && valid_id(rf->GetUInt32(body, b)))
        *robot = (int)rf->GetUInt32(body, b);
}

} // namespace

int event_to_ssl_type(int event)
{
    const EventRow *row = row_of_ours(event);
    return row ? row->theirs : GE::UNKNOWN_GAME_EVENT_TYPE;
}

int ssl_type_to_event(int type)
{
    const EventRow *row = row_of_theirs(type);
    return row ? row->ours : R::EVENT_NONE;
}

void referee_to_ssl(const xb::referee_t &r, const RefereeParams &p, ssl::Referee *o, Problems *pr)
{
    o->Clear();
    o->set_source_identifier(p.source_identifier);
    o->set_packet_timestamp(r.utime < 0 ? 0 : (uint64_t)r.utime);
    if (!ssl::Referee::Stage_IsValid(r.stage) || !ssl::Referee::Command_IsValid(r.command)) {
        pr->add("REFEREE stage " + std::to_string(r.stage) + " or command " + std::to_string(r.command) +
                " outside the SSL enums, sent as POST_GAME / HALT");
    }
    o->set_stage(ssl::Referee::Stage_IsValid(r.stage) ? (ssl::Referee::Stage)r.stage : ssl::Referee::POST_GAME);
    o->set_stage_time_left(clamp_i32(r.stage_time_left));
    o->set_command(ssl::Referee::Command_IsValid(r.command) ? (ssl::Referee::Command)r.command : ssl::Referee::HALT);
    o->set_command_counter(clamp_u32(r.command_counter));
    o->set_command_timestamp(r.command_utime < 0 ? 0 : (uint64_t)r.command_utime);
    team_info_to_ssl(r.yellow, p.yellow_card_time, o->mutable_yellow());
    team_info_to_ssl(r.blue, p.yellow_card_time, o->mutable_blue());
    if (r.designated_valid && finite_coord(r.designated_x) && finite_coord(r.designated_y)) {
        o->mutable_designated_position()->set_x((float)(r.designated_x * 1000.0));
        o->mutable_designated_position()->set_y((float)(r.designated_y * 1000.0));
    }
    o->set_blue_team_on_positive_half(r.blue_on_positive_half);
    if (ssl::Referee::Command_IsValid(r.next_command))
        o->set_next_command((ssl::Referee::Command)r.next_command);
    if (r.action_time_left != -1)
        o->set_current_action_time_remaining(clamp_i32(r.action_time_left));
    if (const EventRow *row = row_of_ours(r.event)) {
        GE *e = o->add_game_events();
        e->set_type((GE::Type)row->theirs);
        e->set_created_timestamp(r.command_utime < 0 ? 0 : (uint64_t)r.command_utime);
        fill_event(*row, valid_team(r.event_team) ? team_to_ssl(r.event_team) : ssl::UNKNOWN,
                   valid_id(r.event_robot) ? r.event_robot : -1, e);
    }
    if (!r.reason.empty())
        o->set_status_message(r.reason);
}

bool ssl_to_referee(const ssl::Referee &m, int64_t seq, xb::referee_t *r, Problems *pr)
{
    /* The generated parser keeps an unknown enum number as an unknown field
     * and leaves the default; has_*() tells. */
    if (!m.has_stage() || !m.has_command()) {
        pr->add("SSL referee message with an unknown stage or command");
        return false;
    }
    if (m.packet_timestamp() >= (uint64_t)kMaxUtime || m.command_timestamp() >= (uint64_t)kMaxUtime) {
        pr->add("SSL referee message with a timestamp that is not a time");
        return false;
    }
    *r = xb::referee_t{};
    r->utime = (int64_t)m.packet_timestamp();
    r->seq = seq;
    r->stage = (int8_t)m.stage();
    r->stage_time_left = m.stage_time_left();
    r->command = (int8_t)m.command();
    r->command_counter = to_i32(m.command_counter());
    r->command_utime = (int64_t)m.command_timestamp();
    team_info_from_ssl(m.yellow(), &r->yellow);
    team_info_from_ssl(m.blue(), &r->blue);
    if (m.has_designated_position()) {
        const auto &d = m.designated_position();
        if (std::isfinite(d.x()) && std::isfinite(d.y()) && finite_coord(d.x() * 1e-3) &&
            finite_coord(d.y() * 1e-3)) {
            r->designated_valid = 1;
            r->designated_x = d.x() * 1e-3;
            r->designated_y = d.y() * 1e-3;
        } else {
            pr->add("SSL referee designated position not finite, ignored");
        }
    }
    r->blue_on_positive_half = m.blue_team_on_positive_half();
    r->next_command = m.has_next_command() ? (int8_t)m.next_command() : (int8_t)-1;
    r->event = R::EVENT_NONE;
    r->event_team = -1;
    r->event_robot = -1;
    /* The last game event is the one that caused the command. */
    if (m.game_events_size() > 0) {
        const GE &e = m.game_events(m.game_events_size() - 1);
        r->event = (int16_t)ssl_type_to_event(e.type());
        int team, robot;
        event_actor(e, &team, &robot);
        r->event_team = (int8_t)team;
        r->event_robot = (int8_t)robot;
    }
    r->reason = m.status_message();
    if (r->reason.empty() && m.game_events_size() > 0 && r->event == R::EVENT_NONE) {
        const GE &e = m.game_events(m.game_events_size() - 1);
        r->reason = "SSL game event " + (GE::Type_IsValid(e.type()) ? GE::Type_Name(e.type()) : std::to_string(e.type()));
    }
    r->action_time_left = m.has_current_action_time_remaining() ? m.current_action_time_remaining() : -1;
    r->match_ms = 0;
    return true;
}

} // namespace sslb
