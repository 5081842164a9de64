/* Inputs of the vision: LUT files (round trip; missing, wrong magic,
 * version, bits, size, unknown class -> a clear message, no crash), frames
 * (truncated, wrong size, stride, unknown format -> rejected with the
 * reason), and the pixel formats RGB8, BGR8, YUYV, BAYER_RGGB8 and JPEG of
 * one rendered scene, each giving the robots of the RGB8 frame. */
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <filesystem>
#include <lcm/eventlog.h>
#include <sys/stat.h>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

#include "scenes.hpp"
#include "../../sim/render/test/check_main.hpp"

using namespace xbv_test;

namespace {
std::string tmpfile_path(const char *tag) { return std::string("/tmp/xbv-") + tag + "-" + std::to_string(getpid()); }

void write_bytes(const std::string &path, const std::vector<uint8_t> &b)
{
    FILE *f = fopen(path.c_str(), "wb");
    ck_assert(f);
    fwrite(b.data(), 1, b.size(), f);
    fclose(f);
}

std::vector<uint8_t> read_bytes(const std::string &path)
{
    FILE *f = fopen(path.c_str(), "rb");
    ck_assert(f);
    std::vector<uint8_t> b;
    int c;
    while ((c = fgetc(f)) != EOF)
        b.push_back((uint8_t)c);
    fclose(f);
    return b;
}

void expect_lut_error(const std::string &path, const char *words)
{
    xbv_lut_t lut;
    char err[256] = "";
    ck_assert_int_eq(xbv_lut_load(&lut, path.c_str(), err, sizeof err), -1);
    ck_assert_msg(strstr(err, words) && strstr(err, path.c_str()), "message '%s' lacks '%s' or the path", err, words);
    ck_assert(lut.table == nullptr);
}
} // namespace

START_TEST(lut_files)
{
    xbv_lut_t lut, back;
    char err[256];
    ck_assert_int_eq(xbv_lut_init(&lut, 5), 0);
    for (size_t i = 0; i < lut.size; i++)
        lut.table[i] = (uint8_t)(i % 8 == 7 ? XBV_LUT_NONE : i % 8);
    std::string p = tmpfile_path("lut");
    ck_assert_msg(xbv_lut_save(&lut, p.c_str(), err, sizeof err) == 0, "%s", err);
    ck_assert_msg(xbv_lut_load(&back, p.c_str(), err, sizeof err) == 0, "%s", err);
    ck_assert_int_eq(back.bits, 5);
    ck_assert(memcmp(back.table, lut.table, lut.size) == 0);
    xbv_lut_free(&back);
    std::vector<uint8_t> good = read_bytes(p);
    ck_assert_int_eq(good.size(), 16 + 32768);

    expect_lut_error("/nonexistent/x.lut", "cannot open");
    std::vector<uint8_t> b = good;
    b[0] = 'Y';
    write_bytes(p, b);
    expect_lut_error(p, "bad magic");
    b = good;
    b[8] = 2;
    write_bytes(p, b);
    expect_lut_error(p, "version 2");
    b = good;
    b[12] = 9;
    write_bytes(p, b);
    expect_lut_error(p, "9 bits");
    b = good;
    b.resize(16 + 1000);
    write_bytes(p, b);
    expect_lut_error(p, "wrong size");
    b = good;
    b.push_back(0);
    write_bytes(p, b);
    expect_lut_error(p, "wrong size");
    b = good;
    b[16 + 77] = 42;
    write_bytes(p, b);
    expect_lut_error(p, "unknown class 42");
    b.resize(5);
    write_bytes(p, b);
    expect_lut_error(p, "bad magic");
    unlink(p.c_str());
    xbv_lut_free(&lut);
}
END_TEST

static xb_frame_t frame_of(std::vector<uint8_t> &data, int w, int h, int stride, int fmt)
{
    xb_frame_t f{};
    f.seq = 7;
    f.width = w;
    f.height = h;
    f.stride = stride;
    f.pixel_format = (int8_t)fmt;
    f.size = (int32_t)data.size();
    f.data = data.data();
    return f;
}

START_TEST(bad_frames)
{
    std::vector<uint8_t> d(100 * 50 * 3);
    xb_frame_t f = frame_of(d, 100, 50, 300, XB_FRAME_T_PIXEL_RGB8);
    ck_assert(xbv::check_frame(f, 100, 50).empty());
    ck_assert(xbv::check_frame(f, 768, 576).find("size 100x50, calibration is 768x576") != std::string::npos);
    f.size -= 1;
    ck_assert(xbv::check_frame(f, 100, 50).find("truncated, 14999 bytes of 15000") != std::string::npos);
    f.size += 1;
    f.stride = 200;
    ck_assert(xbv::check_frame(f, 100, 50).find("stride 200 < 300") != std::string::npos);
    f.stride = 300;
    f.pixel_format = 9;
    ck_assert(xbv::check_frame(f, 100, 50).find("unknown pixel format 9") != std::string::npos);
    f.pixel_format = XB_FRAME_T_PIXEL_YUYV;
    f.width = 101;
    ck_assert(xbv::check_frame(f, 101, 50).find("even width") != std::string::npos);
    f.width = 100;
    f.stride = 200;
    f.size = 200 * 49 + 199;
    ck_assert(xbv::check_frame(f, 100, 50).find("truncated") != std::string::npos);
    f.size = -3;
    ck_assert(!xbv::check_frame(f, 100, 50).empty());
}
END_TEST

namespace {
std::vector<uint8_t> to_yuyv(const std::vector<uint8_t> &rgb, int w, int h)
{
    std::vector<uint8_t> out((size_t)w * h * 2);
    for (size_t i = 0; i < (size_t)w * h; i += 2) {
        double y[2], u = 0, v = 0;
        for (int k = 0; k < 2; k++) {
            const uint8_t *p = &rgb[3 * (i + k)];
            /* BT.601 limited range, as OpenCV's YUV2RGB_YUYV decodes it */
            y[k] = 16 + 0.257 * p[0] + 0.504 * p[1] + 0.098 * p[2];
            u += 0.5 * (-0.148 * p[0] - 0.291 * p[1] + 0.439 * p[2]) + 64;
            v += 0.5 * (0.439 * p[0] - 0.368 * p[1] - 0.071 * p[2]) + 64;
        }
        uint8_t *q = &out[2 * i];
        q[0] = (uint8_t)std::clamp(y[0] + 0.5, 0.0, 255.0);
        q[1] = (uint8_t)std::clamp(u + 0.5, 0.0, 255.0);
        q[2] = (uint8_t)std::clamp(y[1] + 0.5, 0.0, 255.0);
        q[3] = (uint8_t)std::clamp(v + 0.5, 0.0, 255.0);
    }
    return out;
}

std::vector<uint8_t> to_bayer_rggb(const std::vector<uint8_t> &rgb, int w, int h)
{
    std::vector<uint8_t> out((size_t)w * h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            int ch = (y % 2 == 0) ? (x % 2 == 0 ? 0 : 1) : (x % 2 == 0 ? 1 : 2);
            out[(size_t)y * w + x] = rgb[3 * ((size_t)y * w + x) + ch];
        }
    return out;
}

int robots_right(const xb_render_scene_t &s, const xbv::Result &r)
{
    int n = 0;
    for (int k = 0; k < s.num_robots; k++)
        for (const xbv_robot_t &d : r.robots)
            if (d.team == s.robots[k].team && d.id == s.robots[k].id &&
                std::hypot(d.x - s.robots[k].x, d.y - s.robots[k].y) < 0.02) {
                n++;
                break;
            }
    return n;
}
} // namespace

/* The frame of a rendered RGB image in pixel format fmt (data kept in buf). */
static xb_frame_t encode(const std::vector<uint8_t> &rgb, int W, int H, int fmt, std::vector<uint8_t> &buf)
{
    int stride = W * 3;
    switch (fmt) {
    case XB_FRAME_T_PIXEL_RGB8: buf = rgb; break;
    case XB_FRAME_T_PIXEL_BGR8:
        buf.resize(rgb.size());
        for (size_t i = 0; i < rgb.size(); i += 3) {
            buf[i] = rgb[i + 2];
            buf[i + 1] = rgb[i + 1];
            buf[i + 2] = rgb[i];
        }
        break;
    case XB_FRAME_T_PIXEL_YUYV: buf = to_yuyv(rgb, W, H), stride = W * 2; break;
    case XB_FRAME_T_PIXEL_BAYER_RGGB8: buf = to_bayer_rggb(rgb, W, H), stride = W; break;
    case XB_FRAME_T_PIXEL_JPEG: {
        cv::Mat bgr;
        cv::cvtColor(cv::Mat(H, W, CV_8UC3, (void *)rgb.data()), bgr, cv::COLOR_RGB2BGR);
        cv::imencode(".jpg", bgr, buf, {cv::IMWRITE_JPEG_QUALITY, 95});
        stride = 0;
        break;
    }
    }
    return frame_of(buf, W, H, stride, fmt);
}

START_TEST(pixel_formats)
{
    World w;
    int W = w.cam.width, H = w.cam.height;
    std::mt19937 rng(8);
    xb_render_scene_t s = random_scene(rng, 8, 0.0, 1.0, true);
    std::vector<uint8_t> rgb = w.render(s);
    const char *names[] = {"RGB8", "BGR8", "YUYV", "BAYER_RGGB8", "JPEG"};
    for (int fmt = 0; fmt <= XB_FRAME_T_PIXEL_JPEG; fmt++) {
        /* Colours are taught on frames that went through the same format, as teach-colors would see them. */
        std::vector<uint8_t> buf;
        cv::Mat back;
        std::string err;
        xbv_lut_t lut = teach_rendered(w, 3, 4, xbv::default_params(xbv::Space::RGB), 5, [&](std::vector<uint8_t> &img) {
            xb_frame_t f = encode(img, W, H, fmt, buf);
            ck_assert(xbv::frame_to_rgb(f, back, err));
            return back;
        });
        xbv::Pipeline pipe(w.cam, lut, xbv::PipelineOptions{});
        xb_frame_t f = encode(rgb, W, H, fmt, buf);
        ck_assert_msg(pipe.process_frame(f, err), "%s: %s", names[fmt], err.c_str());
        int n = robots_right(s, pipe.result());
        /* Decoded colours agree with the rendered ones (BT.601 range differences aside). */
        ck_assert(xbv::frame_to_rgb(f, back, err));
        cv::Mat diff;
        cv::absdiff(back, cv::Mat(H, W, CV_8UC3, rgb.data()), diff);
        cv::Scalar md = cv::mean(diff);
        double med = std::max({md[0], md[1], md[2]});
        printf("%-12s %2d of 16 robots with team, ID and position (< 2 cm); mean |decoded - rendered| worst channel %.2f\n",
               names[fmt], n, med);
        ck_assert_msg(med < 4.0, "%s decodes to other colours (the wrong Bayer phase gives 6.2) (mean difference %.2f)", names[fmt], med);
        ck_assert_msg(n >= (fmt <= XB_FRAME_T_PIXEL_BGR8 ? 16 : 15), "%s: %d robots", names[fmt], n);
    }
    /* a truncated frame and garbage JPEG are rejected, not processed */
    xbv::Pipeline pipe(w.cam, teach_rendered(w, 1, 4), xbv::PipelineOptions{});
    std::string err;
    xb_frame_t f = frame_of(rgb, W, H, W * 3, XB_FRAME_T_PIXEL_RGB8);
    f.size = W * 3 * 100;
    ck_assert(!pipe.process_frame(f, err));
    ck_assert(err.find("truncated") != std::string::npos);
    std::vector<uint8_t> junk(5000, 0x5a);
    f = frame_of(junk, W, H, 0, XB_FRAME_T_PIXEL_JPEG);
    ck_assert(!pipe.process_frame(f, err));
    ck_assert(err.find("JPEG") != std::string::npos);
}
END_TEST

/* teach-colors input from an LCM log: the N-th FRAME of a channel, any pixel format. */
START_TEST(label_frames_from_log)
{
    World w;
    int W = w.cam.width, H = w.cam.height;
    std::mt19937 rng(2);
    std::vector<uint8_t> a = w.render(random_scene(rng, 2, 0, 0, false)), b = w.render(random_scene(rng, 2, 0, 0, false));
    std::string dir = tmpfile_path("logdir");
    mkdir(dir.c_str(), 0700);
    lcm_eventlog_t *log = lcm_eventlog_create((dir + "/run.lcm").c_str(), "w");
    ck_assert(log);
    std::vector<uint8_t> buf;
    const struct {
        const char *channel;
        std::vector<uint8_t> *img;
        int fmt;
    } events[] = {{"FRAME", &a, XB_FRAME_T_PIXEL_RGB8}, {"OTHER", &a, XB_FRAME_T_PIXEL_RGB8},
                  {"FRAME", &b, XB_FRAME_T_PIXEL_YUYV}};
    for (const auto &e : events) {
        xb_frame_t f = encode(*e.img, W, H, e.fmt, buf);
        std::vector<uint8_t> enc(xb_frame_t_encoded_size(&f));
        xb_frame_t_encode(enc.data(), 0, (int)enc.size(), &f);
        lcm_eventlog_event_t ev{};
        ev.channel = (char *)e.channel;
        ev.channellen = (int32_t)strlen(e.channel);
        ev.data = enc.data();
        ev.datalen = (int32_t)enc.size();
        ck_assert_int_eq(lcm_eventlog_write_event(log, &ev), 0);
    }
    lcm_eventlog_destroy(log);
    FILE *lf = fopen((dir + "/l.labels").c_str(), "w");
    fputs("frame run.lcm 1\ncarpet rect 10 10 20 20\nframe run.lcm 0 OTHER\nframe run.lcm 7\n", lf);
    fclose(lf);
    std::vector<xbv::LabelledImage> li;
    std::string err;
    ck_assert_msg(xbv::parse_labels(dir + "/l.labels", li, err), "%s", err.c_str());
    ck_assert_int_eq(li.size(), 3);
    ck_assert_int_eq(li[0].regions.size(), 1);
    cv::Mat rgb;
    ck_assert_msg(xbv::load_labelled_image(li[0], "", rgb, err), "%s", err.c_str());
    cv::Mat diff;
    cv::absdiff(rgb, cv::Mat(H, W, CV_8UC3, b.data()), diff); /* second FRAME: b, through YUYV */
    ck_assert(cv::mean(diff)[1] < 4.0);
    ck_assert(xbv::load_labelled_image(li[1], "", rgb, err));
    ck_assert(cv::norm(rgb, cv::Mat(H, W, CV_8UC3, a.data()), cv::NORM_INF) == 0);
    ck_assert(!xbv::load_labelled_image(li[2], "", rgb, err));
    ck_assert_msg(err.find("no frame 7 on FRAME") != std::string::npos, "%s", err.c_str());
    li[0].log_path = dir + "/l.labels"; /* not a log */
    ck_assert(!xbv::load_labelled_image(li[0], "", rgb, err));
    /* label syntax errors name the file and line */
    lf = fopen((dir + "/bad.labels").c_str(), "w");
    fputs("image x.png\nred rect 1 2 3 4\n", lf);
    fclose(lf);
    ck_assert(!xbv::parse_labels(dir + "/bad.labels", li, err));
    ck_assert_msg(err.find("bad.labels:2: unknown class 'red'") != std::string::npos, "%s", err.c_str());
    std::filesystem::remove_all(dir);
}
END_TEST

int main(void) { return xb_check_main("vision_input", {lut_files, bad_frames, pixel_formats, label_frames_from_log}); }
