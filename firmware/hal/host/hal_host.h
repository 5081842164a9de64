/* Host HAL: the robot's hardware as a plain struct.  The owner (unit tests,
 * the simulator: one rc_host_t per robot) writes the inputs (encoder counts,
 * light barrier, kicker and battery voltage, millis), pushes received radio
 * bytes, calls robocon_step, then reads the outputs (pwm, dribbler, the last
 * kick pulse, which it resets to 0 after use) and pops the reply bytes.
 * No I/O, no heap; rings drop bytes that do not fit (counted). */
#ifndef RC_HAL_HOST_H
#define RC_HAL_HOST_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "hal/hal.h"

#define RC_HOST_RING 512

typedef struct {
    uint8_t buf[RC_HOST_RING];
    size_t head, len;
    uint32_t dropped;
} rc_host_ring_t;

typedef struct {
    /* outputs of the firmware */
    float pwm[3];           /* duty -1..1 */
    float dribbler;         /* duty 0..1 */
    float kick_pulse_ms;    /* last fired pulse, ms; the reader resets it */
    bool kicker_charging;   /* charger enabled */
    /* inputs to the firmware */
    int32_t encoder[3];     /* cumulative counts */
    bool light_barrier;
    float kicker_voltage;   /* V */
    float battery;          /* V */
    uint32_t millis;
    /* radio */
    rc_host_ring_t rx, tx;
} rc_host_t;

/* Zeroes h (battery at the nominal voltage) and fills *hal_out with functions on h. */
void rc_host_init(rc_host_t *h, rc_hal_t *hal_out);
/* Bytes for the robot's receiver; returns how many fitted. */
size_t rc_host_rx_push(rc_host_t *h, const uint8_t *buf, size_t n);
/* Bytes the robot sent; returns how many were copied. */
size_t rc_host_tx_pop(rc_host_t *h, uint8_t *buf, size_t max);
#endif
