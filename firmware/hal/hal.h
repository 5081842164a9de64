/* RoboCon hardware abstraction: everything the controller touches.
 * Two implementations: hal/host (unit tests and every robot simulated by
 * `sim`) and hal/stm32f405 (the Cortex-M4F board).  Every function gets the
 * implementation's own ctx pointer; none may block. */
#ifndef RC_HAL_H
#define RC_HAL_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define RC_MOTORS 3

typedef struct {
    void *ctx;
    /* Motor bridge duty cycle, -1..1 of the battery voltage, per motor 0..2. */
    void (*set_pwm)(void *ctx, int motor, float duty);
    /* Cumulative quadrature counts of motor 0..2 (wraps at 2^31). */
    int32_t (*encoder)(void *ctx, int motor);
    /* Ball light barrier: true while the ball interrupts it. */
    bool (*light_barrier)(void *ctx);
    /* Kicker: enable the charger, read the capacitor voltage, fire a pulse
     * of the given length (ms; longer = stronger kick). */
    void (*kicker_charge)(void *ctx, bool on);
    float (*kicker_voltage)(void *ctx);
    void (*kicker_fire)(void *ctx, float pulse_ms);
    /* Dribbler motor duty 0..1. */
    void (*dribbler)(void *ctx, float duty);
    /* Drive battery voltage, volts. */
    float (*battery)(void *ctx);
    /* Radio modem: read one received byte (1) or none (0); queue bytes to send. */
    int (*radio_read)(void *ctx, uint8_t *byte);
    void (*radio_write)(void *ctx, const uint8_t *buf, size_t len);
    /* Free-running millisecond tick. */
    uint32_t (*millis)(void *ctx);
} rc_hal_t;
#endif
