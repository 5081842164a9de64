#include "control_run.h"

#include <string.h>

#include "xb_sane.h"

void control_run_init(control_run_t *r, const script_t *script)
{
    memset(r, 0, sizeof *r);
    r->script = script;
    r->stale_s = 0.25;
    pose_seq_default_limits(&r->limits);
}

void control_run_observe(control_run_t *r, xb_pose_t robot, int64_t utime)
{
    r->have_robot = true;
    r->robot = robot;
    r->robot_utime = utime;
}

void control_run_observe_fix(control_run_t *r, xb_pose_t robot, int64_t utime, int64_t pose_utime)
{
    r->have_fix = true;
    r->fix = robot;
    r->fix_seen = utime;
    r->fix_utime = pose_utime;
}

void control_run_attach_pose(const control_run_t *r, int64_t now, xb_robot_command_t *out)
{
    out->pose_valid = r->have_fix && (double)(now - r->fix_seen) * 1e-6 <= r->stale_s;
    if (!out->pose_valid)
        return;
    out->pose_x = r->fix.x;
    out->pose_y = r->fix.y;
    out->pose_phi = r->fix.phi;
    out->pose_utime = r->fix_utime;
}

int control_run_objects(control_run_t *r, const xb_objects_t *m, int team, int id, int64_t now, char *why,
                        size_t why_len)
{
    for (int i = 0; i < m->num_robots; i++) {
        const xb_robot_state_t *st = &m->robots[i];
        if (st->team != team || st->id != id)
            continue;
        if (!xb_sane_robot_state(st, why, why_len))
            return -1;
        xb_pose_t pose = {st->x, st->y, st->phi};
        control_run_observe(r, pose, now);
        /* Only a pose measured in this frame corrects the odometry, not a coasted one. */
        if (st->track_state == XB_ROBOT_STATE_T_TRACK_CONFIRMED && st->last_seen_utime == m->frame_utime)
            control_run_observe_fix(r, pose, now, m->predict_utime);
        return 1;
    }
    return 0;
}

static void start_step(control_run_t *r, int64_t now)
{
    r->step_start = now;
    const script_step_t *st = &r->script->step[r->step];
    if (st->is_poses)
        pose_seq_init(&r->seq, &r->limits, st->poses, st->num_poses);
}

static bool step_over(control_run_t *r, int64_t now)
{
    const script_step_t *st = &r->script->step[r->step];
    bool timed_out = (double)(now - r->step_start) * 1e-6 >= st->seconds;
    if (st->is_poses && timed_out && !pose_seq_done(&r->seq))
        r->timeouts++;
    return timed_out || (st->is_poses && pose_seq_done(&r->seq));
}

static void pose_command(control_run_t *r, int64_t now, xb_robot_command_t *out)
{
    memset(out, 0, sizeof *out);
    out->level = XB_ROBOT_COMMAND_T_LEVEL_STOP;
    bool fresh = r->have_robot && (double)(now - r->robot_utime) * 1e-6 <= r->stale_s;
    if (!fresh)
        return;
    double vx, vy, w;
    /* The pose's own time, not now: settling is measured on what was seen. */
    if (pose_seq_step(&r->seq, r->robot, r->robot_utime, &vx, &vy, &w) < 0)
        return;
    out->level = XB_ROBOT_COMMAND_T_LEVEL_BODY_VELOCITY;
    out->vx = vx;
    out->vy = vy;
    out->omega = w;
}

bool control_run_tick(control_run_t *r, int64_t now, xb_robot_command_t *out)
{
    if (r->step >= r->script->n)
        return false;
    if (!r->step_start)
        start_step(r, now);
    while (step_over(r, now)) {
        if (++r->step >= r->script->n)
            return false;
        start_step(r, now);
    }
    const script_step_t *st = &r->script->step[r->step];
    if (st->is_poses)
        pose_command(r, now, out);
    else
        *out = st->cmd;
    control_run_attach_pose(r, now, out);
    return true;
}

const char *control_run_describe(const control_run_t *r)
{
    return r->step < r->script->n ? r->script->step[r->step].text : "done";
}
