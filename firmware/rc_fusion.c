#include "rc_fusion.h"

#include <math.h>
#include <string.h>

#include "xb_geom.h"

void rc_fusion_reset(rc_fusion_t *f) { memset(f, 0, sizeof *f); }

/* The history moves with every share of a correction applied to the
 * odometry, but it is read only at a correction (every camera frame, ~12
 * cycles): the shares are summed in shift and added to the entries then, not
 * to 128 entries every cycle. */
static void settle(rc_fusion_t *f)
{
    if (f->shift[0] == 0.0f && f->shift[1] == 0.0f && f->shift[2] == 0.0f)
        return;
    for (unsigned i = 0; i < f->count; i++) {
        rc_pose_t *p = &f->h[i].pose;
        p->x += f->shift[0];
        p->y += f->shift[1];
        p->phi += f->shift[2];
    }
    f->shift[0] = f->shift[1] = f->shift[2] = 0.0f;
}

void rc_fusion_step(rc_fusion_t *f, uint32_t now_ms, rc_pose_t *pose)
{
    /* A share of the pending correction per cycle: the odometry moves
     * smoothly, not by a step at every POSE (a step of a millimetre made the
     * position controller jerk the robot at every camera frame). */
    float d[3];
    for (int i = 0; i < 3; i++) {
        d[i] = RC_FUSION_SPREAD * f->pending[i];
        f->pending[i] -= d[i];
        f->shift[i] += d[i];
    }
    pose->x += d[0];
    pose->y += d[1];
    pose->phi += d[2];
    rc_fusion_record(f, now_ms, *pose);
}

void rc_fusion_record(rc_fusion_t *f, uint32_t now_ms, rc_pose_t pose)
{
    if (f->decim++ % RC_FUSION_DECIM != 0)
        return;
    /* Net of the shift not yet in the history, as its other entries. */
    pose.x -= f->shift[0];
    pose.y -= f->shift[1];
    pose.phi -= f->shift[2];
    f->h[f->next] = (rc_stamped_pose_t){now_ms, pose};
    f->next = (uint16_t)((f->next + 1u) % RC_FUSION_HISTORY);
    if (f->count < RC_FUSION_HISTORY)
        f->count++;
}

/* Entry i back from the newest (0 = newest). */
static const rc_stamped_pose_t *back(const rc_fusion_t *f, unsigned i)
{
    return &f->h[(f->next + RC_FUSION_HISTORY - 1u - i) % RC_FUSION_HISTORY];
}

static rc_pose_t lerp(rc_pose_t a, rc_pose_t b, float t)
{
    return (rc_pose_t){a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.phi + t * (b.phi - a.phi)};
}

static rc_pose_t shifted(const rc_fusion_t *f, rc_pose_t p)
{
    return (rc_pose_t){p.x + f->shift[0], p.y + f->shift[1], p.phi + f->shift[2]};
}

bool rc_fusion_at(const rc_fusion_t *f, uint32_t ms, rc_pose_t *out)
{
    if (f->count == 0)
        return false;
    const rc_stamped_pose_t *newer = back(f, 0);
    /* Wrap-safe ages relative to the newest entry. */
    uint32_t want = newer->ms - ms;
    if ((int32_t)want <= 0) {
        *out = shifted(f, newer->pose);
        return true;
    }
    for (unsigned i = 1; i < f->count; i++) {
        const rc_stamped_pose_t *older = back(f, i);
        uint32_t age = newer->ms - older->ms, span = back(f, i - 1)->ms - older->ms;
        if (age >= want) {
            uint32_t into = back(f, i - 1)->ms - ms; /* from the newer end of this span */
            float t = span > 0 ? 1.0f - (float)into / (float)span : 1.0f;
            *out = shifted(f, lerp(older->pose, back(f, i - 1)->pose, t));
            return true;
        }
    }
    return false;
}

rc_pose_t rc_frame_apply(const rc_frame_map_t *map, rc_pose_t x)
{
    float dphi = map->to.phi - map->from.phi;
    xb_vec2_t d = xb_rotate((xb_vec2_t){x.x - map->from.x, x.y - map->from.y}, dphi);
    return (rc_pose_t){map->to.x + d.x, map->to.y + d.y, x.phi + dphi};
}

int rc_fusion_correct(rc_fusion_t *f, uint32_t now_ms, const xb_pose_params_t *m, rc_pose_t *pose,
                      rc_frame_map_t *map)
{
    rc_pose_t then;
    settle(f);
    if (!rc_fusion_at(f, now_ms - m->age_ms - RC_FUSION_TRANSIT_MS, &then)) {
        f->stale++;
        return RC_FUSE_STALE;
    }
    /* Against the history as it will be once the pending share is in. */
    float e[3] = {m->x - then.x - f->pending[0], m->y - then.y - f->pending[1],
                  xb_wrap_angle(m->phi - then.phi - f->pending[2])};
    memcpy(f->err, e, sizeof e);
    bool jump = hypotf(e[0], e[1]) > RC_FUSION_JUMP_M || fabsf(e[2]) > RC_FUSION_JUMP_RAD;
    if (f->anchored && jump && ++f->jumps < RC_FUSION_JUMP_COUNT) {
        f->ignored++;
        return RC_FUSE_IGNORED;
    }
    f->jumps = 0;
    if (!f->anchored || jump) {
        /* The measured pose, with the heading kept unwrapped. */
        map->from = then;
        map->to = (rc_pose_t){m->x, m->y, then.phi + e[2]};
        *pose = rc_frame_apply(map, *pose);
        for (unsigned i = 0; i < f->count; i++)
            f->h[i].pose = rc_frame_apply(map, f->h[i].pose);
        f->anchored = true;
        f->anchors++;
        f->since_anchor = 1;
        f->pending[0] = f->pending[1] = f->pending[2] = 0.0f;
        return RC_FUSE_ANCHORED;
    }
    /* Right after anchoring on one measurement, average the next ones in
     * (gain 1/n) until the running gain is reached. */
    float n = 1.0f / (float)(++f->since_anchor);
    float k = fmaxf(RC_FUSION_GAIN, n), kphi = fmaxf(RC_FUSION_GAIN_PHI, n);
    f->pending[0] += k * e[0];
    f->pending[1] += k * e[1];
    f->pending[2] += kphi * e[2];
    f->blended++;
    return RC_FUSE_BLENDED;
}
