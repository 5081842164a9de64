/* The field layer: carpet, markings (shared with the renderer), goals. */
#include "../sim/render/field_lines.hpp"
#include "layers.hpp"
#include "style.hpp"

#include <QPolygonF>
#include <cmath>

namespace viewer {

namespace {

class FieldLayer : public Layer {
  public:
    FieldLayer() : Layer("field", "carpet, lines and goals") {}
    void paint(PaintContext &c) override
    {
        const xb_field_params_t &f = c.cfg.field;
        if (lines_key_ != f.length + 7 * f.width + 13 * f.defense_radius) {
            lines_ = std::make_unique<xb_field_lines>(f);
            lines_key_ = f.length + 7 * f.width + 13 * f.defense_radius;
        }
        double L = f.length / 2 + f.boundary, W = f.width / 2 + f.boundary;
        bool image = c.image_drawn;
        if (!image) { /* carpet; with the camera image under it the real carpet shows */
            QPolygonF carpet;
            for (Vec2 v : {Vec2{-L, -W}, Vec2{L, -W}, Vec2{L, W}, Vec2{-L, W}})
                carpet << qp(c.proj.map(v.x, v.y));
            c.p.setPen(Qt::NoPen);
            c.p.setBrush(QColor(28, 100, 40));
            c.p.drawPolygon(carpet);
        }
        c.p.setBrush(Qt::NoBrush);
        c.p.setPen(QPen(image ? QColor(255, 255, 255, 140) : QColor(235, 235, 235), 1.5));
        for (const auto &s : lines_->segments())
            draw_field_line(c.p, c.proj, {s.x0, s.y0}, {s.x1, s.y1});
        for (const auto &a : lines_->arcs()) {
            int n = std::max(8, (int)((a.a1 - a.a0) * 12));
            for (int k = 0; k < n; k++) {
                double t0 = a.a0 + (a.a1 - a.a0) * k / n, t1 = a.a0 + (a.a1 - a.a0) * (k + 1) / n;
                draw_field_line(c.p, c.proj, {a.cx + a.r * std::cos(t0), a.cy + a.r * std::sin(t0)},
                                {a.cx + a.r * std::cos(t1), a.cy + a.r * std::sin(t1)});
            }
        }
        /* Goals: coloured for the team that defends them (the referee says which; +x is blue's by default). */
        bool blue_pos = !c.w.has_referee || c.w.referee.msg.blue_on_positive_half;
        for (int side = -1; side <= 1; side += 2) {
            int team = (side > 0) == blue_pos ? 1 : 0;
            double gx = side * f.length / 2, back = gx + side * f.goal_depth, gw = f.goal_width / 2;
            c.p.setPen(QPen(team_fill(team), 3));
            draw_field_line(c.p, c.proj, {gx, -gw}, {back, -gw});
            draw_field_line(c.p, c.proj, {back, -gw}, {back, gw});
            draw_field_line(c.p, c.proj, {back, gw}, {gx, gw});
        }
    }

  private:
    std::unique_ptr<xb_field_lines> lines_;
    double lines_key_ = -1;
};

} // namespace

std::unique_ptr<Layer> make_field_layer() { return std::make_unique<FieldLayer>(); }

} // namespace viewer
