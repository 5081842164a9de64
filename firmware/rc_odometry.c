#include "rc_odometry.h"

#include "xb_geom.h"
#include "xb_kinematics.h"

static xb_wheel_geom_t geom(const rc_params_t *p) { return (xb_wheel_geom_t){p->a, p->b, p->wheel_r}; }

void rc_body_to_wheels(const rc_params_t *p, const float body[3], float wheels[3])
{
    xb_wheel_geom_t g = geom(p);
    xb_vec3 thesis;
    xb_kin_from_robot(body, thesis);
    xb_kin_local_to_wheels(&g, thesis, wheels);
}

void rc_wheels_to_body(const rc_params_t *p, const float wheels[3], float body[3])
{
    xb_wheel_geom_t g = geom(p);
    xb_vec3 thesis;
    xb_kin_wheels_to_local(&g, wheels, thesis);
    xb_kin_to_robot(thesis, body);
}

void rc_odom_update(rc_odom_t *o, const rc_params_t *p, const float dangle[3], const float speeds[3])
{
    float d[3];
    rc_wheels_to_body(p, dangle, d); /* body displacement over the cycle */
    /* Midpoint heading: exact enough for the 1.6 ms step at any turn rate. */
    xb_vec2_t step = xb_rotate((xb_vec2_t){d[0], d[1]}, o->pose.phi + 0.5f * d[2]);
    o->pose.x += step.x;
    o->pose.y += step.y;
    o->pose.phi += d[2]; /* unwrapped: multi-turn set-points (pirouette) stay monotonic */
    rc_wheels_to_body(p, speeds, o->vel);
}

rc_pose_t rc_pose_offset(rc_pose_t p, float dx, float dy, float dphi)
{
    xb_vec2_t t = xb_rotate((xb_vec2_t){dx, dy}, p.phi);
    return (rc_pose_t){p.x + t.x, p.y + t.y, p.phi + dphi};
}
