#include "rc_test_rig.h"

#include <math.h>
#include <string.h>

#include "xb_kinematics.h"

void rig_init(rc_rig_t *r, uint8_t addr, int plant)
{
    memset(r, 0, sizeof *r);
    r->plant = plant;
    rc_host_init(&r->host, &r->hal);
    robocon_init(&r->rc, &r->hal, addr);
    /* The plants roll without slip: tell the controller to expect none
     * (test_sim_firmware drives it against a slipping model). */
    r->rc.prm.mu_peak = 1e6f;
    /* Drive of one wheel carrying a third of the robot: tau = m_eff / K_Omega,
     * static gain K_U / (K_Omega r) (eq. 3.21 with the derived coefficients). */
    const rc_params_t *p = &r->rc.prm;
    float m_eff = p->mass / 3.0f + p->k_j;
    r->tau = m_eff / p->k_omega;
    r->gain = p->k_u / (p->k_omega * p->wheel_r);
    xb_deframer_init(&r->master_rx);
    xb_assembler_init(&r->master_asm);
}

static void wheels_step(rc_rig_t *r, float dt)
{
    for (int i = 0; i < 3; i++) {
        float u = r->host.pwm[i] * r->host.battery;
        /* Exact discretisation of the first-order lag over one step. */
        float a = expf(-dt / r->tau);
        r->w[i] = r->gain * u + (r->w[i] - r->gain * u) * a;
    }
}

/* Rolling body, semi-implicit in the motor damping (stiff against dt). */
static void body_step(rc_rig_t *r, float dt)
{
    const rc_params_t *p = &r->rc.prm;
    xb_wheel_geom_t g = {p->a, p->b, p->wheel_r};
    xb_mat3 ci;
    xb_kin_C_inv(&g, ci);
    float *v = r->body_v, v_r[3], f[3], acc[3];
    xb_mat3_apply(ci, v, v_r);
    for (int i = 0; i < 3; i++) {
        float fc = p->f_coulomb * fmaxf(-1.0f, fminf(1.0f, v_r[i] / 0.01f));
        f[i] = p->k_u * r->host.pwm[i] * r->host.battery - p->k_omega * v_r[i] - fc;
    }
    rc_dyn_forward(p, f, acc);
    /* Rotor inertia and damping enlarge the effective mass: divide by
     * (1 + k_j/m_eff) and add the implicit damping factor per axis. */
    float mx = p->mass, my = p->mass, jz = p->inertia;
    float kx = p->k_omega, ky = 2.0f * p->k_omega, kz = 2.0f * p->k_omega * p->a * p->a;
    float den[3] = {1.0f + (p->k_j + kx * dt) / mx, 1.0f + (2.0f * p->k_j + ky * dt) / my,
                    1.0f + (2.0f * p->k_j * p->a * p->a + kz * dt) / jz};
    float w = v[2];
    float dv[3] = {acc[0] + w * v[1], acc[1] - w * v[0], acc[2]};
    for (int i = 0; i < 3; i++)
        v[i] += dv[i] * dt / den[i];
    float wheels[3];
    xb_kin_local_to_wheels(&g, v, wheels);
    memcpy(r->w, wheels, sizeof wheels);
}

void rig_cycle(rc_rig_t *r)
{
    const rc_params_t *p = &r->rc.prm;
    float dt = p->dt;
    float w0[3] = {r->w[0], r->w[1], r->w[2]};
    if (r->plant == RIG_BODY)
        body_step(r, dt);
    else
        wheels_step(r, dt);
    for (int i = 0; i < 3; i++) {
        r->angle[i] += (double)(0.5f * (w0[i] + r->w[i]) * dt);
        r->host.encoder[i] = (int32_t)floor(r->angle[i] / (double)p->rad_per_count);
    }
    r->time_us += p->cycle_us;
    if ((int32_t)(r->want_us - r->time_us) < 0)
        r->want_us = r->time_us; /* a single rig_cycle counts as asked-for time */
    r->host.millis = r->time_us / 1000u;
    robocon_step(&r->rc);
}

void rig_run(rc_rig_t *r, float seconds)
{
    /* Whole cycles up to the requested time (12 or 13 per 20 ms), so the
     * rig's clock does not drift from the caller's. */
    r->want_us += (uint32_t)lroundf(seconds * 1e6f);
    while ((int32_t)(r->want_us - r->time_us) > (int32_t)(r->rc.prm.cycle_us / 2u))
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

void rig_drive(rc_rig_t *r, xb_msg_t *m, uint8_t dst, float seconds)
{
    for (float t = 0.0f; t < seconds - 1e-4f; t += 0.02f) {
        xb_msg_t copy = *m;
        rig_send(r, &copy, dst);
        rig_run(r, 0.02f);
    }
}

int rig_run_suite(Suite *s)
{
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? 1 : 0;
}

xb_msg_t rig_msg(uint8_t code)
{
    xb_msg_t m;
    memset(&m, 0, sizeof m);
    m.code = code;
    return m;
}
