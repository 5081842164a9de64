/* Test rig for the firmware unit tests: one robot (robocon_t + host HAL)
 * with a first-order model of each drive, tau dw/dt = K u - w (the
 * electromechanical model of eq. 3.20 with the wheel load lumped into tau),
 * integrated into encoder counts; and a master side that frames commands
 * and decodes the robot's replies. */
#ifndef RC_TEST_RIG_H
#define RC_TEST_RIG_H
#include "hal/host/hal_host.h"
#include "robocon.h"

typedef struct {
    robocon_t rc;
    rc_hal_t hal;
    rc_host_t host;
    float tau, gain;       /* s, rad/s per V */
    float w[3];            /* true wheel speeds, rad/s */
    double angle[3];       /* true wheel angles, rad */
    uint32_t time_us;
    xb_deframer_t master_rx;
    xb_assembler_t master_asm;
    uint8_t tag;
} rc_rig_t;

/* Robot `addr` with the drive model of the default parameters. */
void rig_init(rc_rig_t *r, uint8_t addr);
/* One control cycle: plant over 1.6 ms, millis, robocon_step. */
void rig_cycle(rc_rig_t *r);
void rig_run(rc_rig_t *r, float seconds);
/* Encode m (dst/src filled in: to addr, from the master) and push its frames. */
void rig_send(rc_rig_t *r, xb_msg_t *m, uint8_t dst);
/* Next reply from the robot; 1 if one was decoded into *out. */
int rig_reply(rc_rig_t *r, xb_msg_t *out);
#endif
