#include "rc_test_rig.h"

#include <math.h>
#include <string.h>

void rig_init(rc_rig_t *r, uint8_t addr)
{
    memset(r, 0, sizeof *r);
    rc_host_init(&r->host, &r->hal);
    robocon_init(&r->rc, &r->hal, addr);
    /* Drive of one wheel carrying a third of the robot: tau = m_eff / K_Omega,
     * static gain K_U / (K_Omega r) (eq. 3.21 with the derived coefficients). */
    const rc_params_t *p = &r->rc.prm;
    float m_eff = p->mass / 3.0f + p->k_j;
    r->tau = m_eff / p->k_omega;
    r->gain = p->k_u / (p->k_omega * p->wheel_r);
    xb_deframer_init(&r->master_rx);
    xb_assembler_init(&r->master_asm);
}

void rig_cycle(rc_rig_t *r)
{
    const rc_params_t *p = &r->rc.prm;
    float dt = p->dt;
    for (int i = 0; i < 3; i++) {
        float u = r->host.pwm[i] * r->host.battery;
        /* Exact discretisation of the first-order lag over one cycle. */
        float a = expf(-dt / r->tau);
        float w0 = r->w[i];
        r->w[i] = r->gain * u + (w0 - r->gain * u) * a;
        r->angle[i] += (double)(0.5f * (w0 + r->w[i]) * dt);
        r->host.encoder[i] = (int32_t)floor(r->angle[i] / (double)p->rad_per_count);
    }
    r->time_us += p->cycle_us;
    r->host.millis = r->time_us / 1000u;
    robocon_step(&r->rc);
}

void rig_run(rc_rig_t *r, float seconds)
{
    int n = (int)lroundf(seconds / r->rc.prm.dt);
    for (int i = 0; i < n; i++)
        rig_cycle(r);
}

void rig_send(rc_rig_t *r, xb_msg_t *m, uint8_t dst)
{
    xb_packet_t pk[XB_MAX_PARTS];
    m->dst = dst;
    m->src = XB_ADDR_MASTER;
    int n = xb_encode(m, r->tag++ & 3u, pk);
    for (int i = 0; i < n; i++) {
        uint8_t f[XB_FRAME_LEN];
        xb_frame_packet(&pk[i], f);
        rc_host_rx_push(&r->host, f, sizeof f);
    }
}

int rig_reply(rc_rig_t *r, xb_msg_t *out)
{
    uint8_t b;
    xb_packet_t p;
    while (rc_host_tx_pop(&r->host, &b, 1) == 1)
        if (xb_deframer_push(&r->master_rx, b, &p) == 1 && xb_decode(&r->master_asm, &p, out) == 1)
            return 1;
    return 0;
}
