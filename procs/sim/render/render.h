/* Camera renderer of the simulator: draws what the overhead camera sees.
 * Contract: given a camera model (pinhole + optional radial/tangential
 * distortion, OpenCV conventions, field frame in metres) and a plain scene
 * (robot poses and velocities at mid-exposure, the ball), writes one RGB8
 * frame: carpet and field lines (rendered once at create), robots as black
 * Ø180 mm discs 0.15 m high wearing the DESIGN.md §3 jersey, the orange
 * Ø43 mm ball, a lighting gradient, sensor noise and motion blur averaged
 * over the shutter time.  The output is a pure function of (model, field,
 * options, scene incl. seed).  C API, usable from C and C++; no dependency
 * on the simulator's internals. */
#ifndef XB_RENDER_H
#define XB_RENDER_H
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif
/* xb_params.h has no C++ guard of its own. */
#include "xb_params.h"

/* OpenCV camera model: x_img = K * distort(R * X_field + t).  The YAML file
 * (cv::FileStorage) holds camera_matrix (3x3), distortion_coefficients (1x5:
 * k1 k2 p1 p2 k3), rvec (3x1 Rodrigues), tvec (3x1, metres), image_width,
 * image_height. */
typedef struct {
    int width, height;
    double fx, fy, cx, cy;
    double dist[5];
    double rvec[3], tvec[3];
} xb_camera_model_t;

#define XB_RENDER_MAX_ROBOTS 32

typedef struct {
    int team;                  /* 0 = YELLOW, 1 = BLUE */
    int id;                    /* 0..15, bits as DESIGN.md §3 */
    double x, y, phi;          /* pose at mid-exposure, field frame, m / rad */
    double vx, vy, omega;      /* velocity over the shutter time, m/s, rad/s */
} xb_render_robot_t;

typedef struct {
    int visible;               /* 0 = no ball in the scene */
    double x, y, z;            /* centre at mid-exposure, metres */
    double vx, vy;             /* m/s */
} xb_render_ball_t;

typedef struct {
    int num_robots;
    xb_render_robot_t robots[XB_RENDER_MAX_ROBOTS];
    xb_render_ball_t ball;
    uint64_t seed;             /* sensor noise; same seed -> same frame */
} xb_render_scene_t;

typedef struct {
    double shutter;            /* s; 0 = no motion blur (default 1/120) */
    int subframes;             /* samples over the shutter (default 8) */
    double noise_sigma;        /* sensor noise, grey levels (default 2.5) */
    double light_gradient;     /* relative brightness fall-off to the corners (default 0.15) */
    /* Uneven light of a real hall, both off (0) by default.  light_ramp:
     * brightness ramps linearly along the image diagonal, 1 + ramp in the
     * upper left corner to 1 - ramp in the lower right (0.3 = +-30 %),
     * replacing the slight built-in 4 % slope.  light_tint:
     * coloured light, warm on the left edge (red x (1 + tint), green x
     * (1 + tint/3), blue x (1 - tint)), cool on the right edge (the
     * reverse), neutral in the middle column.  Both apply on top of the
     * radial fall-off. */
    double light_ramp;
    double light_tint;
} xb_render_options_t;

/* The defaults above; callers take shutter from the field config's camera section (camera.shutter). */
void xb_render_options_default(xb_render_options_t *opt);

/* The default camera: width x height pixels, looking straight down from
 * height_above_field above the centre spot, image +x along field +x, the
 * field plus a margin in view, no distortion. */
void xb_camera_overhead(xb_camera_model_t *cam, int width, int height, double height_above_field,
                        const xb_field_params_t *field);

/* YAML I/O; 0, or -1 with a one-line reason naming the file in err. */
int xb_camera_write_yaml(const xb_camera_model_t *cam, const char *path, char *err, size_t errlen);
int xb_camera_read_yaml(const char *path, xb_camera_model_t *cam, char *err, size_t errlen);

/* Field point (x, y, z) -> pixel (u, v) (distortion applied). */
void xb_camera_project(const xb_camera_model_t *cam, double x, double y, double z, double *u, double *v);
/* The same for n points at once, xyz[3i..3i+2] -> uv[2i], uv[2i+1] (the same
 * numbers; one OpenCV call sets up the rotation and matrices for all). */
void xb_camera_project_n(const xb_camera_model_t *cam, const double *xyz, size_t n, double *uv);
/* Pixel -> the field point on the plane at height z; 0, or -1 if the ray misses it. */
int xb_camera_backproject(const xb_camera_model_t *cam, double u, double v, double z, double *x, double *y);

typedef struct xb_renderer xb_renderer_t;

/* NULL with a reason in err on bad arguments. */
xb_renderer_t *xb_renderer_create(const xb_camera_model_t *cam, const xb_field_params_t *field,
                                  const xb_render_options_t *opt, char *err, size_t errlen);
void xb_renderer_destroy(xb_renderer_t *r);
/* Renders scene into rgb (cam->height rows of stride >= 3*width bytes).
 * 0, or -1 on bad arguments (too many robots, stride too small). */
int xb_renderer_render(xb_renderer_t *r, const xb_render_scene_t *scene, uint8_t *rgb, size_t stride);
const xb_camera_model_t *xb_renderer_camera(const xb_renderer_t *r);

#ifdef __cplusplus
}
#endif
#endif
