#include "xb_geom.h"

xb_real xb_wrap_angle(xb_real a)
{
    a = xb_fmod(a + XB_PI, 2 * XB_PI);
    if (a < 0)
        a += 2 * XB_PI;
    a -= XB_PI;
    return a <= -XB_PI ? a + 2 * XB_PI : a; /* -pi maps to +pi */
}

xb_vec2_t xb_rotate(xb_vec2_t v, xb_real phi)
{
    xb_real c = xb_cos(phi), s = xb_sin(phi);
    return (xb_vec2_t){c * v.x - s * v.y, s * v.x + c * v.y};
}

xb_pose_t xb_pose_compose(xb_pose_t a, xb_pose_t b)
{
    xb_vec2_t t = xb_rotate((xb_vec2_t){b.x, b.y}, a.phi);
    return (xb_pose_t){a.x + t.x, a.y + t.y, xb_wrap_angle(a.phi + b.phi)};
}

xb_pose_t xb_pose_inverse(xb_pose_t a)
{
    xb_vec2_t t = xb_rotate((xb_vec2_t){-a.x, -a.y}, -a.phi);
    return (xb_pose_t){t.x, t.y, xb_wrap_angle(-a.phi)};
}

xb_pose_t xb_pose_relative(xb_pose_t a, xb_pose_t b)
{
    return xb_pose_compose(xb_pose_inverse(a), b);
}

xb_vec2_t xb_to_global(xb_pose_t p, xb_vec2_t local)
{
    xb_vec2_t t = xb_rotate(local, p.phi);
    return (xb_vec2_t){p.x + t.x, p.y + t.y};
}

xb_vec2_t xb_to_local(xb_pose_t p, xb_vec2_t global)
{
    return xb_rotate((xb_vec2_t){global.x - p.x, global.y - p.y}, -p.phi);
}
