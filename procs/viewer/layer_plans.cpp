/* What the agents intend: PATHS (recorded and planned), FORMATION_<team>
 * (virtual object, bonds, masks), ACTION_STATE_<team> targets. */
#include "layers.hpp"
#include "style.hpp"
#include "xb/path_t.hpp"

#include <QPainterPath>
#include <cmath>

namespace viewer {

namespace {

constexpr int64_t kPathStaleUs = 2000000;

class PathsLayer : public Layer {
  public:
    PathsLayer() : Layer("paths", "recorded and planned paths (PATHS)") {}
    void paint(PaintContext &c) override
    {
        c.p.setBrush(Qt::NoBrush);
        for (const auto &e : c.w.paths) {
            const xb::path_t &p = e.second.msg;
            if (!fresh(c.w, e.second.rx, kPathStaleUs) || p.x.size() < 2)
                continue;
            bool planned = p.kind == xb::path_t::KIND_PLANNED;
            QColor col = p.object == xb::path_t::OBJECT_BALL ? QColor(255, 140, 40) : team_fill(p.team);
            col.setAlpha(planned ? 230 : 140);
            c.p.setPen(QPen(col, planned ? 1.5 : 1.0, planned ? Qt::DashLine : Qt::SolidLine));
            QPainterPath path(qp(c.proj.map(p.x[0], p.y[0])));
            for (size_t i = 1; i < p.x.size(); i++)
                path.lineTo(qp(c.proj.map(p.x[i], p.y[i])));
            c.p.drawPath(path);
        }
    }
};

class FormationsLayer : public Layer {
  public:
    FormationsLayer() : Layer("formations", "formation masks, bonds, virtual object (FORMATION_<team>)") {}
    void paint(PaintContext &c) override
    {
        for (const auto &e : c.w.formations) {
            if (!fresh(c.w, e.second.rx))
                continue;
            const xb::formation_t &f = e.second.msg;
            QColor col = team_fill(f.team).lighter(140);
            QPointF v = qp(c.proj.map(f.x, f.y));
            for (const auto &b : f.bonds) {
                /* the bond from its reference (the virtual object or another member's mask) */
                QPointF ref = v;
                if (b.ref_id >= 0)
                    for (const auto &o : f.bonds)
                        if (o.id == b.ref_id)
                            ref = qp(c.proj.map(o.mask_x, o.mask_y));
                QPointF m = qp(c.proj.map(b.mask_x, b.mask_y, kRobotHeight));
                c.p.setPen(QPen(col, 1, b.free_mask ? Qt::DotLine : Qt::SolidLine));
                c.p.drawLine(ref, m);
                double rad = kRobotRadius * c.proj.px_per_m(b.mask_x, b.mask_y, kRobotHeight);
                c.p.setPen(QPen(col, 1.2, Qt::DashLine));
                c.p.setBrush(Qt::NoBrush);
                c.p.drawEllipse(m, rad, rad);
                double a = c.proj.screen_angle(b.mask_x, b.mask_y, kRobotHeight, b.mask_phi);
                c.p.drawLine(m, m + QPointF(std::cos(a), -std::sin(a)) * rad);
            }
            /* the virtual object: a diamond with its heading */
            double a = c.proj.screen_angle(f.x, f.y, 0, f.phi);
            QPolygonF d;
            for (int k = 0; k < 4; k++)
                d << v + QPointF(std::cos(a + k * M_PI / 2), -std::sin(a + k * M_PI / 2)) * 9;
            c.p.setPen(QPen(col, 1.5));
            c.p.setBrush(QColor(col.red(), col.green(), col.blue(), 80));
            c.p.drawPolygon(d);
            c.p.drawLine(v, v + QPointF(std::cos(a), -std::sin(a)) * 16);
            labels_.draw(c.p, v + QPointF(10, 14), QString::fromStdString(f.name), col);
        }
    }

  private:
    Labels labels_;
};

class TargetsLayer : public Layer {
  public:
    TargetsLayer() : Layer("targets", "each robot's target pose (ACTION_STATE_<team>)") {}
    void paint(PaintContext &c) override
    {
        for (int team = 0; team < kTeams; team++) {
            if (!c.w.has_action_state[team] || !fresh(c.w, c.w.action_state[team].rx))
                continue;
            for (const auto &r : c.w.action_state[team].msg.robots) {
                if (r.status == xb::robot_action_state_t::STATUS_IDLE)
                    continue;
                QPointF t = qp(c.proj.map(r.target_x, r.target_y, kRobotHeight));
                QColor col = team_fill(team).lighter(150);
                c.p.setPen(QPen(col, 1.5));
                c.p.drawLine(t + QPointF(-5, -5), t + QPointF(5, 5));
                c.p.drawLine(t + QPointF(-5, 5), t + QPointF(5, -5));
                double a = c.proj.screen_angle(r.target_x, r.target_y, kRobotHeight, r.target_phi);
                draw_arrow(c.p, t, t + QPointF(std::cos(a), -std::sin(a)) * 14, 5);
                /* the line from the robot to its target */
                if (c.w.has_objects)
                    for (const auto &o : c.w.objects.msg.robots)
                        if (o.team == team && o.id == r.id) {
                            c.p.setPen(QPen(col, 1, Qt::DotLine));
                            c.p.drawLine(qp(c.proj.map(o.x, o.y, kRobotHeight)), t);
                        }
            }
        }
    }
};

} // namespace

std::unique_ptr<Layer> make_paths_layer() { return std::make_unique<PathsLayer>(); }
std::unique_ptr<Layer> make_formations_layer() { return std::make_unique<FormationsLayer>(); }
std::unique_ptr<Layer> make_targets_layer() { return std::make_unique<TargetsLayer>(); }

} // namespace viewer
