#include "hal_stm32.h"

#include <stddef.h>

#include "regs.h"

#define RC_SYSCLK 168000000u
#define RC_PCLK2 84000000u
#define RC_BAUD 115200u
#define RC_PWM_HZ 20000u
#define RC_TIMCLK 84000000u /* APB1 timers: 2 x 42 MHz */
#define RC_READY_SPINS 100000u
#define RC_ADC_VREF 3.3f

/* The interrupt handlers have no argument; this is the one board instance. */
static rc_stm32_t *board;

static bool wait_bit(volatile uint32_t *reg, uint32_t mask)
{
    for (uint32_t i = 0; i < RC_READY_SPINS; i++)
        if (*reg & mask)
            return true;
    return false;
}

static void clock_init(void)
{
    FLASH_ACR = (1u << 8) | (1u << 9) | (1u << 10) | 5u; /* prefetch, caches, 5 wait states */
    /* HSI 16 MHz / M 16 * N 336 / P 2 = 168 MHz; Q 7 -> 48 MHz; source HSI. */
    RCC_PLLCFGR = 16u | (336u << 6) | (0u << 16) | (7u << 24);
    RCC_CR |= 1u << 24; /* PLLON */
    if (wait_bit(&RCC_CR, 1u << 25)) {
        RCC_CFGR = (5u << 10) | (4u << 13) | 2u; /* APB1 /4, APB2 /2, SYSCLK = PLL */
        wait_bit(&RCC_CFGR, 2u << 2);
    }
    /* No PLL lock (QEMU): run on; QEMU's SysTick assumes 168 MHz anyway. */
    RCC_AHB1ENR |= 0x7u;                        /* GPIOA..C */
    RCC_APB1ENR |= 0xFu;                        /* TIM2..TIM5 */
    RCC_APB2ENR |= (1u << 4) | (1u << 8);       /* USART1, ADC1 */
}

static void pin_mode(uint32_t port, int pin, uint32_t mode, uint32_t af)
{
    GPIO_MODER(port) = (GPIO_MODER(port) & ~(3u << (2 * pin))) | (mode << (2 * pin));
    if (mode == 2u) {
        int n = pin / 8, sh = 4 * (pin % 8);
        GPIO_AFR(port, n) = (GPIO_AFR(port, n) & ~(0xFu << sh)) | (af << sh);
    }
}

static void pins_init(void)
{
    pin_mode(GPIOA, 9, 2u, 7u);  /* USART1 TX */
    pin_mode(GPIOA, 10, 2u, 7u); /* USART1 RX */
    pin_mode(GPIOA, 6, 2u, 2u);  /* TIM3 CH1 */
    pin_mode(GPIOA, 7, 2u, 2u);  /* TIM3 CH2 */
    pin_mode(GPIOB, 0, 2u, 2u);  /* TIM3 CH3 */
    pin_mode(GPIOB, 1, 2u, 2u);  /* TIM3 CH4 */
    pin_mode(GPIOA, 15, 2u, 1u); /* TIM2 CH1 */
    pin_mode(GPIOB, 3, 2u, 1u);  /* TIM2 CH2 */
    pin_mode(GPIOA, 0, 2u, 2u);  /* TIM5 CH1 */
    pin_mode(GPIOA, 1, 2u, 2u);  /* TIM5 CH2 */
    pin_mode(GPIOB, 6, 2u, 2u);  /* TIM4 CH1 */
    pin_mode(GPIOB, 7, 2u, 2u);  /* TIM4 CH2 */
    for (int p = 0; p <= 2; p++)
        pin_mode(GPIOC, p, 1u, 0u); /* motor direction */
    pin_mode(GPIOC, 4, 0u, 0u);     /* light barrier */
    pin_mode(GPIOC, 5, 1u, 0u);     /* charger enable */
    pin_mode(GPIOC, 6, 1u, 0u);     /* kicker fire */
    pin_mode(GPIOA, 2, 3u, 0u);     /* ADC IN2 */
    pin_mode(GPIOA, 3, 3u, 0u);     /* ADC IN3 */
}

static void timers_init(void)
{
    TIM_PSC(TIM3) = 0;
    TIM_ARR(TIM3) = RC_TIMCLK / RC_PWM_HZ - 1u;
    TIM_CCMR1(TIM3) = (6u << 4) | (1u << 3) | (6u << 12) | (1u << 11); /* PWM mode 1, preload */
    TIM_CCMR2(TIM3) = (6u << 4) | (1u << 3) | (6u << 12) | (1u << 11);
    TIM_CCER(TIM3) = 0x1111u;
    TIM_CR1(TIM3) = 1u;
    const uint32_t enc[3] = {TIM2, TIM5, TIM4};
    for (int i = 0; i < 3; i++) {
        TIM_SMCR(enc[i]) = 3u;                  /* encoder mode 3: both edges of both inputs */
        TIM_CCMR1(enc[i]) = (1u << 0) | (1u << 8); /* CC1 <- TI1, CC2 <- TI2 */
        TIM_ARR(enc[i]) = 0xFFFFFFFFu;
        TIM_CNT(enc[i]) = 0;
        TIM_CR1(enc[i]) = 1u;
    }
}

static void usart_init(void)
{
    USART_BRR(USART1) = (RC_PCLK2 + RC_BAUD / 2u) / RC_BAUD;
    USART_CR1(USART1) = USART_CR1_UE | USART_CR1_TE | USART_CR1_RE | USART_CR1_RXNEIE;
    NVIC_ISER(USART1_IRQN / 32u) = 1u << (USART1_IRQN % 32u);
}

static const uint32_t adc_channel[2] = {2u, 3u};

static void adc_start(uint8_t ch)
{
    ADC_SQR3(ADC1) = adc_channel[ch];
    ADC_CR2(ADC1) |= 1u << 30; /* SWSTART */
}

/* SysTick: collect a finished conversion and start the other channel. */
static void adc_poll(rc_stm32_t *s)
{
    if (!(ADC_SR(ADC1) & (1u << 1)))
        return;
    s->adc_raw[s->adc_ch] = (uint16_t)(ADC_DR(ADC1) & 0xFFFu);
    s->adc_ch ^= 1u;
    adc_start(s->adc_ch);
}

static void adc_init(void)
{
    ADC_CCR = 1u << 16;                      /* ADC clock PCLK2 / 4 = 21 MHz (max 36) */
    ADC_SMPR2(ADC1) = (7u << 6) | (7u << 9); /* longest sampling on IN2, IN3 */
    ADC_CR2(ADC1) = 1u;                      /* ADON */
    adc_start(0);
}

void rc_usart1_handler(void)
{
    rc_stm32_t *s = board;
    while (USART_SR(USART1) & (USART_SR_RXNE | USART_SR_ORE)) {
        uint8_t b = (uint8_t)USART_DR(USART1); /* reading DR also clears an overrun */
        uint16_t next = (uint16_t)((s->rx_head + 1u) & (RC_STM32_RING - 1u));
        if (next == s->rx_tail) {
            s->rx_dropped++;
        } else {
            s->rx[s->rx_head] = b;
            s->rx_head = next;
        }
    }
}

void rc_systick_handler(void)
{
    rc_stm32_t *s = board;
    s->ticks++;
    if (s->kicking && (int32_t)(s->ticks - s->kick_off_tick) >= 0) {
        GPIO_BSRR(GPIOC) = 1u << (6 + 16);
        s->kicking = false;
    }
    adc_poll(s);
    if (s->tx_tail != s->tx_head && (USART_SR(USART1) & USART_SR_TXE)) {
        USART_DR(USART1) = s->tx[s->tx_tail];
        s->tx_tail = (uint16_t)((s->tx_tail + 1u) & (RC_STM32_RING - 1u));
    }
}

/* ---- rc_hal_t functions ---- */

static rc_stm32_t *S(void *ctx) { return (rc_stm32_t *)ctx; }

static void set_pwm(void *ctx, int m, float duty)
{
    (void)ctx;
    if (m < 0 || m > 2)
        return;
    float mag = duty < 0.0f ? -duty : duty;
    if (mag > 1.0f)
        mag = 1.0f;
    GPIO_BSRR(GPIOC) = duty < 0.0f ? (1u << m) : (1u << (m + 16));
    TIM_CCR(TIM3, m + 1) = (uint32_t)(mag * (float)TIM_ARR(TIM3));
}

static int32_t encoder(void *ctx, int m)
{
    rc_stm32_t *s = S(ctx);
    if (m == 0)
        return (int32_t)TIM_CNT(TIM2);
    if (m == 1)
        return (int32_t)TIM_CNT(TIM5);
    uint16_t now = (uint16_t)TIM_CNT(TIM4);
    s->enc4 += (int16_t)(uint16_t)(now - s->enc4_last);
    s->enc4_last = now;
    return s->enc4;
}

static bool light_barrier(void *ctx)
{
    (void)ctx;
    return (GPIO_IDR(GPIOC) & (1u << 4)) != 0;
}

static void kicker_charge(void *ctx, bool on)
{
    (void)ctx;
    GPIO_BSRR(GPIOC) = on ? (1u << 5) : (1u << (5 + 16));
}

static float adc_volts(const rc_stm32_t *s, int ch) { return (float)s->adc_raw[ch] * (RC_ADC_VREF / 4095.0f); }

static float kicker_voltage(void *ctx) { return adc_volts(S(ctx), 0) * 100.0f; }

static void kicker_fire(void *ctx, float ms)
{
    rc_stm32_t *s = S(ctx);
    if (ms <= 0.0f || s->kicking)
        return;
    s->kick_off_tick = s->ticks + (uint32_t)(ms * (float)(RC_STM32_TICK_HZ / 1000u)) + 1u;
    s->kicking = true;
    GPIO_BSRR(GPIOC) = 1u << 6;
}

static void dribbler(void *ctx, float duty)
{
    (void)ctx;
    if (duty < 0.0f)
        duty = 0.0f;
    if (duty > 1.0f)
        duty = 1.0f;
    TIM_CCR(TIM3, 4) = (uint32_t)(duty * (float)TIM_ARR(TIM3));
}

static float battery(void *ctx) { return adc_volts(S(ctx), 1) * 11.0f; }

static int radio_read(void *ctx, uint8_t *b)
{
    rc_stm32_t *s = S(ctx);
    if (s->rx_tail == s->rx_head)
        return 0;
    *b = s->rx[s->rx_tail];
    s->rx_tail = (uint16_t)((s->rx_tail + 1u) & (RC_STM32_RING - 1u));
    return 1;
}

static void radio_write(void *ctx, const uint8_t *buf, size_t n)
{
    rc_stm32_t *s = S(ctx);
    for (size_t i = 0; i < n; i++) {
        uint16_t next = (uint16_t)((s->tx_head + 1u) & (RC_STM32_RING - 1u));
        if (next == s->tx_tail)
            return; /* queue full: the rest of this reply is lost, the master polls again */
        s->tx[s->tx_head] = buf[i];
        s->tx_head = next;
    }
}

static uint32_t millis(void *ctx) { return S(ctx)->ticks / (RC_STM32_TICK_HZ / 1000u); }

void rc_stm32_init(rc_stm32_t *s, rc_hal_t *hal)
{
    board = s;
    clock_init();
    pins_init();
    timers_init();
    adc_init();
    usart_init();
    SYST_RVR = RC_SYSCLK / RC_STM32_TICK_HZ - 1u;
    SYST_CVR = 0;
    SYST_CSR = 7u; /* processor clock, interrupt, enable */
    *hal = (rc_hal_t){
        .ctx = s,
        .set_pwm = set_pwm,
        .encoder = encoder,
        .light_barrier = light_barrier,
        .kicker_charge = kicker_charge,
        .kicker_voltage = kicker_voltage,
        .kicker_fire = kicker_fire,
        .dribbler = dribbler,
        .battery = battery,
        .radio_read = radio_read,
        .radio_write = radio_write,
        .millis = millis,
    };
}

void rc_stm32_puts(rc_stm32_t *s, const char *text)
{
    (void)s;
    for (; *text; text++) {
        wait_bit(&USART_SR(USART1), USART_SR_TXE);
        USART_DR(USART1) = (uint8_t)*text;
    }
}
