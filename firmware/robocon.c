#include "robocon.h"

#include "rc_pathspeed.h"
#include "xb_geom.h"

#include <math.h>
#include <string.h>

/* Below this the battery reading is taken as absent (a board without the ADC wired, QEMU). */
#define RC_BATTERY_MIN_V 5.0f

static float battery(const robocon_t *rc)
{
    float v = rc->hal->battery(rc->hal->ctx);
    return v >= RC_BATTERY_MIN_V ? v : rc->prm.battery_nominal;
}

/* ---------------- replies ---------------- */

static void send_msg(robocon_t *rc, xb_msg_t *m)
{
    xb_packet_t pk[XB_MAX_PARTS];
    uint8_t frame[XB_FRAME_LEN];
    m->dst = XB_ADDR_MASTER;
    m->src = rc->addr;
    m->want_ack = false;
    if (xb_encode(m, 0, pk) != 1)
        return; /* a status value out of its wire range cannot happen: they are clamped */
    xb_frame_packet(&pk[0], frame);
    rc->hal->radio_write(rc->hal->ctx, frame, sizeof frame);
}

static void send_ack(robocon_t *rc, const xb_packet_t *p, bool ok)
{
    xb_msg_t m;
    memset(&m, 0, sizeof m);
    m.code = XB_CMD_ACK;
    m.u.ack.cmd = XB_CMD_CODE(p->cmd);
    m.u.ack.param = p->param;
    m.u.ack.accepted = ok ? 1u : 0u;
    send_msg(rc, &m);
}

static float generator_period(const robocon_t *rc) { return (float)rc->prm.generator_us * 1e-6f; }

static float clamp_range(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }

void robocon_get_status(const robocon_t *rc, xb_status_basic_t *out)
{
    const rc_hal_t *h = rc->hal;
    uint8_t f = 0;
    if (rc->watchdog)
        f |= XB_STATUS_WATCHDOG;
    if (h->light_barrier(h->ctx))
        f |= XB_STATUS_BALL;
    if ((rc->level == XB_LEVEL_LOCAL_POSITION && !rc_position_reached(&rc->position, rc->odom.pose)) ||
        (rc->level == XB_LEVEL_LISSAJOUS && rc->liss.running) ||
        (rc->level == XB_LEVEL_TRACK && rc->track.running))
        f |= XB_STATUS_BUSY;
    if (rc->aux.ready)
        f |= XB_STATUS_KICKER_READY;
    if (rc->aux.dribbling)
        f |= XB_STATUS_DRIBBLER;
    if (rc->track.len >= RC_TRACK_QUEUE)
        f |= XB_STATUS_QUEUE_FULL;
    out->level = rc->level;
    out->flags = f;
    out->battery = clamp_range(h->battery(h->ctx), 0.0f, 25.5f);
    out->kicker_voltage = clamp_range(h->kicker_voltage(h->ctx), 0.0f, 255.0f);
    out->accepted = rc->accepted;
    out->rejected = (uint8_t)(rc->deframer.rejected + rc->decode_errors + rc->refused);
}

static void send_status(robocon_t *rc, uint8_t page)
{
    xb_msg_t m;
    memset(&m, 0, sizeof m);
    m.code = XB_CMD_STATUS;
    m.u.status.page = page;
    if (page == XB_STATUS_PAGE_BASIC) {
        robocon_get_status(rc, &m.u.status.basic);
    } else {
        for (int i = 0; i < RC_MOTORS; i++)
            m.u.status.wheel_speed[i] = clamp_range(rc->wheel[i].speed, -327.0f, 327.0f);
    }
    send_msg(rc, &m);
}

/* ---------------- command execution (§3.5.1) ---------------- */

static void stop_motion(robocon_t *rc)
{
    rc->level = XB_LEVEL_STOP;
    for (int i = 0; i < RC_MOTORS; i++) {
        rc_pi_reset(&rc->wheel[i].pi);
        rc->wheel[i].speed_ref = 0.0f;
    }
    memset(rc->body_ref, 0, sizeof rc->body_ref);
    rc_track_reset(&rc->track, rc->odom.pose);
    rc->liss.running = false;
    rc->aux.shot_armed = rc->aux.dribble_forced = false;
}

/* Levels from BODY_VELOCITY up run on the dynamics controller; entering
 * it from below starts its estimator at the measured wheel speeds.  The
 * body-velocity level holds the heading its omega commands turn to from
 * where it was entered. */
static void enter_level(robocon_t *rc, uint8_t level)
{
    if (level == XB_LEVEL_BODY_VELOCITY && rc->level != XB_LEVEL_BODY_VELOCITY)
        rc->heading_ref = rc->odom.pose.phi;
    if (level >= XB_LEVEL_BODY_VELOCITY && rc->level < XB_LEVEL_BODY_VELOCITY) {
        float w[3];
        for (int i = 0; i < RC_MOTORS; i++)
            w[i] = rc->wheel[i].speed;
        rc_dyn_reset(&rc->dyn, w, &rc->prm);
    }
    rc->level = level;
}

/* Track elements: a chained one queues behind the running element, any
 * other replaces the queue; entering the level starts at the measured pose. */
static bool start_track(robocon_t *rc, const xb_track_params_t *e)
{
    bool entering = rc->level != XB_LEVEL_TRACK;
    if (entering)
        rc_track_reset(&rc->track, rc->odom.pose);
    rc_pose_t from = entering ? rc->odom.pose : rc->track.sp;
    if (!rc_track_add(&rc->track, e, from, rc->prm.max_speed, rc->prm.max_accel))
        return false;
    if (entering) {
        rc->path_sp = rc->track.sp;
        rc_position_start(&rc->position, rc->path_sp, generator_period(rc));
        enter_level(rc, XB_LEVEL_TRACK);
    }
    return true;
}

static bool execute(robocon_t *rc, const xb_msg_t *m)
{
    switch (m->code) {
    case XB_CMD_STOP:
        stop_motion(rc);
        return true;
    case XB_CMD_VOLTAGE:
    case XB_CMD_WHEEL_SPEED:
        memcpy(rc->wheel_cmd, m->u.wheels, sizeof rc->wheel_cmd);
        enter_level(rc, m->code == XB_CMD_VOLTAGE ? XB_LEVEL_VOLTAGE : XB_LEVEL_WHEEL_SPEED);
        return true;
    case XB_CMD_WHEEL_POSITION:
        /* Relative to where each wheel stands now. */
        for (int i = 0; i < RC_MOTORS; i++)
            rc->wheel[i].angle_ref = rc->wheel[i].angle + m->u.wheels[i];
        enter_level(rc, XB_LEVEL_WHEEL_POSITION);
        return true;
    case XB_CMD_BODY_VELOCITY:
        rc->body_ref[0] = m->u.vel.vx;
        rc->body_ref[1] = m->u.vel.vy;
        rc->body_ref[2] = m->u.vel.omega;
        enter_level(rc, XB_LEVEL_BODY_VELOCITY);
        return true;
    case XB_CMD_LOCAL_POSITION: {
        rc_pose_t t = rc_pose_offset(rc->odom.pose, m->u.pos.dx, m->u.pos.dy, m->u.pos.dphi);
        rc_position_hold(&rc->position, t);
        enter_level(rc, XB_LEVEL_LOCAL_POSITION);
        return true;
    }
    case XB_CMD_LISSAJOUS: {
        if (!rc_liss_start(&rc->liss, &m->u.liss))
            return false;
        float sigma_max, ramp;
        rc_liss_speed(&rc->liss, &rc->prm, &sigma_max, &ramp);
        rc_liss_profile(&rc->liss, sigma_max, ramp);
        rc->path_origin = rc->path_sp = rc->odom.pose;
        rc_position_start(&rc->position, rc->path_sp, generator_period(rc));
        enter_level(rc, XB_LEVEL_LISSAJOUS);
        return true;
    }
    case XB_CMD_TRACK:
        return start_track(rc, &m->u.track);
    case XB_CMD_AUX:
        rc_aux_command(&rc->aux, &m->u.aux);
        return true;
    case XB_CMD_PARAM:
        return rc_params_set(&rc->prm, m->u.param.id, m->u.param.value);
    default:
        return false;
    }
}

/* A re-anchored odometry: everything kept in the odometry frame moves with
 * it, so the running motion continues relative to the robot. */
static void reframe(robocon_t *rc, const rc_frame_map_t *map)
{
    rc->path_origin = rc_frame_apply(map, rc->path_origin);
    rc->path_sp = rc_frame_apply(map, rc->path_sp);
    rc_position_t *c = &rc->position;
    c->target = rc_frame_apply(map, c->target);
    for (int i = 0; i < 4; i++)
        c->knot[i] = rc_frame_apply(map, c->knot[i]);
    xb_vec2_t ff = xb_rotate((xb_vec2_t){c->ff[0], c->ff[1]}, map->to.phi - map->from.phi);
    c->ff[0] = ff.x;
    c->ff[1] = ff.y;
    rc->track.origin = rc_frame_apply(map, rc->track.origin);
    rc->track.sp = rc_frame_apply(map, rc->track.sp);
    rc->heading_ref += map->to.phi - map->from.phi;
}

static bool correct_pose(robocon_t *rc, const xb_pose_params_t *m)
{
    rc_frame_map_t map;
    int r = rc_fusion_correct(&rc->fusion, rc->now_ms, m, &rc->odom.pose, &map);
    if (r == RC_FUSE_ANCHORED)
        reframe(rc, &map);
    return r == RC_FUSE_BLENDED || r == RC_FUSE_ANCHORED;
}

static void on_packet(robocon_t *rc, const xb_packet_t *p)
{
    if (p->dst != rc->addr && p->dst != XB_ADDR_BROADCAST)
        return; /* another robot's packet */
    bool answer = p->dst == rc->addr;
    rc->last_rx_ms = rc->now_ms;
    xb_msg_t m;
    int rc_dec = xb_decode(&rc->assembler, p, &m);
    if (rc_dec < 0) {
        rc->decode_errors++;
        return;
    }
    if (rc_dec == 0)
        return; /* part of a multi-part command stored */
    if (m.code == XB_CMD_STATUS_REQUEST) {
        if (answer)
            send_status(rc, m.u.status_page);
        return;
    }
    if (m.code == XB_CMD_POSE) { /* a measurement, not a command: like a poll, it leaves the watchdog flag */
        bool used = correct_pose(rc, &m.u.pose);
        if (m.want_ack && answer)
            send_ack(rc, p, used);
        return;
    }
    uint8_t tag = (uint8_t)XB_PARAM_TAG(p->param);
    if (rc_recent_seen(&rc->recent, &m, tag, rc->now_ms)) {
        rc->duplicates++;
        if (m.want_ack && answer)
            send_ack(rc, p, true);
        return;
    }
    bool ok = execute(rc, &m);
    if (ok)
        rc_recent_add(&rc->recent, &m, tag, rc->now_ms);
    if (ok) {
        rc->accepted++;
        rc->watchdog = false; /* reported until the master commands again */
    }
    else
        rc->refused++;
    if (m.want_ack && answer)
        send_ack(rc, p, ok);
}

static void radio_poll(robocon_t *rc)
{
    uint8_t byte;
    xb_packet_t p;
    /* Bounded: at 1.6 ms even 115200 Bd delivers < 20 bytes per cycle. */
    for (int n = 0; n < 256 && rc->hal->radio_read(rc->hal->ctx, &byte) == 1; n++)
        if (xb_deframer_push(&rc->deframer, byte, &p) == 1)
            on_packet(rc, &p);
}

/* ---------------- path generators (20 ms) ---------------- */

static void path_next(robocon_t *rc, rc_pose_t next)
{
    rc_position_push(&rc->position, next);
    rc->path_sp = next;
}

/* Kicker and dribbler duties of the element that just began (Tab. 3.4). */
static void arm_track_aux(robocon_t *rc)
{
    if (rc->track.started == rc->track_started)
        return;
    rc->track_started = rc->track.started;
    rc->aux.shot_armed = rc->track.running && rc->track.cur.kind == XB_TRACK_SHOT;
    rc->aux.dribble_forced = rc->track.running && rc->track.cur.kind == XB_TRACK_DRIBBLE;
}

static void generator_tick(robocon_t *rc)
{
    bool more = false;
    if (rc->level == XB_LEVEL_LISSAJOUS) {
        more = rc_liss_tick(&rc->liss);
        if (more)
            path_next(rc, rc_pose_offset(rc->path_origin, rc->liss.x, rc->liss.y, rc->liss.phi));
    } else if (rc->level == XB_LEVEL_TRACK) {
        more = rc_track_tick(&rc->track, generator_period(rc), rc->prm.max_speed, rc->prm.max_accel);
        if (more)
            path_next(rc, rc->track.sp);
        arm_track_aux(rc);
        if (!rc->track.running)
            rc->aux.dribble_forced = false;
    } else {
        return;
    }
    if (!more)
        rc_position_settle(&rc->position);
}

/* Light barrier: a dribble element ends on the ball; stop_on_ball brakes. */
static void on_ball(robocon_t *rc)
{
    if (rc->level == XB_LEVEL_TRACK && rc->track.running && rc->track.cur.kind == XB_TRACK_DRIBBLE) {
        /* Stop where the target is now (it runs behind the set-points). */
        rc->track.sp = rc->path_sp = rc->position.target;
        rc_track_finish_here(&rc->track, rc->prm.max_speed, rc->prm.max_accel);
        rc_position_hold(&rc->position, rc->path_sp);
        arm_track_aux(rc);
    }
    if (rc->aux.cmd.stop_on_ball && rc->level >= XB_LEVEL_WHEEL_SPEED) {
        stop_motion(rc);
        enter_level(rc, XB_LEVEL_BODY_VELOCITY); /* hold still actively */
    }
}

/* ---------------- control levels (Abb. 3.23) ---------------- */

static void measure(robocon_t *rc)
{
    float dangle[3], speed[3];
    for (int i = 0; i < RC_MOTORS; i++) {
        rc_wheel_t *w = &rc->wheel[i];
        float before = w->angle;
        rc_wheel_measure(w, rc->hal->encoder(rc->hal->ctx, i), rc->prm.rad_per_count, rc->prm.dt, rc->prm.speed_tau);
        dangle[i] = w->angle - before;
        if (rc->level >= XB_LEVEL_BODY_VELOCITY)
            dangle[i] = rc_ground_speed(dangle[i], rc->dyn.slip_exp[i]);
        speed[i] = w->speed;
    }
    rc_odom_update(&rc->odom, &rc->prm, dangle, speed);
    rc_fusion_step(&rc->fusion, rc->now_ms, &rc->odom.pose);
}

static void wheel_speed_loop(robocon_t *rc, float u_bat, float volts[3])
{
    for (int i = 0; i < RC_MOTORS; i++) {
        rc_wheel_t *w = &rc->wheel[i];
        float ff = rc_dyn_hold_voltage(&rc->prm, w->speed_ref);
        volts[i] = rc_wheel_speed_step(w, rc->prm.wheel_kp, rc->prm.wheel_ki, ff, u_bat, rc->prm.dt);
    }
}

static void body_velocity_loop(robocon_t *rc, const float body[3], float u_bat, float volts[3])
{
    float w[3];
    for (int i = 0; i < RC_MOTORS; i++)
        w[i] = rc->wheel[i].speed;
    rc_dyn_step(&rc->dyn, &rc->prm, body, w, u_bat, volts);
}

/* Body velocity with the heading held: the commanded omega turns the
 * reference, a proportional term keeps the odometry heading on it (without
 * it the residual omega error of the estimator integrated into a drift of
 * the heading, and with it of the direction of travel in the field).  A
 * robot held back (blocked turning) drags the reference along. */
#define RC_HEADING_GAIN 10.0f   /* 1/s (chosen: a fifth of the velocity loop's 50/s) */
#define RC_HEADING_WINDOW 0.3f  /* rad the reference may lead the heading */

static void hold_heading(robocon_t *rc, float body[3])
{
    rc->heading_ref += rc->body_ref[2] * rc->prm.dt;
    float e = rc->heading_ref - rc->odom.pose.phi;
    if (fabsf(e) > RC_HEADING_WINDOW) {
        e = copysignf(RC_HEADING_WINDOW, e);
        rc->heading_ref = rc->odom.pose.phi + e;
    }
    body[0] = rc->body_ref[0];
    body[1] = rc->body_ref[1];
    body[2] = rc->body_ref[2] + RC_HEADING_GAIN * e;
}

static void control(robocon_t *rc)
{
    float u_bat = battery(rc), volts[3] = {0.0f, 0.0f, 0.0f};
    switch (rc->level) {
    case XB_LEVEL_VOLTAGE:
        memcpy(volts, rc->wheel_cmd, sizeof volts);
        break;
    case XB_LEVEL_WHEEL_SPEED:
        for (int i = 0; i < RC_MOTORS; i++)
            rc->wheel[i].speed_ref = rc->wheel_cmd[i];
        wheel_speed_loop(rc, u_bat, volts);
        break;
    case XB_LEVEL_WHEEL_POSITION:
        for (int i = 0; i < RC_MOTORS; i++)
            rc_wheel_position_step(&rc->wheel[i], rc->prm.position_kp, rc->prm.max_speed / rc->prm.wheel_r);
        wheel_speed_loop(rc, u_bat, volts);
        break;
    case XB_LEVEL_BODY_VELOCITY: {
        float body[3];
        hold_heading(rc, body);
        body_velocity_loop(rc, body, u_bat, volts);
        break;
    }
    case XB_LEVEL_LISSAJOUS:
    case XB_LEVEL_TRACK:
    case XB_LEVEL_LOCAL_POSITION: {
        float body[3];
        rc_position_advance(&rc->position, rc->prm.dt);
        rc_position_step(&rc->position, &rc->prm, rc->odom.pose, body);
        body_velocity_loop(rc, body, u_bat, volts);
        break;
    }
    default:
        break;
    }
    for (int i = 0; i < RC_MOTORS; i++) {
        rc->pwm[i] = clamp_range(volts[i] / u_bat, -1.0f, 1.0f);
        rc->hal->set_pwm(rc->hal->ctx, i, rc->pwm[i]);
    }
}

static void watchdog_check(robocon_t *rc)
{
    if (rc->prm.watchdog_ms == 0 || rc->level == XB_LEVEL_STOP)
        return;
    if ((uint32_t)(rc->now_ms - rc->last_rx_ms) >= rc->prm.watchdog_ms) {
        rc->watchdog = true;
        stop_motion(rc);
    }
}

/* ---------------- API ---------------- */

void robocon_init(robocon_t *rc, const rc_hal_t *hal, uint8_t addr)
{
    memset(rc, 0, sizeof *rc);
    rc->hal = hal;
    rc->addr = addr;
    rc_params_default(&rc->prm);
    rc_fusion_reset(&rc->fusion);
    rc_track_limits(&rc->track, &rc->prm);
    xb_deframer_init(&rc->deframer);
    xb_assembler_init(&rc->assembler);
    rc_aux_init(&rc->aux);
    for (int i = 0; i < RC_MOTORS; i++) {
        rc_wheel_init(&rc->wheel[i], hal->encoder(hal->ctx, i));
        hal->set_pwm(hal->ctx, i, 0.0f);
    }
    rc->now_ms = rc->last_rx_ms = hal->millis(hal->ctx);
    stop_motion(rc);
}

void robocon_step(robocon_t *rc)
{
    rc->now_ms = rc->hal->millis(rc->hal->ctx);
    rc->cycles++;
    measure(rc);
    radio_poll(rc);
    watchdog_check(rc);
    rc->gen_accum_us += rc->prm.cycle_us;
    if (rc->gen_accum_us >= rc->prm.generator_us) {
        rc->gen_accum_us -= rc->prm.generator_us;
        generator_tick(rc);
    }
    if (rc_aux_step(&rc->aux, &rc->prm, rc->hal, rc->now_ms))
        on_ball(rc);
    control(rc);
}
