#include "xb_kinematics.h"

#include <string.h>

void xb_kin_C(const xb_wheel_geom_t *g, xb_mat3 m)
{
    xb_real a = g->a, b = g->b, k = 1 / (2 * a);
    xb_mat3 c = {{-b * k, b * k, 1}, {XB_R(0.5), XB_R(0.5), 0}, {k, -k, 0}};
    memcpy(m, c, sizeof c);
}

void xb_kin_C_inv(const xb_wheel_geom_t *g, xb_mat3 m)
{
    xb_mat3 c = {{0, 1, g->a}, {0, 1, -g->a}, {1, 0, g->b}};
    memcpy(m, c, sizeof c);
}

void xb_kin_C_cog(const xb_wheel_geom_t *g, xb_real sx, xb_real sy, xb_mat3 m)
{
    xb_real a = g->a, b = g->b, q = a * a - sx * sx, k = 1 / (2 * q);
    xb_mat3 c = {{-(b + sy) * (a + sx) * k, (b + sy) * (a - sx) * k, 2 * q * k},
                 {q * k, q * k, 0},
                 {(a + sx) * k, -(a - sx) * k, 0}};
    memcpy(m, c, sizeof c);
}

void xb_kin_D(const xb_wheel_geom_t *g, xb_real phi, xb_mat3 m)
{
    xb_real a = g->a, b = g->b, c = xb_cos(phi), s = xb_sin(phi), k = 1 / (2 * a);
    xb_mat3 d = {{(-b * c - a * s) * k, (b * c - a * s) * k, c},
                 {(-b * s + a * c) * k, (b * s + a * c) * k, s},
                 {k, -k, 0}};
    memcpy(m, d, sizeof d);
}

void xb_kin_D_inv(const xb_wheel_geom_t *g, xb_real phi, xb_mat3 m)
{
    xb_real c = xb_cos(phi), s = xb_sin(phi);
    xb_mat3 d = {{-s, c, g->a}, {-s, c, -g->a}, {c, s, g->b}};
    memcpy(m, d, sizeof d);
}

void xb_kin_D_dot(const xb_wheel_geom_t *g, xb_real phi, xb_real phi_dot, xb_mat3 m)
{
    xb_real a = g->a, b = g->b, c = xb_cos(phi), s = xb_sin(phi), k = phi_dot / (2 * a);
    xb_mat3 d = {{(b * s - a * c) * k, (-b * s - a * c) * k, -2 * a * s * k},
                 {(-b * c - a * s) * k, (b * c - a * s) * k, 2 * a * c * k},
                 {0, 0, 0}};
    memcpy(m, d, sizeof d);
}

void xb_kin_D_inv_dot(xb_real phi, xb_real phi_dot, xb_mat3 m)
{
    xb_real c = xb_cos(phi) * phi_dot, s = xb_sin(phi) * phi_dot;
    xb_mat3 d = {{-c, -s, 0}, {-c, -s, 0}, {-s, c, 0}};
    memcpy(m, d, sizeof d);
}

void xb_mat3_mul(const xb_mat3 a, const xb_mat3 b, xb_mat3 out)
{
    xb_mat3 t;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            t[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
    memcpy(out, t, sizeof t);
}

void xb_mat3_apply(const xb_mat3 m, const xb_vec3 v, xb_vec3 out)
{
    xb_vec3 t;
    for (int i = 0; i < 3; i++)
        t[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
    memcpy(out, t, sizeof t);
}

void xb_kin_wheels_to_local(const xb_wheel_geom_t *g, const xb_vec3 w, xb_vec3 v)
{
    xb_mat3 c;
    xb_vec3 rw = {g->r * w[0], g->r * w[1], g->r * w[2]};
    xb_kin_C(g, c);
    xb_mat3_apply(c, rw, v);
}

void xb_kin_local_to_wheels(const xb_wheel_geom_t *g, const xb_vec3 v, xb_vec3 w)
{
    xb_mat3 ci;
    xb_kin_C_inv(g, ci);
    xb_mat3_apply(ci, v, w);
    for (int i = 0; i < 3; i++)
        w[i] /= g->r;
}

void xb_kin_from_robot(const xb_vec3 robot, xb_vec3 thesis)
{
    xb_real x = robot[0], y = robot[1];
    thesis[0] = -y;
    thesis[1] = x;
    thesis[2] = robot[2];
}

void xb_kin_to_robot(const xb_vec3 thesis, xb_vec3 robot)
{
    xb_real xt = thesis[0], yt = thesis[1];
    robot[0] = yt;
    robot[1] = -xt;
    robot[2] = thesis[2];
}

void xb_kin_circle(const xb_vec3 v, xb_real t, xb_vec3 out)
{
    xb_real w = v[2], s = xb_sin(w * t), c = xb_cos(w * t);
    out[0] = (s * v[0] + c * v[1] - v[1]) / w;
    out[1] = (-c * v[0] + s * v[1] + v[0]) / w;
    out[2] = w * t;
}
