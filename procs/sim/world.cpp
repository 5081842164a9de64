#include "world.h"

#include <algorithm>
#include <cmath>

namespace sim {

namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kBarrierDepth = 0.015;  // m the ball may sit ahead of the plate and still cut the beam
constexpr double kBarrierHalfWidth = 0.03;
constexpr double kDribblerOn = 0.1;      // duty above which the dribbler holds the ball

}  // namespace

Vec2 ball_in_robot(const SimRobot &r, const BallState &b)
{
    const Vec3 o = robot_pose(r.model, r.state);
    return robot_rotation(r.state).transpose() * (b.pos - o.head<2>());
}

World::World(const WorldParams &wp, const xb_field_params_t &field)
    : wp_(wp), field_(field), walls_(field_walls(field))
{
    wp_.ball.radius = field.ball_radius;
    wp_.ball.mass = field.ball_mass;
}

int World::add_robot(int team, int id, const xb_robot_params_t &p, Drive drive, double x, double y, double phi)
{
    auto r = std::make_unique<SimRobot>();
    r->team = team;
    r->id = id;
    r->drive = drive;
    r->model = make_robot_model(p);
    robot_place(r->model, r->state, x, y, phi);
    r->kicker_voltage = p.kicker.voltage;
    if (drive == Drive::FIRMWARE)
        r->fw = std::make_unique<FwRobot>(team, id, p.motor.encoder_cpr * p.motor.gear_ratio / kTwoPi);
    robots_.push_back(std::move(r));
    return (int)robots_.size() - 1;
}

void World::radio_input(const uint8_t *bytes, size_t n)
{
    for (auto &r : robots_)
        if (r->fw)
            r->fw->receive(bytes, n);
}

std::vector<uint8_t> World::take_replies()
{
    std::vector<uint8_t> out;
    out.swap(replies_);
    return out;
}

double World::kick_speed(const SimRobot &r, double pulse_ms, double volts) const
{
    const auto &k = r.model.p.kicker;
    // §3.2.2: 1.8 m/s at 25 V, 3.7 m/s at 160 V; linear between, proportional below.
    double full;
    if (volts <= k.voltage)
        full = k.ball_speed * std::max(volts, 0.0) / k.voltage;
    else
        full = k.ball_speed +
               (k.ball_speed_max - k.ball_speed) * (volts - k.voltage) / (wp_.kicker.max_voltage - k.voltage);
    // The solenoid's energy grows with the pulse length: speed with its root.
    return full * std::sqrt(std::clamp(pulse_ms / wp_.kicker.full_pulse_ms, 0.0, 1.0));
}

bool World::kick(SimRobot &r, double v)
{
    if (!r.light_barrier)
        return false;
    const Vec3 o = robot_pose(r.model, r.state), vel = robot_velocity(r.model, r.state);
    const Vec2 heading(std::cos(o(2)), std::sin(o(2)));
    ball_.held = false;
    ball_.vel = vel.head<2>() + v * heading;
    ball_.roll_vel = Vec2::Zero();  // the plate hits the ball centre: no spin
    r.last_kick_speed = v;
    return true;
}

void World::update_sensors()
{
    for (auto &r : robots_) {
        const Vec2 p = ball_in_robot(*r, ball_);
        r->light_barrier = p.x() > wp_.front - 0.005 && p.x() < wp_.front + wp_.ball.radius + kBarrierDepth &&
                           std::fabs(p.y()) < kBarrierHalfWidth;
    }
}

void World::control_cycle()
{
    uint8_t buf[256];
    for (auto &rp : robots_) {
        SimRobot &r = *rp;
        if (r.drive != Drive::FIRMWARE || !r.fw)
            continue;
        FwInputs in;
        for (int i = 0; i < 3; i++)
            in.wheel_angle[i] = r.state.wheel_angle(i);
        in.light_barrier = r.light_barrier;
        in.kicker_voltage = r.kicker_voltage;
        in.battery = r.model.p.battery_voltage;
        in.millis = (uint32_t)(t_us_ / 1000);
        const FwOutputs out = r.fw->step(in);
        for (int i = 0; i < 3; i++)
            r.voltage(i) = std::clamp(out.duty[i], -1.0, 1.0) * in.battery;
        r.dribbler = out.dribbler;
        r.charging = out.charging;
        if (out.kick_pulse_ms > 0) {
            const double v = kick_speed(r, out.kick_pulse_ms, r.kicker_voltage);
            if (kick(r, v))
                r.kicker_voltage *= 1 - wp_.kicker.drain * std::min(out.kick_pulse_ms / wp_.kicker.full_pulse_ms, 1.0);
        }
        for (size_t n; (n = r.fw->take_replies(buf, sizeof buf)) > 0;)
            replies_.insert(replies_.end(), buf, buf + n);
    }
}

// The dribbler holds a ball that touches the plate: the ball rides at the
// plate with the robot's surface velocity until the dribbler stops.
void World::actuate_ball(SimRobot &r)
{
    if (r.dribbler <= kDribblerOn || !r.light_barrier)
        return;
    const Vec3 o = robot_pose(r.model, r.state), v = robot_velocity(r.model, r.state);
    const Vec2 p = ball_in_robot(r, ball_);
    const Vec2 at(wp_.front + wp_.ball.radius, std::clamp(p.y(), -0.02, 0.02));
    const Vec2 arm = robot_rotation(r.state) * at;
    ball_.pos = o.head<2>() + arm;
    ball_.vel = v.head<2>() + v(2) * Vec2(-arm.y(), arm.x());
    ball_.roll_vel = ball_.vel;
    ball_.held = true;
}

void World::step()
{
    if (t_us_ % wp_.control_us == 0) {
        update_sensors();
        control_cycle();
    }
    const double dt = wp_.step_us * 1e-6;
    bool holding = false;
    for (auto &rp : robots_) {
        SimRobot &r = *rp;
        step_dynamic(r.model, r.state, r.voltage, dt);
        const auto &k = r.model.p.kicker;
        if (r.charging)
            r.kicker_voltage = std::min(k.voltage, r.kicker_voltage + k.voltage / k.recharge_time * dt);
        actuate_ball(r);
        holding = holding || (r.dribbler > kDribblerOn && r.light_barrier);
    }
    ball_.held = holding;
    ball_step(wp_.ball, ball_, dt);
    collide();
    t_us_ += wp_.step_us;
    contacts_.observe(*this);
}

void World::run_until(int64_t t_us)
{
    while (t_us_ < t_us)
        step();
}

}  // namespace sim
