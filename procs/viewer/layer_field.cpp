/* The field layer: carpet, markings (shared with the renderer), goals.  The
 * projected outlines are kept until the view changes: a frame only strokes them. */
#include "../sim/render/field_lines.hpp"
#include "layers.hpp"
#include "style.hpp"

#include <QPainterPath>
#include <QPolygonF>
#include <cmath>

namespace viewer {

namespace {

void add_line(QPainterPath &path, const Projector &proj, Vec2 a, Vec2 b)
{
    /* Straight in the field view; the pixel view may bend it (lens distortion): sample it. */
    const int n = proj.affine() ? 1 : 16;
    path.moveTo(qp(proj.map(a.x, a.y)));
    for (int k = 1; k <= n; k++)
        path.lineTo(qp(proj.map(a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n)));
}

class FieldLayer : public Layer {
  public:
    FieldLayer() : Layer("field", "carpet, lines and goals") {}
    void paint(PaintContext &c) override
    {
        update_geometry(c);
        bool blue_pos = !c.w.has_referee || c.w.referee.msg.blue_on_positive_half;
        if (c.image_drawn) {
            /* thin lines over the camera image (the real carpet and lines show through) */
            c.p.save();
            c.p.setRenderHint(QPainter::Antialiasing, false);
            draw(c.p, QColor(255, 255, 255, 140), blue_pos);
            c.p.restore();
            return;
        }
        /* Without an image the field looks the same every frame: painted once per view into a picture. */
        int w = (int)c.width, h = (int)c.height;
        if (picture_.width() != w || picture_.height() != h || picture_key_ != key_ || picture_blue_pos_ != blue_pos) {
            picture_ = QImage(w, h, QImage::Format_RGB32);
            picture_.fill(kBackground);
            QPainter p(&picture_);
            p.setRenderHint(QPainter::Antialiasing, true);
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(28, 100, 40));
            p.drawPolygon(carpet_);
            draw(p, QColor(235, 235, 235), blue_pos);
            picture_key_ = key_;
            picture_blue_pos_ = blue_pos;
        }
        c.p.drawImage(QPointF(0, 0), picture_);
    }

  private:
    void update_geometry(const PaintContext &c)
    {
        const xb_field_params_t &f = c.cfg.field;
        Vec2 o = c.proj.map(0, 0), x = c.proj.map(1, 0), y = c.proj.map(0, 1);
        std::vector<double> key = {o.x, o.y, x.x, x.y, y.x, y.y, (double)c.mode, f.length, f.width, f.boundary,
                                   f.defense_radius, f.defense_stretch, f.goal_width, f.goal_depth};
        if (key == key_)
            return;
        key_ = key;
        xb_field_lines marks(f);
        double L = f.length / 2 + f.boundary, W = f.width / 2 + f.boundary;
        carpet_.clear();
        if (c.proj.affine()) {
            for (Vec2 v : {Vec2{-L, -W}, Vec2{L, -W}, Vec2{L, W}, Vec2{-L, W}})
                carpet_ << qp(c.proj.map(v.x, v.y));
        } else {
            for (int k = 0; k < 64; k++) { /* the outline, bent like the lines */
                double t = k / 16.0;
                int e = (int)t;
                double u = t - e;
                Vec2 v = e == 0 ? Vec2{-L + 2 * L * u, -W} : e == 1 ? Vec2{L, -W + 2 * W * u}
                         : e == 2 ? Vec2{L - 2 * L * u, W} : Vec2{-L, W - 2 * W * u};
                carpet_ << qp(c.proj.map(v.x, v.y));
            }
        }
        lines_ = QPainterPath();
        for (const auto &s : marks.segments())
            add_line(lines_, c.proj, {s.x0, s.y0}, {s.x1, s.y1});
        for (const auto &a : marks.arcs()) {
            int n = std::max(8, (int)((a.a1 - a.a0) * 12));
            lines_.moveTo(qp(c.proj.map(a.cx + a.r * std::cos(a.a0), a.cy + a.r * std::sin(a.a0))));
            for (int k = 1; k <= n; k++) {
                double t = a.a0 + (a.a1 - a.a0) * k / n;
                lines_.lineTo(qp(c.proj.map(a.cx + a.r * std::cos(t), a.cy + a.r * std::sin(t))));
            }
        }
        for (int side = 0; side < 2; side++) {
            double sg = side ? 1 : -1, gx = sg * f.length / 2, back = gx + sg * f.goal_depth, gw = f.goal_width / 2;
            goals_[side] = QPainterPath();
            add_line(goals_[side], c.proj, {gx, -gw}, {back, -gw});
            add_line(goals_[side], c.proj, {back, -gw}, {back, gw});
            add_line(goals_[side], c.proj, {back, gw}, {gx, gw});
        }
    }

    /* Goals: coloured for the team that defends them (the referee says which; +x is blue's by default). */
    void draw(QPainter &p, const QColor &line, bool blue_pos) const
    {
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(line, 1.5));
        p.drawPath(lines_);
        for (int side = 0; side < 2; side++) {
            p.setPen(QPen(team_fill((side == 1) == blue_pos ? 1 : 0), 3));
            p.drawPath(goals_[side]);
        }
    }

    std::vector<double> key_, picture_key_;
    QPolygonF carpet_;
    QPainterPath lines_, goals_[2];
    QImage picture_;
    bool picture_blue_pos_ = true;
};

} // namespace

std::unique_ptr<Layer> make_field_layer() { return std::make_unique<FieldLayer>(); }

} // namespace viewer
