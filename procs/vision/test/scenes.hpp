/* Test and benchmark scenes: the field and default camera of
 * config/field-ssl2008.cfg, random robots of both teams moving at constant
 * velocity (bouncing off the field edge), the renderer, and labelled regions
 * derived from the true poses to teach colours from rendered frames. */
#ifndef XBV_TEST_SCENES_HPP
#define XBV_TEST_SCENES_HPP
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "../../sim/render/render.h"
#include "../pipeline.hpp"
#include "../teach.hpp"

namespace xbv_test {

struct World {
    xb_field_params_t field;
    xb_camera_params_t cp;
    xb_camera_model_t cam;
    xb_renderer_t *renderer = nullptr;
    /* 0 = the config's size; k1 radial distortion, tilt about the field y axis (rad);
     * light_ramp and light_tint of the renderer (xb_render_options_t, default off). */
    World(int width = 0, int height = 0, double k1 = 0, double tilt = 0, double light_ramp = 0, double light_tint = 0);
    ~World();
    World(const World &) = delete;
    World &operator=(const World &) = delete;
    std::vector<uint8_t> render(const xb_render_scene_t &s) const;
};

/* n_per_team robots of each team with distinct random IDs, speeds in
 * [min_speed, max_speed], kept at least 0.22 m apart; a ball if ball. */
xb_render_scene_t random_scene(std::mt19937 &rng, int n_per_team, double min_speed, double max_speed, bool ball);
/* Moves every robot and the ball by dt at their velocities, bouncing at the field edge. */
void advance(xb_render_scene_t &s, double dt, const xb_field_params_t &f);

/* Regions inside the markers, the robot tops, the ball and free carpet. */
std::vector<xbv::Region> truth_regions(const World &w, const xb_render_scene_t &s);

/* LUT taught (teach.hpp, by default the chroma model) on a few rendered
 * frames of slow robots with truth labels everywhere, each passed through
 * convert (e.g. to another pixel format and back) if given. */
typedef std::function<cv::Mat(std::vector<uint8_t> &rgb)> Convert;
xbv_lut_t teach_rendered(const World &w, int frames, unsigned seed,
                         const xbv::ModelParams &mp = xbv::default_params(xbv::Space::CHROMA), int bits = 5,
                         const Convert &convert = nullptr);

/* An RGB8 FRAME of the camera's size over img (no copy), at utime. */
xb_frame_t rgb_frame(const World &w, std::vector<uint8_t> &img, int64_t utime);

/* Two robots (yellow 9, blue 6) and the ball near the centre, at rest: what a user puts down to teach. */
xb_render_scene_t teaching_scene();
/* One click per class on the teaching scene (discs of radius 2 px, carpet 4 px): the two team
 * markers, a green and a white bit, a black spot, the ball and the carpet. */
std::vector<xbv::Region> clicks(const World &w, const xb_render_scene_t &s);

} // namespace xbv_test
#endif
