/* One robot of the stand-in: the RoboCon firmware host build (robocon_t on
 * the host HAL) with a first-order drive model per wheel (eq. 3.21:
 * tau dw/dt = K u - w, tau = (m/3) / K_Omega, K = K_U / (K_Omega r), from
 * the firmware's own parameters) integrated into encoder counts, and a log
 * of what the firmware executed, refused and rejected in each step. */
#ifndef STANDIN_ROBOT_H
#define STANDIN_ROBOT_H
#include <stdint.h>
#include <stdio.h>

#include "hal/host/hal_host.h"
#include "robocon.h"

typedef struct {
    robocon_t rc;
    rc_hal_t hal;
    rc_host_t host;
    float tau, gain;      /* drive model */
    float w[3];           /* true wheel speeds, rad/s */
    double angle[3];      /* true wheel angles, rad */
    uint8_t seen_accepted, seen_refused;
    uint32_t seen_decode_errors;
    int64_t executed, refused;
} standin_robot_t;

void standin_robot_init(standin_robot_t *r, uint8_t addr);

/* Advances the drive model by dt with the last PWM, sets millis, steps the firmware. */
void standin_robot_step(standin_robot_t *r, uint32_t millis, float dt);

/* One line per change since the last call: "T_MS NAME exec|refuse|reject ..."
 * with the set-points of the level in force after an execution. */
void standin_robot_log(standin_robot_t *r, FILE *log, uint32_t millis);

/* "Y3" / "B0" */
void standin_robot_name(const standin_robot_t *r, char name[4]);
#endif
