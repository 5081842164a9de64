/* Reset and vector table of the STM32F405 (Cortex-M4F): copies .data,
 * clears .bss, grants the FPU before any float instruction, calls main. */
#include <stdint.h>

#include "regs.h"

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
int main(void);
void rc_reset_handler(void);
void rc_systick_handler(void);
void rc_usart1_handler(void);

static void default_handler(void)
{
    for (;;) /* an unexpected fault or interrupt: stop here for the debugger */
        ;
}

#define RC_VECTORS (16 + 82)

__attribute__((section(".isr_vector"), used)) static void (*const vectors[RC_VECTORS])(void) = {
    [0] = (void (*)(void))(uintptr_t)&_estack,
    [1] = rc_reset_handler,
    [2 ... 14] = default_handler,
    [15] = rc_systick_handler,
    [16 ... 16 + USART1_IRQN - 1] = default_handler,
    [16 + USART1_IRQN] = rc_usart1_handler,
    [16 + USART1_IRQN + 1 ... RC_VECTORS - 1] = default_handler,
};

void rc_reset_handler(void)
{
    uint32_t *src = &_sidata, *dst = &_sdata;
    while (dst < &_edata)
        *dst++ = *src++;
    for (dst = &_sbss; dst < &_ebss; dst++)
        *dst = 0;
    SCB_CPACR |= 0xFu << 20; /* CP10, CP11 full access */
    __asm__ volatile("dsb\n\tisb");
    main();
    for (;;)
        ;
}
