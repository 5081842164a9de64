/* Commands and simulator control <-> SSL simulation protocol: see ssl_sim_map.h. */
#include "ssl_sim_map.h"

namespace sslb {

namespace {

using C = xb::robot_command_t;

void add_error(ssl::RobotControlResponse *resp, Problems *pr, const std::string &code, const std::string &msg)
{
    ssl::SimulatorError *e = resp->add_errors();
    e->set_code(code);
    e->set_message(msg);
    pr->add(msg);
}

void add_error(ssl::SimulatorResponse *resp, Problems *pr, const std::string &code, const std::string &msg)
{
    ssl::SimulatorError *e = resp->add_errors();
    e->set_code(code);
    e->set_message(msg);
    pr->add(msg);
}

bool speed_ok(double v, double max) { return std::isfinite(v) && std::fabs(v) <= max; }

} // namespace

void commands_to_ssl(const xb::robot_cmd_t &c, const SimParams &p, ssl::RobotControl *out, Problems *pr)
{
    out->Clear();
    for (const C &rc : c.commands) {
        if (!valid_id(rc.id)) {
            pr->add("COMMANDS robot id " + std::to_string(rc.id) + " outside 0..15 left out");
            continue;
        }
        ssl::RobotCommand *o = nullptr;
        if (rc.level == C::LEVEL_BODY_VELOCITY || rc.level == C::LEVEL_STOP) {
            bool stop = rc.level == C::LEVEL_STOP;
            if (!stop && (!std::isfinite(rc.vx) || !std::isfinite(rc.vy) || !std::isfinite(rc.omega))) {
                pr->add("COMMANDS robot " + std::to_string(rc.id) + " with a non-finite velocity left out");
                continue;
            }
            o = out->add_robot_commands();
            ssl::MoveLocalVelocity *v = o->mutable_move_command()->mutable_local_velocity();
            v->set_forward(stop ? 0.0f : (float)rc.vx);
            v->set_left(stop ? 0.0f : (float)rc.vy);
            v->set_angular(stop ? 0.0f : (float)rc.omega);
        } else if (rc.level == C::LEVEL_NONE) {
            o = out->add_robot_commands();
        } else {
            pr->add("COMMANDS robot " + std::to_string(rc.id) + ": control level " + std::to_string(rc.level) +
                    " has no SSL counterpart, left out");
            continue;
        }
        o->set_id((uint32_t)rc.id);
        bool kick = rc.kick_mode == C::KICK_NOW || rc.kick_mode == C::KICK_ON_BARRIER;
        o->set_kick_speed(kick && std::isfinite(rc.kick_speed) && rc.kick_speed > 0 ? (float)rc.kick_speed : 0.0f);
        o->set_kick_angle(0.0f);
        bool drib = rc.dribbler == C::DRIBBLER_ON || rc.dribbler == C::DRIBBLER_AUTO;
        o->set_dribbler_speed(drib ? (float)p.dribbler_rpm : 0.0f);
    }
}

bool ssl_to_commands(const ssl::RobotControl &rc, int team, const SimParams &p, const PoseLookup &pose,
                     int64_t utime, int64_t seq, xb::robot_cmd_t *out, ssl::RobotControlResponse *resp,
                     Problems *pr)
{
    *out = xb::robot_cmd_t{};
    out->utime = utime;
    out->seq = seq;
    out->team = (int8_t)team;
    out->source = p.source;
    out->frame_utime = 0;
    for (const ssl::RobotCommand &c : rc.robot_commands()) {
        const std::string who = "robot " + std::to_string(c.id());
        if (!valid_id(c.id())) {
            add_error(resp, pr, "INVALID_ROBOT_ID", who + ": id outside 0..15");
            continue;
        }
        if ((int)out->commands.size() >= p.max_robots) {
            add_error(resp, pr, "TOO_MANY_ROBOTS", "more than " + std::to_string(p.max_robots) + " robot commands");
            break;
        }
        C o{};
        o.id = (int8_t)c.id();
        o.level = C::LEVEL_NONE;
        if (c.has_move_command()) {
            const ssl::RobotMoveCommand &m = c.move_command();
            double vx = 0, vy = 0, w = 0;
            bool ok = true;
            if (m.has_local_velocity()) {
                vx = m.local_velocity().forward();
                vy = m.local_velocity().left();
                w = m.local_velocity().angular();
            } else if (m.has_global_velocity()) {
                double phi = 0;
                if (!pose(team, c.id(), &phi)) {
                    add_error(resp, pr, "UNKNOWN_POSE", who + ": global velocity, but its pose is not tracked");
                    continue;
                }
                double gx = m.global_velocity().x(), gy = m.global_velocity().y();
                vx = std::cos(phi) * gx + std::sin(phi) * gy;
                vy = -std::sin(phi) * gx + std::cos(phi) * gy;
                w = m.global_velocity().angular();
            } else if (m.has_wheel_velocity()) {
                add_error(resp, pr, "WHEEL_VELOCITY_UNSUPPORTED", who + ": wheel velocities (four wheels) not supported");
                continue;
            } else {
                ok = false; /* an empty move command: kicker and dribbler only */
            }
            if (ok) {
                if (!speed_ok(vx, p.max_speed) || !speed_ok(vy, p.max_speed) || !speed_ok(w, p.max_omega)) {
                    add_error(resp, pr, "INVALID_VELOCITY", who + ": velocity not finite or beyond the limits");
                    continue;
                }
                o.level = C::LEVEL_BODY_VELOCITY;
                o.vx = vx;
                o.vy = vy;
                o.omega = w;
            }
        }
        if (c.has_kick_speed() && c.kick_speed() != 0) {
            if (!std::isfinite(c.kick_speed()) || c.kick_speed() < 0 || c.kick_speed() > p.max_kick) {
                add_error(resp, pr, "INVALID_KICK_SPEED", who + ": kick speed not finite or beyond the limit");
            } else {
                o.kick_mode = C::KICK_ON_BARRIER;
                o.kick_speed = c.kick_speed();
                if (c.kick_angle() != 0)
                    add_error(resp, pr, "CHIP_UNSUPPORTED", who + ": chip kicks not supported, kicked straight");
            }
        }
        if (c.has_dribbler_speed() && std::isfinite(c.dribbler_speed()) && c.dribbler_speed() > 0)
            o.dribbler = C::DRIBBLER_ON;
        out->commands.push_back(o);
    }
    out->num_commands = (int32_t)out->commands.size();
    return out->num_commands > 0;
}

void sim_control_to_ssl(const xb::sim_control_t &c, ssl::SimulatorCommand *out, Problems *pr)
{
    out->Clear();
    ssl::SimulatorControl *sc = out->mutable_control();
    if (c.ball_valid) {
        if (finite_coord(c.ball_x) && finite_coord(c.ball_y) && finite_coord(c.ball_z) && std::isfinite(c.ball_vx) &&
            std::isfinite(c.ball_vy)) {
            ssl::TeleportBall *b = sc->mutable_teleport_ball();
            b->set_x((float)c.ball_x);
            b->set_y((float)c.ball_y);
            b->set_z((float)c.ball_z);
            b->set_vx((float)c.ball_vx);
            b->set_vy((float)c.ball_vy);
            b->set_vz(0.0f);
        } else {
            pr->add("SIM_CONTROL ball with non-finite numbers left out");
        }
    }
    for (const xb::sim_robot_t &r : c.robots) {
        if (!valid_team(r.team) || !valid_id(r.id) || !finite_coord(r.x) || !finite_coord(r.y) ||
            !std::isfinite(r.phi) || !std::isfinite(r.vx) || !std::isfinite(r.vy) || !std::isfinite(r.omega)) {
            pr->add("SIM_CONTROL robot with a bad team, id or non-finite pose left out");
            continue;
        }
        ssl::TeleportRobot *t = sc->add_teleport_robot();
        t->mutable_id()->set_id((uint32_t)r.id);
        t->mutable_id()->set_team(team_to_ssl(r.team));
        t->set_x((float)r.x);
        t->set_y((float)r.y);
        t->set_orientation((float)r.phi);
        t->set_v_x((float)r.vx);
        t->set_v_y((float)r.vy);
        t->set_v_angular((float)r.omega);
    }
}

bool ssl_to_sim_control(const ssl::SimulatorCommand &cmd, int64_t utime, int64_t seq, xb::sim_control_t *out,
                        ssl::SimulatorResponse *resp, Problems *pr)
{
    *out = xb::sim_control_t{};
    out->utime = utime;
    out->seq = seq;
    if (cmd.has_config())
        add_error(resp, pr, "CONFIG_UNSUPPORTED", "simulator configuration is not supported");
    const ssl::SimulatorControl &c = cmd.control();
    if (c.has_simulation_speed())
        add_error(resp, pr, "SPEED_UNSUPPORTED", "simulation speed is set by the sim's --speed, not supported here");
    if (c.has_teleport_ball()) {
        const ssl::TeleportBall &b = c.teleport_ball();
        if (b.by_force() || b.teleport_safely())
            add_error(resp, pr, "BALL_MODE_UNSUPPORTED", "ball teleport by force or safely not supported");
        if (b.has_vz() && b.vz() != 0)
            add_error(resp, pr, "BALL_VZ_UNSUPPORTED", "vertical ball velocity not supported, set to 0");
        if (!b.has_x() || !b.has_y()) {
            add_error(resp, pr, "BALL_POSITION_MISSING", "ball teleport without x and y not supported");
        } else if (!finite_coord(b.x()) || !finite_coord(b.y()) || (b.has_z() && !finite_coord(b.z())) ||
                   !std::isfinite(b.vx()) || !std::isfinite(b.vy())) {
            add_error(resp, pr, "INVALID_BALL", "ball teleport with non-finite or far-off numbers");
        } else if (!b.by_force()) {
            out->ball_valid = 1;
            out->ball_x = b.x();
            out->ball_y = b.y();
            out->ball_z = b.has_z() ? (double)b.z() : 0.0;
            out->ball_vx = b.vx();
            out->ball_vy = b.vy();
        }
    }
    for (const ssl::TeleportRobot &t : c.teleport_robot()) {
        int team = team_from_ssl(t.id().team());
        const std::string who = "teleport of robot " + std::to_string(t.id().id());
        if (team < 0 || !t.id().has_id() || !valid_id(t.id().id())) {
            add_error(resp, pr, "INVALID_ROBOT_ID", who + ": no team or an id outside 0..15");
            continue;
        }
        if (t.by_force() || (t.has_present() && !t.present())) {
            add_error(resp, pr, "ROBOT_MODE_UNSUPPORTED", who + ": removing or moving by force not supported");
            continue;
        }
        if (!t.has_x() || !t.has_y() || !t.has_orientation()) {
            add_error(resp, pr, "ROBOT_POSE_MISSING", who + ": needs x, y and orientation");
            continue;
        }
        if (!finite_coord(t.x()) || !finite_coord(t.y()) || !std::isfinite(t.orientation()) ||
            !std::isfinite(t.v_x()) || !std::isfinite(t.v_y()) || !std::isfinite(t.v_angular())) {
            add_error(resp, pr, "INVALID_ROBOT_POSE", who + ": non-finite or far-off numbers");
            continue;
        }
        xb::sim_robot_t r{};
        r.team = (int8_t)team;
        r.id = (int8_t)t.id().id();
        r.x = t.x();
        r.y = t.y();
        r.phi = std::remainder((double)t.orientation(), 2 * M_PI);
        r.vx = t.v_x();
        r.vy = t.v_y();
        r.omega = t.v_angular();
        out->robots.push_back(r);
    }
    out->num_robots = (int32_t)out->robots.size();
    return out->ball_valid || out->num_robots > 0;
}

} // namespace sslb
