/* Headless rendering of a log (render.hpp). */
#include "render.hpp"

#include <QImage>
#include <QPainter>
#include <chrono>
#include <cmath>
#include <sys/stat.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "log_player.hpp"
#include "xb_proc.h"

namespace viewer {

namespace {

double secs_since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/* CPU time of the process (all threads), seconds: on a shared machine the honest cost. */
double cpu_now()
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

bool ends_with(const std::string &s, const std::string &e)
{
    return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

/* Paints the world into img (RGB32) and returns the painting time. */
double paint(Scene &scene, const World &w, QImage &img)
{
    auto t0 = std::chrono::steady_clock::now();
    QPainter p(&img);
    scene.paint(p, w, nullptr);
    p.end();
    return secs_since(t0);
}

} // namespace

int render_log(const RenderOptions &o, Scene &scene, RenderStats *st, std::string *err)
{
    auto t_start = std::chrono::steady_clock::now();
    double cpu_start = cpu_now();
    LogIndex log;
    if (log.open(o.log, err) != 0)
        return -1;
    st->index_seconds = secs_since(t_start);
    st->lost_events = log.lost_events();
    World world;
    LogPlayer player(log, world);
    scene.resize(o.width, o.height);
    scene.fit();
    QImage img(o.width, o.height, QImage::Format_RGB32);
    cv::Mat bgr;

    if (o.one) {
        player.seek((o.at < 0 ? log.end_utime() : log.start_utime()) + (int64_t)(o.at * 1e6));
        st->paint_seconds = paint(scene, world, img);
        st->frames = 1;
        st->bad_input = world.bad_input();
        if (!img.save(QString::fromStdString(o.out), "PNG")) {
            *err = o.out + ": cannot write the PNG";
            return -1;
        }
        st->wall_seconds = secs_since(t_start);
        return 0;
    }

    int64_t t0 = log.start_utime() + (o.from > 0 ? (int64_t)(o.from * 1e6) : 0);
    int64_t t1 = o.to >= 0 ? std::min(log.end_utime(), log.start_utime() + (int64_t)(o.to * 1e6)) : log.end_utime();
    if (t1 < t0) {
        *err = "--from is after --to or after the log's end";
        return -1;
    }
    st->log_seconds = (t1 - t0) * 1e-6;
    int n = std::max(1, (int)std::ceil(st->log_seconds * o.fps - 1e-6));
    bool video = ends_with(o.out, ".mp4") || ends_with(o.out, ".avi") || ends_with(o.out, ".mkv");
    cv::VideoWriter writer;
    if (video) {
        int fourcc = ends_with(o.out, ".avi") ? cv::VideoWriter::fourcc('M', 'J', 'P', 'G')
                                              : cv::VideoWriter::fourcc('m', 'p', '4', 'v');
        if (!writer.open(o.out, cv::CAP_FFMPEG, fourcc, o.fps, cv::Size(o.width, o.height))) {
            *err = o.out + ": OpenCV cannot open a video writer for it";
            return -1;
        }
    } else {
        struct stat sb;
        if (stat(o.out.c_str(), &sb) != 0 && mkdir(o.out.c_str(), 0777) != 0) {
            *err = o.out + ": cannot create the directory";
            return -1;
        }
    }
    player.seek(t0);
    for (int k = 0; k < n && !xb_proc_stopping(); k++) {
        player.advance_to(t0 + (int64_t)std::llround(k * 1e6 / o.fps));
        st->paint_seconds += paint(scene, world, img);
        if (video) {
            /* RGB32 is B, G, R, A in memory on this (little-endian) machine. */
            cv::Mat bgra(o.height, o.width, CV_8UC4, img.bits(), img.bytesPerLine());
            cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);
            writer.write(bgr);
        } else {
            char name[32];
            snprintf(name, sizeof name, "/frame-%06d.png", k);
            if (!img.save(QString::fromStdString(o.out + name), "PNG")) {
                *err = o.out + name + ": cannot write";
                return -1;
            }
        }
        st->frames++;
    }
    writer.release();
    st->bad_input = world.bad_input();
    st->wall_seconds = secs_since(t_start);
    st->cpu_seconds = cpu_now() - cpu_start;
    return 0;
}

} // namespace viewer
