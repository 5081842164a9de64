/* The layers of the field window, bottom to top.  Each draws one topic of
 * the world model through the projector and can be switched off:
 *   image       the camera FRAME (or its colour classes) under everything (§4.5)
 *   field       carpet, lines, goals, defence areas from the field config
 *   segments    SEGMENTS boxes and centroids (vision, pixel coordinates)
 *   truth       SIM_TRUTH: the simulator's exact poses, outlines
 *   paths       PATHS: recorded (solid) and planned (dashed)
 *   formations  FORMATION_<team>: virtual object, bonds, member masks
 *   targets     ACTION_STATE_<team>: each robot's target pose
 *   robots      OBJECTS: predicted robots (team colour, id, heading, velocity), the ball
 *   detections  DETECTIONS: the measured poses, small crosses with a heading tick
 *   labels      action, phase and role per robot (ACTION_STATE, REGIE_STATE)
 *   referee     score, stage, command, plays, designated position (REFEREE, REGIE_STATE) */
#ifndef VIEWER_LAYERS_HPP
#define VIEWER_LAYERS_HPP
#include <memory>

#include "scene.hpp"

namespace viewer {

/* Data older than this (against World::now) is not drawn: a stopped publisher's last word is not news. */
constexpr int64_t kStaleUs = 1000000;
inline bool fresh(const World &w, int64_t rx, int64_t limit = kStaleUs) { return rx >= w.now() - limit; }

std::unique_ptr<Layer> make_image_layer();
std::unique_ptr<Layer> make_field_layer();
std::unique_ptr<Layer> make_segments_layer();
std::unique_ptr<Layer> make_detections_layer();
std::unique_ptr<Layer> make_truth_layer();
std::unique_ptr<Layer> make_paths_layer();
std::unique_ptr<Layer> make_formations_layer();
std::unique_ptr<Layer> make_targets_layer();
std::unique_ptr<Layer> make_robots_layer();
std::unique_ptr<Layer> make_labels_layer();
std::unique_ptr<Layer> make_referee_layer();

/* The image layer's mode: 0 off, 1 camera, 2 classified. */
void image_layer_set_mode(Layer *l, int mode);
int image_layer_mode(const Layer *l);

} // namespace viewer
#endif
