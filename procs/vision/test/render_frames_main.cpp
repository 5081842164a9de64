/* xbv-render-frames: test data for the vision integration test and benches.
 *   xbv-render-frames --out DIR [--frames N] [--teach-frames N] [--seed S] [--max-speed V]
 *                     [--width W --height H] [--light-ramp F] [--light-tint F]
 * Writes DIR/camera.yaml (the calibration the renderer used), DIR/seq/NNNN.png
 * (a 50 fps sequence of 8+8 robots and a ball), DIR/truth.csv (frame, team,
 * id, x, y, phi), DIR/teach/NNNN.png with DIR/teach.labels (truth regions in
 * the teach-colors format), and DIR/bad-frame.lcm (one encoded FRAME that is
 * truncated, for xb-lcm-send); with --video FILE also the sequence as an
 * MJPG video. */
#include <getopt.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenes.hpp"

using namespace xbv_test;

static void write_png(const World &w, std::vector<uint8_t> &rgb, const std::string &path)
{
    cv::Mat bgr;
    cv::cvtColor(cv::Mat(w.cam.height, w.cam.width, CV_8UC3, rgb.data()), bgr, cv::COLOR_RGB2BGR);
    if (!cv::imwrite(path, bgr)) {
        fprintf(stderr, "xbv-render-frames: cannot write %s\n", path.c_str());
        exit(1);
    }
}

static std::string numbered(const std::string &dir, int i)
{
    char name[32];
    snprintf(name, sizeof name, "/%04d.png", i);
    return dir + name;
}

int main(int argc, char **argv)
{
    std::string out, video;
    int frames = 20, teach = 3;
    unsigned seed = 1;
    double vmax = 2.0, ramp = 0, tint = 0;
    int width = 0, height = 0;
    static const struct option longopts[] = {{"out", required_argument, 0, 'o'},
                                             {"frames", required_argument, 0, 'n'},
                                             {"teach-frames", required_argument, 0, 't'},
                                             {"seed", required_argument, 0, 's'},
                                             {"max-speed", required_argument, 0, 'v'},
                                             {"video", required_argument, 0, 'V'},
                                             {"width", required_argument, 0, 'W'},
                                             {"height", required_argument, 0, 'H'},
                                             {"light-ramp", required_argument, 0, 'r'},
                                             {"light-tint", required_argument, 0, 'T'},
                                             {0, 0, 0, 0}};
    for (int c; (c = getopt_long(argc, argv, "", longopts, nullptr)) != -1;) {
        switch (c) {
        case 'o': out = optarg; break;
        case 'n': frames = atoi(optarg); break;
        case 't': teach = atoi(optarg); break;
        case 's': seed = (unsigned)atoi(optarg); break;
        case 'v': vmax = atof(optarg); break;
        case 'V': video = optarg; break;
        case 'W': width = atoi(optarg); break;
        case 'H': height = atoi(optarg); break;
        case 'r': ramp = atof(optarg); break;
        case 'T': tint = atof(optarg); break;
        default: fprintf(stderr, "usage: xbv-render-frames --out DIR [--frames N] [--teach-frames N]\n"); return 2;
        }
    }
    if (out.empty() || frames < 1 || teach < 1 || width < 0 || height < 0) {
        fprintf(stderr, "usage: xbv-render-frames --out DIR [--frames N] [--teach-frames N]\n");
        return 2;
    }
    World w(width, height, 0, 0, ramp, tint);
    std::filesystem::create_directories(out + "/seq");
    std::filesystem::create_directories(out + "/teach");
    char err[256];
    if (xb_camera_write_yaml(&w.cam, (out + "/camera.yaml").c_str(), err, sizeof err)) {
        fprintf(stderr, "xbv-render-frames: %s\n", err);
        return 1;
    }
    std::mt19937 rng(seed);
    std::ofstream labels(out + "/teach.labels");
    labels << "# truth regions of rendered frames (xbv-render-frames)\n";
    for (int i = 0; i < teach; i++) {
        xb_render_scene_t s = random_scene(rng, 8, 0.0, 0.5, true);
        std::vector<uint8_t> img = w.render(s);
        write_png(w, img, numbered(out + "/teach", i));
        labels << "image teach" << numbered("", i) << "\n";
        for (const xbv::Region &g : truth_regions(w, s)) {
            labels << xbv::kClassNames[g.cls] << " poly";
            for (const cv::Point &p : g.poly)
                labels << " " << p.x << " " << p.y;
            labels << "\n";
        }
    }
    std::ofstream truth(out + "/truth.csv");
    truth << "frame,team,id,x,y,phi\n";
    xb_render_scene_t s = random_scene(rng, 8, 0.0, vmax, true);
    cv::VideoWriter vw;
    if (!video.empty() &&
        !vw.open(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 50.0, cv::Size(w.cam.width, w.cam.height))) {
        fprintf(stderr, "xbv-render-frames: cannot write video %s\n", video.c_str());
        return 1;
    }
    for (int i = 0; i < frames; i++, advance(s, 0.02, w.field)) {
        std::vector<uint8_t> img = w.render(s);
        write_png(w, img, numbered(out + "/seq", i));
        if (vw.isOpened())
            vw.write(cv::imread(numbered(out + "/seq", i)));
        for (int k = 0; k < s.num_robots; k++)
            truth << i << "," << s.robots[k].team << "," << s.robots[k].id << "," << s.robots[k].x << ","
                  << s.robots[k].y << "," << s.robots[k].phi << "\n";
    }
    /* One FRAME that announces 768x576 RGB8 but carries only 1000 bytes. */
    std::vector<uint8_t> data(1000, 0);
    xb_frame_t f = rgb_frame(w, data, 0);
    f.seq = 10; /* after a 10-frame capture: no sequence gap */
    std::vector<uint8_t> enc(xb_frame_t_encoded_size(&f));
    xb_frame_t_encode(enc.data(), 0, (int)enc.size(), &f);
    std::ofstream(out + "/bad-frame.lcm", std::ios::binary).write((const char *)enc.data(), (std::streamsize)enc.size());
    return 0;
}
