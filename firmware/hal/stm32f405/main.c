/* RoboCon on the STM32F405: board init, boot banner, then one robocon_step
 * every 1.6 ms (8 SysTick ticks), sleeping in between.  The robot's
 * address comes from the build (RC_TEAM, RC_ID). */
#include <stdint.h>

#include "hal_stm32.h"
#include "robocon.h"
#include "xb_robot_defaults.h"

#ifndef RC_TEAM
#define RC_TEAM 0
#endif
#ifndef RC_ID
#define RC_ID 0
#endif

#define RC_CYCLE_TICKS ((uint32_t)(XB_ROBOT_LOOP_PERIOD * (float)RC_STM32_TICK_HZ + 0.5f))

static rc_stm32_t board_state;
static robocon_t robot;

static void hex2(char *out, uint8_t v)
{
    const char *d = "0123456789abcdef";
    out[0] = d[v >> 4];
    out[1] = d[v & 15u];
}

int main(void)
{
    rc_hal_t hal;
    rc_stm32_init(&board_state, &hal);
    uint8_t addr = xb_robot_addr(RC_TEAM, RC_ID);
    robocon_init(&robot, &hal, addr);
    char banner[] = "RoboCon stm32f405 addr 0x00 ready\r\n";
    hex2(banner + 25, addr);
    rc_stm32_puts(&board_state, banner);
    uint32_t next = board_state.ticks + RC_CYCLE_TICKS;
    for (;;) {
        while ((int32_t)(board_state.ticks - next) < 0)
            __asm__ volatile("wfi");
        next += RC_CYCLE_TICKS;
        robocon_step(&robot);
    }
}
