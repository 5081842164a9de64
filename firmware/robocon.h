/* RoboCon (§3.5): the robot controller above the HAL.
 *
 * The caller allocates a robocon_t (no heap), calls robocon_init once and
 * robocon_step every control cycle (1.6 ms, 625 Hz).  One step:
 *   1. drains the radio bytes (hal->radio_read) through the shared deframer
 *      and decoder; packets for this robot or broadcast are executed with the
 *      priorities of §3.5.1 (stop pre-empts, direct commands replace each
 *      other, track elements queue and chain); status requests and ACK
 *      requests are answered at once (hal->radio_write, framed);
 *      a POSE packet corrects the odometry (rc_fusion.h); the odometry frame
 *      is then the field frame;
 *   2. the radio watchdog: no valid packet for watchdog_ms -> level STOP;
 *   3. every 20 ms the path generator (Lissajous, track catalogue);
 *   4. the selected control level down to the PWM duty of each motor;
 *   5. kicker, dribbler and light-barrier automatics.
 * Broadcast commands are executed but never answered (replies would collide).
 * A multi-part command (Lissajous, track element) that repeats one of the
 * last four with the same tag and content within 500 ms is a retransmission
 * after a lost ACK: it is acknowledged again but not executed twice.
 * The ACK's accepted byte is 1 when the command was executed, 0 when refused. */
#ifndef ROBOCON_H
#define ROBOCON_H
#include <stdbool.h>
#include <stdint.h>

#include "hal/hal.h"
#include "rc_aux.h"
#include "rc_dynamics.h"
#include "rc_fusion.h"
#include "rc_lissajous.h"
#include "rc_params.h"
#include "rc_odometry.h"
#include "rc_position.h"
#include "rc_recent.h"
#include "rc_track.h"
#include "rc_wheel.h"
#include "xb_packet.h"
#include "xb_protocol.h"

typedef struct {
    const rc_hal_t *hal;
    uint8_t addr;             /* own address, xb_robot_addr(team, id) */
    rc_params_t prm;
    xb_deframer_t deframer;
    xb_assembler_t assembler;

    uint8_t level;            /* xb_level in force */
    float wheel_cmd[3];       /* VOLTAGE (V) or WHEEL_SPEED (rad/s) set-points */
    float body_ref[3];        /* body velocity set-point: vx, vy (m/s, robot frame), omega */
    float heading_ref;        /* BODY_VELOCITY: heading the commanded omega has turned to, odometry frame */
    rc_wheel_t wheel[3];
    rc_odom_t odom;
    rc_fusion_t fusion;       /* pose corrections into the odometry (XB_CMD_POSE) */
    rc_dyn_t dyn;
    rc_position_t position;
    rc_liss_t liss;
    rc_track_t track;
    uint32_t track_started;   /* track.started when the aux arming was last set */
    rc_aux_t aux;
    rc_pose_t path_origin;    /* odometry pose where the running figure started */
    rc_pose_t path_sp;        /* newest generator set-point, odometry frame */
    float pwm[3];             /* last duty written */

    uint32_t now_ms;          /* hal->millis at this step */
    uint32_t last_rx_ms;      /* last valid packet for us */
    bool watchdog;            /* tripped: motors stopped until the next valid packet */
    uint32_t gen_accum_us;    /* time toward the next 20 ms generator tick */
    uint32_t cycles;
    uint8_t accepted;         /* commands executed, mod 256 */
    uint8_t refused;          /* decoded but refused commands, mod 256 */
    uint32_t decode_errors;   /* packets for us the decoder rejected */
    rc_recent_t recent;       /* last executed multi-part commands */
    uint32_t duplicates;      /* retransmissions acknowledged, not re-executed */
} robocon_t;

void robocon_init(robocon_t *rc, const rc_hal_t *hal, uint8_t addr);
void robocon_step(robocon_t *rc);
void robocon_get_status(const robocon_t *rc, xb_status_basic_t *out);
#endif
