/* libFuzzer target: any bytes as an OBJECTS message through the checked
 * decoder with finite values (as the harness hands them over) into control's
 * pose step — the robot's state checked for range (xb_sane.h), the pose
 * sequence towards 0,0,0 ticked on every frame.  Every command must be a
 * body velocity within the pose step's limits or a stop: an OBJECTS pose of
 * 1e300 m never makes the robot drive at full speed. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "control_run.h"
#include "fuzz_records.h"
#include "xb_msg_types.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static script_t script;
    static int ready;
    if (!ready++) {
        char *words[] = {"poses", "0,0,0", "1,0,90"};
        char err[200];
        script.n = 1;
        must(script_parse_step(3, words, 60, &script.step[0], err, sizeof err) == 0);
    }
    control_run_t run;
    control_run_init(&run, &script);
    int64_t now = 1000000;
    xb_objects_t m_buf;
    size_t at = 0;
    for (int got; (got = fuzz_next_msg(&xb_msg_objects_t, data, size, &at, &m_buf)) >= 0; now += 20000) {
        if (got == 0) {
            char why[200];
            if (control_run_objects(&run, &m_buf, 0, 0, now, why, sizeof why) > 0)
                must(isfinite(run.robot.x) && fabs(run.robot.x) <= 10 && fabs(run.robot.y) <= 10);
            xb_msg_free(&xb_msg_objects_t, &m_buf);
        }
        xb_robot_command_t cmd;
        if (!control_run_tick(&run, now, &cmd))
            break;
        must(cmd.level == XB_ROBOT_COMMAND_T_LEVEL_STOP || cmd.level == XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY);
        must(isfinite(cmd.vx) && isfinite(cmd.vy) && isfinite(cmd.omega));
        must(hypot(cmd.vx, cmd.vy) <= run.limits.v_max + 1e-9 && fabs(cmd.omega) <= run.limits.w_max + 1e-9);
    }
    return 0;
}
