#include "hal_host.h"

#include <string.h>

#include "xb_robot_defaults.h"

static size_t ring_put(rc_host_ring_t *r, const uint8_t *buf, size_t n)
{
    size_t i = 0;
    for (; i < n && r->len < RC_HOST_RING; i++, r->len++)
        r->buf[(r->head + r->len) % RC_HOST_RING] = buf[i];
    r->dropped += (uint32_t)(n - i);
    return i;
}

static size_t ring_get(rc_host_ring_t *r, uint8_t *buf, size_t max)
{
    size_t i = 0;
    for (; i < max && r->len > 0; i++, r->len--) {
        buf[i] = r->buf[r->head];
        r->head = (r->head + 1) % RC_HOST_RING;
    }
    return i;
}

static rc_host_t *H(void *ctx) { return (rc_host_t *)ctx; }

static void set_pwm(void *ctx, int m, float duty)
{
    if (m >= 0 && m < 3)
        H(ctx)->pwm[m] = duty;
}
static int32_t encoder(void *ctx, int m) { return m >= 0 && m < 3 ? H(ctx)->encoder[m] : 0; }
static bool light_barrier(void *ctx) { return H(ctx)->light_barrier; }
static void kicker_charge(void *ctx, bool on) { H(ctx)->kicker_charging = on; }
static float kicker_voltage(void *ctx) { return H(ctx)->kicker_voltage; }
static void kicker_fire(void *ctx, float ms) { H(ctx)->kick_pulse_ms = ms; }
static void dribbler(void *ctx, float duty) { H(ctx)->dribbler = duty; }
static float battery(void *ctx) { return H(ctx)->battery; }
static int radio_read(void *ctx, uint8_t *b) { return (int)ring_get(&H(ctx)->rx, b, 1); }
static void radio_write(void *ctx, const uint8_t *buf, size_t n) { ring_put(&H(ctx)->tx, buf, n); }
static uint32_t millis(void *ctx) { return H(ctx)->millis; }

void rc_host_init(rc_host_t *h, rc_hal_t *hal)
{
    memset(h, 0, sizeof *h);
    h->battery = XB_ROBOT_BATTERY_VOLTAGE;
    *hal = (rc_hal_t){
        .ctx = h,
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

size_t rc_host_rx_push(rc_host_t *h, const uint8_t *buf, size_t n) { return ring_put(&h->rx, buf, n); }
size_t rc_host_tx_pop(rc_host_t *h, uint8_t *buf, size_t max) { return ring_get(&h->tx, buf, max); }
