/* The few STM32F405 and Cortex-M4 registers the firmware touches (RM0090). */
#ifndef RC_STM32_REGS_H
#define RC_STM32_REGS_H
#include <stdint.h>

#define REG32(addr) (*(volatile uint32_t *)(uintptr_t)(addr))

/* Cortex-M4 core */
#define SYST_CSR REG32(0xE000E010u)
#define SYST_RVR REG32(0xE000E014u)
#define SYST_CVR REG32(0xE000E018u)
#define NVIC_ISER(n) REG32(0xE000E100u + 4u * (n))
#define SCB_CPACR REG32(0xE000ED88u)

/* RCC and flash interface */
#define RCC_BASE 0x40023800u
#define RCC_CR REG32(RCC_BASE + 0x00u)
#define RCC_PLLCFGR REG32(RCC_BASE + 0x04u)
#define RCC_CFGR REG32(RCC_BASE + 0x08u)
#define RCC_AHB1ENR REG32(RCC_BASE + 0x30u)
#define RCC_APB1ENR REG32(RCC_BASE + 0x40u)
#define RCC_APB2ENR REG32(RCC_BASE + 0x44u)
#define FLASH_ACR REG32(0x40023C00u)

/* GPIO */
#define GPIOA 0x40020000u
#define GPIOB 0x40020400u
#define GPIOC 0x40020800u
#define GPIO_MODER(p) REG32((p) + 0x00u)
#define GPIO_PUPDR(p) REG32((p) + 0x0Cu)
#define GPIO_IDR(p) REG32((p) + 0x10u)
#define GPIO_BSRR(p) REG32((p) + 0x18u)
#define GPIO_AFR(p, n) REG32((p) + 0x20u + 4u * (n))

/* General-purpose timers TIM2..TIM5 */
#define TIM2 0x40000000u
#define TIM3 0x40000400u
#define TIM4 0x40000800u
#define TIM5 0x40000C00u
#define TIM_CR1(t) REG32((t) + 0x00u)
#define TIM_SMCR(t) REG32((t) + 0x08u)
#define TIM_CCMR1(t) REG32((t) + 0x18u)
#define TIM_CCMR2(t) REG32((t) + 0x1Cu)
#define TIM_CCER(t) REG32((t) + 0x20u)
#define TIM_CNT(t) REG32((t) + 0x24u)
#define TIM_PSC(t) REG32((t) + 0x28u)
#define TIM_ARR(t) REG32((t) + 0x2Cu)
#define TIM_CCR(t, ch) REG32((t) + 0x30u + 4u * (ch)) /* ch 1..4 */

/* USART1 */
#define USART1 0x40011000u
#define USART_SR(u) REG32((u) + 0x00u)
#define USART_DR(u) REG32((u) + 0x04u)
#define USART_BRR(u) REG32((u) + 0x08u)
#define USART_CR1(u) REG32((u) + 0x0Cu)
#define USART_SR_RXNE (1u << 5)
#define USART_SR_TXE (1u << 7)
#define USART_SR_ORE (1u << 3)
#define USART_CR1_UE (1u << 13)
#define USART_CR1_RXNEIE (1u << 5)
#define USART_CR1_TE (1u << 3)
#define USART_CR1_RE (1u << 2)
#define USART1_IRQN 37u

/* ADC1 */
#define ADC1 0x40012000u
#define ADC_SR(a) REG32((a) + 0x00u)
#define ADC_CR2(a) REG32((a) + 0x08u)
#define ADC_SMPR2(a) REG32((a) + 0x10u)
#define ADC_SQR3(a) REG32((a) + 0x34u)
#define ADC_DR(a) REG32((a) + 0x4Cu)
#define ADC_CCR REG32(0x40012304u)
#endif
