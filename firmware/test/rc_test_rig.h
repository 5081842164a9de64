/* Test rig for the firmware unit tests: one robot (robocon_t + host HAL) on
 * a plant integrated into encoder counts, and a master side that frames
 * commands and decodes the robot's replies.  Plants:
 *   RIG_WHEELS  each drive alone, tau dw/dt = K u - w (eq. 3.20 with the
 *               wheel load lumped into tau = m_eff / K_Omega)
 *   RIG_BODY    the rolling robot of eq. 3.38 (no slip): motor forces of
 *               eq. 3.29 accelerate the rigid body (eq. 3.34), wheels follow
 *               the body through the inverse kinematics. */
#ifndef RC_TEST_RIG_H
#define RC_TEST_RIG_H
#include "hal/host/hal_host.h"
#include "robocon.h"

enum rig_plant { RIG_WHEELS, RIG_BODY };

typedef struct {
    robocon_t rc;
    int plant;             /* rig_plant */
    float body_v[3];       /* RIG_BODY: local velocity, thesis frame */
    rc_hal_t hal;
    rc_host_t host;
    float tau, gain;       /* s, rad/s per V */
    float w[3];            /* true wheel speeds, rad/s */
    double angle[3];       /* true wheel angles, rad */
    uint32_t time_us;      /* rig clock, whole control cycles */
    uint32_t want_us;      /* time asked for by rig_run so far */
    xb_deframer_t master_rx;
    xb_assembler_t master_asm;
    uint8_t tag;
} rc_rig_t;

/* Robot `addr` with the drive model of the default parameters; its mu(s)
 * is made infinitely stiff (mu_peak), as the plants do not slip. */
void rig_init(rc_rig_t *r, uint8_t addr, int plant);
/* One control cycle: plant over 1.6 ms, millis, robocon_step. */
void rig_cycle(rc_rig_t *r);
void rig_run(rc_rig_t *r, float seconds);
/* A zeroed message with the given command code. */
xb_msg_t rig_msg(uint8_t code);
/* Encode m (dst/src filled in: to addr, from the master) and push its frames. */
void rig_send(rc_rig_t *r, xb_msg_t *m, uint8_t dst);
/* Repeat m every 20 ms (the radio's push cycle) for the given time. */
void rig_drive(rc_rig_t *r, xb_msg_t *m, uint8_t dst, float seconds);
/* Next reply from the robot; 1 if one was decoded into *out. */
int rig_reply(rc_rig_t *r, xb_msg_t *out);
/* Runs a Check suite (forking) and returns the exit status for main. */
#include <check.h>
int rig_run_suite(Suite *s);
#endif
