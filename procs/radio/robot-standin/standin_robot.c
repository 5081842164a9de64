#include "standin_robot.h"

#include <math.h>
#include <string.h>

void standin_robot_init(standin_robot_t *r, uint8_t addr)
{
    memset(r, 0, sizeof *r);
    rc_host_init(&r->host, &r->hal);
    robocon_init(&r->rc, &r->hal, addr);
    const rc_params_t *p = &r->rc.prm;
    r->tau = (p->mass / 3.0f) / p->k_omega;
    r->gain = p->k_u / (p->k_omega * p->wheel_r);
}

void standin_robot_step(standin_robot_t *r, uint32_t millis, float dt)
{
    const rc_params_t *p = &r->rc.prm;
    float a = expf(-dt / r->tau);
    for (int i = 0; i < 3; i++) {
        float target = r->gain * r->host.pwm[i] * r->host.battery;
        float w0 = r->w[i];
        r->w[i] = target + (w0 - target) * a;
        r->angle[i] += 0.5 * (double)(w0 + r->w[i]) * dt;
        r->host.encoder[i] = (int32_t)llround(r->angle[i] / p->rad_per_count);
    }
    r->host.millis = millis;
    robocon_step(&r->rc);
}

void standin_robot_name(const standin_robot_t *r, char name[4])
{
    snprintf(name, 4, "%c%d", xb_addr_team(r->rc.addr) ? 'B' : 'Y', xb_addr_id(r->rc.addr));
}

/* The set-points the executed command left, in the command's own terms. */
static void log_setpoints(const robocon_t *rc, FILE *log)
{
    switch (rc->level) {
    case XB_LEVEL_VOLTAGE:
    case XB_LEVEL_WHEEL_SPEED:
        fprintf(log, " v=%.4f,%.4f,%.4f", rc->wheel_cmd[0], rc->wheel_cmd[1], rc->wheel_cmd[2]);
        break;
    case XB_LEVEL_WHEEL_POSITION:
        fprintf(log, " v=%.4f,%.4f,%.4f", rc->wheel[0].angle_ref - rc->wheel[0].angle,
                rc->wheel[1].angle_ref - rc->wheel[1].angle, rc->wheel[2].angle_ref - rc->wheel[2].angle);
        break;
    case XB_LEVEL_BODY_VELOCITY:
        fprintf(log, " v=%.4f,%.4f,%.4f", rc->body_ref[0], rc->body_ref[1], rc->body_ref[2]);
        break;
    case XB_LEVEL_LOCAL_POSITION: {
        rc_pose_t t = rc->position.target, p = rc->odom.pose;
        float dx = t.x - p.x, dy = t.y - p.y, c = cosf(p.phi), s = sinf(p.phi);
        fprintf(log, " v=%.4f,%.4f,%.4f", c * dx + s * dy, -s * dx + c * dy, t.phi - p.phi);
        break;
    }
    case XB_LEVEL_LISSAJOUS: {
        const xb_lissajous_params_t *l = &rc->liss.p;
        fprintf(log, " liss=%.4f,%.4f,%u,%u", l->amp_x, l->amp_y, l->dur_x, l->dur_y);
        break;
    }
    case XB_LEVEL_TRACK: {
        const xb_track_params_t *t = &rc->track.cur;
        fprintf(log, " track=%u,%.4f,%.4f started=%u queued=%u", t->kind, t->length, t->speed, rc->track.started,
                rc->track.len);
        break;
    }
    default: break;
    }
    const xb_aux_params_t *a = &rc->aux.cmd;
    fprintf(log, " aux=%u,%.3f,%u,%d", a->kick_mode, a->kick_speed, a->dribbler, a->stop_on_ball);
}

void standin_robot_log(standin_robot_t *r, FILE *log, uint32_t millis)
{
    const robocon_t *rc = &r->rc;
    uint8_t acc = (uint8_t)(rc->accepted - r->seen_accepted), ref = (uint8_t)(rc->refused - r->seen_refused);
    uint32_t bad = rc->decode_errors - r->seen_decode_errors;
    r->seen_accepted = rc->accepted;
    r->seen_refused = rc->refused;
    r->seen_decode_errors = rc->decode_errors;
    r->executed += acc;
    r->refused += ref;
    if (!log || !(acc || ref || bad))
        return;
    char name[4];
    standin_robot_name(r, name);
    if (acc) {
        fprintf(log, "%u %s exec n=%u level=%u", millis, name, acc, rc->level);
        log_setpoints(rc, log);
        fprintf(log, " dribbler=%.2f kick_ms=%.2f\n", r->host.dribbler, r->host.kick_pulse_ms);
        r->host.kick_pulse_ms = 0.0f; /* the host HAL reader resets it */
    }
    if (ref)
        fprintf(log, "%u %s refuse n=%u level=%u\n", millis, name, ref, rc->level);
    if (bad)
        fprintf(log, "%u %s reject n=%u\n", millis, name, bad);
}
