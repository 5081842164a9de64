/* Headless rendering of a log (viewer --render): the same Scene the window
 * shows, painted into images at a fixed rate of log time and written as a
 * video (OpenCV VideoWriter: .mp4 mp4v, .avi MJPG), as PNG files into a
 * directory, or as one PNG (--at; negative counts from the end).  Frame k shows the log at
 * from + k / fps; a span of D seconds gives ceil(D * fps) frames, so the
 * video lasts as long as the log (to within one frame). */
#ifndef VIEWER_RENDER_HPP
#define VIEWER_RENDER_HPP
#include <string>

#include "scene.hpp"

namespace viewer {

struct RenderOptions {
    std::string log, out;
    double fps = 25;
    int width = 1280, height = 800;
    double from = -1, to = -1; /* seconds from the log's start; -1 = start / end */
    bool one = false;          /* one picture (out = FILE.png) ... */
    double at = 0;             /* ... at this time; negative: that long before the log's end */
};

struct RenderStats {
    int frames = 0;
    double log_seconds = 0, wall_seconds = 0, cpu_seconds = 0, paint_seconds = 0, index_seconds = 0;
    int64_t lost_events = 0, bad_input = 0;
};

/* 0, or -1 with a one-line reason in *err.  Stops early (still a valid file) on SIGINT/SIGTERM. */
int render_log(const RenderOptions &o, Scene &scene, RenderStats *st, std::string *err);

} // namespace viewer
#endif
