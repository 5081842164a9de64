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
        rgb_ = rgb;
        pic_utime_ = f.utime;
        pic_seq_ = f.seq;
        pic_mode_ = mode;
        return true;
    }

    void paint_pixel_view(PaintContext &c)
    {
        const auto &cp = static_cast<const CameraProjector &>(c.proj);
        Vec2 o = cp.pixel(0, 0), ex = cp.pixel(1, 0), ey = cp.pixel(0, 1);
        QImage img(rgb_.data, rgb_.cols, rgb_.rows, (qsizetype)rgb_.step, QImage::Format_RGB888);
        c.p.save();
        c.p.setTransform(QTransform(ex.x - o.x, ex.y - o.y, ey.x - o.x, ey.y - o.y, o.x, o.y));
        c.p.drawImage(QPointF(0, 0), img);
        c.p.restore();
    }

    /* The warp map (screen pixel -> image pixel) is computed on a 4-pixel grid and
     * interpolated, and only when the view, the window or the image size change. */
    void paint_field_view(PaintContext &c)
    {
        int w = (int)c.width, h = (int)c.height;
        std::vector<double> key = {c.proj.map(0, 0).x, c.proj.map(0, 0).y, c.proj.map(1, 0).x, c.proj.map(1, 0).y,
                                   (double)w, (double)h, (double)rgb_.cols, (double)rgb_.rows,
                                   c.cfg.camera.fx, c.cfg.camera.tvec[0], c.cfg.camera.tvec[2]};
        if (key != map_key_) {
            const int k = 4;
            int gw = w / k + 2, gh = h / k + 2;
            cv::Mat gx(gh, gw, CV_32F), gy(gh, gw, CV_32F);
            for (int j = 0; j < gh; j++)
                for (int i = 0; i < gw; i++) {
                    double x, y, u = -1, v = -1;
                    if (c.proj.unmap(Vec2{(double)i * k, (double)j * k}, 0, &x, &y))
                        xb_camera_project(&c.cfg.camera, x, y, 0, &u, &v);
                    gx.at<float>(j, i) = std::isfinite(u) ? (float)u : -1.f;
                    gy.at<float>(j, i) = std::isfinite(v) ? (float)v : -1.f;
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
            map_key_ = key;
        }
        cv::remap(rgb_, warped_, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0, 0, 0));
        QImage img(warped_.data, warped_.cols, warped_.rows, (qsizetype)warped_.step, QImage::Format_RGB888);
        c.p.drawImage(QPointF(0, 0), img);
    }

    cv::Mat rgb_, warped_, map1_, map2_;
    std::vector<double> map_key_;
    int64_t pic_utime_ = -1, pic_seq_ = -1;
    int pic_mode_ = -1;
    Classifier classifier_;
    bool classifier_tried_ = false;
};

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
                /* markers sit on the robot tops, the ball on the floor: boxes are drawn at robot height */
                double z = s.color_class == xb::segment_t::CLASS_ORANGE ? 0.02 : kRobotHeight;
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
