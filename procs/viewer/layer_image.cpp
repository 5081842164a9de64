/* The live image (§4.5): the camera frame under the overlay, in the pixel
 * view as it is, in the field view warped onto the field plane through the
 * camera model; or its colour classes.  Also the SEGMENTS layer, which lives
 * in the same pixel coordinates. */
#include "frame_image.hpp"
#include "layers.hpp"
#include "style.hpp"
#include "xb/segment_t.hpp"

#include <QImage>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace viewer {

namespace {

/* Screen point of an image pixel in either view: direct in the pixel view,
 * through the floor plane (height z) in the field view. */
bool pixel_on_screen(const PaintContext &c, double u, double v, double z, Vec2 *s)
{
    if (c.mode == ViewMode::PIXEL) {
        *s = static_cast<const CameraProjector &>(c.proj).pixel(u, v);
        return true;
    }
    double x, y;
    if (xb_camera_backproject(&c.cfg.camera, u, v, z, &x, &y) != 0)
        return false;
    return c.proj.map(x, y, z, s);
}

class ImageLayer : public Layer {
  public:
    ImageLayer() : Layer("image", "camera frame or its colour classes (FRAME)") { on = true; }
    int mode = 1; /* 0 off, 1 camera, 2 classified */

    void paint(PaintContext &c) override
    {
        if (mode == 0 || c.w.frames.empty() || !c.cfg.has_camera)
            return;
        const auto &st = c.w.frames.begin()->second;
        if (!fresh(c.w, st.rx))
            return;
        if (!update_picture(c, st.msg))
            return;
        if (c.mode == ViewMode::PIXEL)
            paint_pixel_view(c);
        else
            paint_field_view(c);
        c.image_drawn = true;
    }

  private:
    bool update_picture(const PaintContext &c, const xb::frame_t &f)
    {
        if (f.utime == pic_utime_ && f.seq == pic_seq_ && mode == pic_mode_ && !rgb_.empty())
            return true;
        std::string why;
        cv::Mat rgb = frame_to_rgb(f, &why);
        if (rgb.empty())
            return false;
        if (mode == 2) {
            if (!classifier_tried_) {
                classifier_tried_ = true;
                if (!c.cfg.lut_path.empty())
                    classifier_.load(c.cfg.lut_path, &why);
            }
            if (classifier_.loaded())
                rgb = classifier_.classify(rgb);
        }
        /* Kept as QImage::Format_RGB32 (B, G, R, A bytes): the painter blits it without conversion. */
        cv::cvtColor(rgb, rgb_, cv::COLOR_RGB2BGRA);
        pic_utime_ = f.utime;
        pic_seq_ = f.seq;
        pic_mode_ = mode;
        return true;
    }

    void paint_pixel_view(PaintContext &c)
    {
        const auto &cp = static_cast<const CameraProjector &>(c.proj);
        Vec2 o = cp.pixel(0, 0), ex = cp.pixel(1, 0), ey = cp.pixel(0, 1);
        QImage img(rgb_.data, rgb_.cols, rgb_.rows, (qsizetype)rgb_.step, QImage::Format_RGB32);
        c.p.save();
        c.p.setTransform(QTransform(ex.x - o.x, ex.y - o.y, ey.x - o.x, ey.y - o.y, o.x, o.y));
        c.p.drawImage(QPointF(0, 0), img);
        c.p.restore();
    }

    /* Where an image pixel lands on the screen through the floor plane; false if nowhere. */
    static bool floor_to_screen(const PaintContext &c, double u, double v, Vec2 *s)
    {
        double x, y;
        return xb_camera_backproject(&c.cfg.camera, u, v, 0, &x, &y) == 0 && c.proj.map(x, y, 0, s);
    }

    /* An overhead camera without distortion maps the floor affinely: then the image is
     * drawn through a QTransform.  Otherwise a warp map (screen pixel -> image pixel),
     * computed on a 4-pixel grid and interpolated, and only when the view changes. */
    void update_warp(const PaintContext &c, int w, int h)
    {
        Vec2 o, ex, ey;
        affine_ = floor_to_screen(c, 0, 0, &o) && floor_to_screen(c, rgb_.cols, 0, &ex) &&
                  floor_to_screen(c, 0, rgb_.rows, &ey);
        for (int j = 0; j <= 4 && affine_; j++)
            for (int i = 0; i <= 4 && affine_; i++) {
                double u = rgb_.cols * i / 4.0, v = rgb_.rows * j / 4.0;
                Vec2 s;
                double ax = o.x + (ex.x - o.x) * u / rgb_.cols + (ey.x - o.x) * v / rgb_.rows;
                double ay = o.y + (ex.y - o.y) * u / rgb_.cols + (ey.y - o.y) * v / rgb_.rows;
                affine_ = floor_to_screen(c, u, v, &s) && std::hypot(s.x - ax, s.y - ay) < 0.3;
            }
        if (affine_) {
            to_screen_ = QTransform((ex.x - o.x) / rgb_.cols, (ex.y - o.y) / rgb_.cols, (ey.x - o.x) / rgb_.rows,
                                    (ey.y - o.y) / rgb_.rows, o.x, o.y);
            return;
        }
        CameraProjector cam(c.cfg.camera, unused_view_);
        const int k = 4;
        int gw = w / k + 2, gh = h / k + 2;
        cv::Mat gx(gh, gw, CV_32F), gy(gh, gw, CV_32F);
        for (int j = 0; j < gh; j++)
            for (int i = 0; i < gw; i++) {
                double x, y, u = -1, v = -1;
                if (!c.proj.unmap(Vec2{(double)i * k, (double)j * k}, 0, &x, &y) || !cam.project(x, y, 0, &u, &v))
                    u = v = -1;
                gx.at<float>(j, i) = (float)u;
                gy.at<float>(j, i) = (float)v;
            }
        /* bilinear between the grid points: pixel (x, y) lies at grid (x / k, y / k) */
        cv::Mat fx(h, w, CV_32F), fy(h, w, CV_32F);
        for (int y = 0; y < h; y++) {
            int j = y / k;
            float b = (float)(y - j * k) / k;
            for (int x = 0; x < w; x++) {
                int i = x / k;
                float a = (float)(x - i * k) / k;
                auto lerp = [&](const cv::Mat &g) {
                    return (1 - b) * ((1 - a) * g.at<float>(j, i) + a * g.at<float>(j, i + 1)) +
                           b * ((1 - a) * g.at<float>(j + 1, i) + a * g.at<float>(j + 1, i + 1));
                };
                fx.at<float>(y, x) = lerp(gx);
                fy.at<float>(y, x) = lerp(gy);
            }
        }
        cv::convertMaps(fx, fy, map1_, map2_, CV_16SC2);
    }

    void paint_field_view(PaintContext &c)
    {
        int w = (int)c.width, h = (int)c.height;
        std::vector<double> key = {c.proj.map(0, 0).x, c.proj.map(0, 0).y, c.proj.map(1, 0).x, c.proj.map(1, 0).y,
                                   (double)w, (double)h, (double)rgb_.cols, (double)rgb_.rows,
                                   c.cfg.camera.fx, c.cfg.camera.tvec[0], c.cfg.camera.tvec[2], c.cfg.camera.dist[0]};
        if (key != map_key_) {
            update_warp(c, w, h);
            map_key_ = key;
        }
        if (affine_) {
            QImage img(rgb_.data, rgb_.cols, rgb_.rows, (qsizetype)rgb_.step, QImage::Format_RGB32);
            c.p.save();
            c.p.setTransform(to_screen_);
            c.p.drawImage(QPointF(0, 0), img);
            c.p.restore();
            return;
        }
        cv::remap(rgb_, warped_, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0, 0, 0, 255));
        QImage img(warped_.data, warped_.cols, warped_.rows, (qsizetype)warped_.step, QImage::Format_RGB32);
        c.p.drawImage(QPointF(0, 0), img);
    }

    cv::Mat rgb_, warped_, map1_, map2_;
    bool affine_ = false;
    QTransform to_screen_;
    ViewTransform unused_view_; /* the warp map needs the camera projection only */
    std::vector<double> map_key_;
    int64_t pic_utime_ = -1, pic_seq_ = -1;
    int pic_mode_ = -1;
    Classifier classifier_;
    bool classifier_tried_ = false;
};

/* Which plane a region lies in, for drawing it in the field view: markers on the
 * robot tops, the ball and the lines on the floor.  White is both (ID markers and
 * field lines): a white region larger than a marker is a line. */
double segment_height(const xb::segment_t &s)
{
    using S = xb::segment_t;
    const int kMarkerPx = 14; /* a Ø40 mm marker is ~5 px at 4 m; blur and merging make it larger */
    switch (s.color_class) {
    case S::CLASS_YELLOW:
    case S::CLASS_BLUE:
    case S::CLASS_GREEN:
    case S::CLASS_BLACK: return kRobotHeight;
    case S::CLASS_WHITE: return s.x1 - s.x0 < kMarkerPx && s.y1 - s.y0 < kMarkerPx ? kRobotHeight : 0;
    case S::CLASS_ORANGE: return 0.0215;
    default: return 0;
    }
}

class SegmentsLayer : public Layer {
  public:
    SegmentsLayer() : Layer("segments", "colour regions of the vision (SEGMENTS)") {}
    void paint(PaintContext &c) override
    {
        if (!c.cfg.has_camera)
            return;
        c.p.setBrush(Qt::NoBrush);
        for (const auto &cam : c.w.segments) {
            if (!fresh(c.w, cam.second.rx))
                continue;
            for (const auto &s : cam.second.msg.segments) {
                Vec2 a, b, m;
                double z = segment_height(s);
                if (!pixel_on_screen(c, s.x0, s.y0, z, &a) || !pixel_on_screen(c, s.x1 + 1, s.y1 + 1, z, &b) ||
                    !pixel_on_screen(c, s.cx, s.cy, z, &m))
                    continue;
                c.p.setPen(QPen(class_colour(s.color_class), 1));
                c.p.drawRect(QRectF(qp(a), qp(b)).normalized());
                c.p.drawPoint(qp(m));
            }
        }
    }
};

} // namespace

std::unique_ptr<Layer> make_image_layer() { return std::make_unique<ImageLayer>(); }
std::unique_ptr<Layer> make_segments_layer() { return std::make_unique<SegmentsLayer>(); }

void image_layer_set_mode(Layer *l, int m)
{
    if (auto *il = dynamic_cast<ImageLayer *>(l))
        il->mode = m < 0 || m > 2 ? 1 : m;
}
int image_layer_mode(const Layer *l)
{
    auto *il = dynamic_cast<const ImageLayer *>(l);
    return il ? il->mode : 0;
}

} // namespace viewer
