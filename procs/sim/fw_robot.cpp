#include "fw_robot.h"

#include <cmath>

namespace sim {

FwRobot::FwRobot(int team, int id, double counts_per_rad) : counts_per_rad_(counts_per_rad)
{
    rc_host_init(&host_, &hal_);
    robocon_init(&rc_, &hal_, xb_robot_addr(team, id));
}

void FwRobot::receive(const uint8_t *bytes, size_t n) { rc_host_rx_push(&host_, bytes, n); }

FwOutputs FwRobot::step(const FwInputs &in)
{
    for (int i = 0; i < 3; i++) {
        // Quadrature counters wrap at 32 bits, as the hardware timers do.
        const long long c = std::llround(in.wheel_angle[i] * counts_per_rad_);
        host_.encoder[i] = (int32_t)(uint32_t)(unsigned long long)c;
    }
    host_.light_barrier = in.light_barrier;
    host_.kicker_voltage = (float)in.kicker_voltage;
    host_.battery = (float)in.battery;
    host_.millis = in.millis;
    robocon_step(&rc_);
    FwOutputs out;
    for (int i = 0; i < 3; i++)
        out.duty[i] = host_.pwm[i];
    out.dribbler = host_.dribbler;
    out.kick_pulse_ms = host_.kick_pulse_ms;
    host_.kick_pulse_ms = 0;
    out.charging = host_.kicker_charging;
    return out;
}

size_t FwRobot::take_replies(uint8_t *buf, size_t max) { return rc_host_tx_pop(&host_, buf, max); }

}  // namespace sim
