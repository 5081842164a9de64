/* One robot's controller: the RoboCon firmware on the host HAL (software in
 * the loop).  The simulator writes the sensors (encoders from the wheel
 * angles, light barrier, kicker and battery voltage, millis), runs one
 * 1.6 ms control cycle, and reads the actuators (PWM duty, dribbler, kick
 * pulse) and the reply bytes.  Not copyable or movable: the firmware keeps
 * pointers into it. */
#ifndef SIM_FW_ROBOT_H
#define SIM_FW_ROBOT_H
#include <cstddef>
#include <cstdint>

extern "C" {
#include "hal/host/hal_host.h"
#include "robocon.h"
}

namespace sim {

struct FwInputs {
    double wheel_angle[3];  // rad, integrated wheel rotation
    bool light_barrier;
    double kicker_voltage, battery;
    uint32_t millis;
};

struct FwOutputs {
    double duty[3];       // -1..1
    double dribbler;      // 0..1
    double kick_pulse_ms; // > 0 when the kicker fired in this cycle
    bool charging;
};

class FwRobot {
public:
    FwRobot(int team, int id, double counts_per_wheel_rad);
    FwRobot(const FwRobot &) = delete;
    FwRobot &operator=(const FwRobot &) = delete;

    void receive(const uint8_t *bytes, size_t n);  // radio bytes heard
    FwOutputs step(const FwInputs &in);           // one control cycle
    size_t take_replies(uint8_t *buf, size_t max);
    const robocon_t &controller() const { return rc_; }
    uint32_t rx_dropped() const { return host_.rx.dropped; }

private:
    rc_host_t host_;
    rc_hal_t hal_;
    robocon_t rc_;
    double counts_per_rad_;
};

}  // namespace sim
#endif
