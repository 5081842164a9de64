/* HAL of the STM32F405 board (bare metal, no vendor library).
 *
 *   clock     168 MHz from the HSI through the PLL (bounded waits: QEMU's
 *             netduinoplus2 has no RCC model and never reports ready)
 *   SysTick   5 kHz: millis, the 1.6 ms control tick, kick pulse timing,
 *             and the USART transmit queue (one byte per tick when TXE;
 *             QEMU raises no TXE interrupt, so no interrupt-driven TX)
 *   USART1    PA9 TX / PA10 RX, 115200 8N1, RXNE interrupt into a ring
 *   motors    TIM3 CH1..CH3 PWM (PA6, PA7, PB0) 20 kHz, direction PC0..PC2
 *   dribbler  TIM3 CH4 PWM (PB1)
 *   encoders  TIM2 (PA15/PB3), TIM5 (PA0/PA1) 32 bit; TIM4 (PB6/PB7) 16 bit,
 *             extended in software; quadrature x4
 *   barrier   PC4 input, high while the ball interrupts the beam
 *   kicker    charger enable PC5, fire PC6 (pulse timed by SysTick, 0.2 ms)
 *   ADC1      PA2 kicker voltage (divider 1:100), PA3 battery (1:11), converted
 *             alternately in the background (SysTick collects the result),
 *             so no HAL call waits for the converter
 * The pin assignment is ours (the thesis names none). */
#ifndef RC_HAL_STM32_H
#define RC_HAL_STM32_H
#include <stdbool.h>
#include <stdint.h>

#include "hal/hal.h"

#define RC_STM32_RING 256 /* power of two */
#define RC_STM32_TICK_HZ 5000u /* 0.2 ms: 8 ticks per 1.6 ms control cycle */

typedef struct {
    volatile uint8_t rx[RC_STM32_RING], tx[RC_STM32_RING];
    volatile uint16_t rx_head, rx_tail, tx_head, tx_tail;
    volatile uint32_t ticks;          /* 1 / RC_STM32_TICK_HZ */
    volatile uint32_t kick_off_tick;  /* fire pin low again at this tick */
    volatile bool kicking;
    volatile uint32_t rx_dropped;
    volatile uint16_t adc_raw[2];     /* last conversions: kicker (IN2), battery (IN3) */
    volatile uint8_t adc_ch;          /* 0 kicker, 1 battery: being converted */
    uint16_t enc4_last;
    int32_t enc4;
} rc_stm32_t;

/* Clock, pins, timers, USART, ADC, SysTick; fills *hal. */
void rc_stm32_init(rc_stm32_t *s, rc_hal_t *hal);
/* Blocking write for the boot banner (before the control loop runs). */
void rc_stm32_puts(rc_stm32_t *s, const char *text);
#endif
