/* Robot layers: OBJECTS (predicted poses, velocity, ball), SIM_TRUTH (exact
 * poses), DETECTIONS (measured poses). */
#include "layers.hpp"
#include "style.hpp"

#include <cmath>

namespace viewer {

namespace {

constexpr double kVelocityHorizon = 0.5; /* s: a velocity arrow shows where the object is in half a second */

class RobotsLayer : public Layer {
  public:
    RobotsLayer() : Layer("robots", "tracked robots and ball (OBJECTS)") {}
    void paint(PaintContext &c) override
    {
        if (!c.w.has_objects || !fresh(c.w, c.w.objects.rx))
            return;
        const auto &o = c.w.objects.msg;
        QFont font = c.p.font();
        font.setPixelSize(11);
        font.setBold(true);
        c.p.setFont(font);
        for (const auto &r : o.robots) {
            QPointF s = qp(c.proj.map(r.x, r.y, kRobotHeight));
            double rad = kRobotRadius * c.proj.px_per_m(r.x, r.y, kRobotHeight);
            double a = c.proj.screen_angle(r.x, r.y, kRobotHeight, r.phi);
            bool lost = r.track_state == xb::robot_state_t::TRACK_COASTING ||
                        r.track_state == xb::robot_state_t::TRACK_INVISIBLE;
            QColor fill = team_fill(r.team);
            if (lost)
                fill.setAlpha(110);
            bool sel = c.selection && c.selection->has(r.team, r.id);
            draw_robot(c.p, s, rad, a, fill, QPen(sel ? Qt::white : Qt::black, sel ? 2.5 : 1.0));
            if (sel) {
                c.p.setPen(QPen(Qt::white, 1.5, Qt::DashLine));
                c.p.setBrush(Qt::NoBrush);
                c.p.drawEllipse(s, rad + 4, rad + 4);
            }
            /* velocity */
            double vx = r.x + r.vx * kVelocityHorizon, vy = r.y + r.vy * kVelocityHorizon;
            c.p.setPen(QPen(QColor(255, 255, 255, 200), 1.5));
            draw_arrow(c.p, s, qp(c.proj.map(vx, vy, kRobotHeight)), 6);
            labels_.draw(c.p, s + QPointF(rad * 0.8, -rad * 0.8), QString::number(r.id), team_fill(r.team).lighter(130));
        }
        const auto &b = o.ball;
        if (b.valid) {
            QPointF s = qp(c.proj.map(b.x, b.y, b.z));
            double rad = std::max(3.0, c.cfg.field.ball_radius * c.proj.px_per_m(b.x, b.y, b.z));
            QColor orange(255, 120, 0);
            if (!b.visible)
                orange.setAlpha(110);
            c.p.setPen(QPen(Qt::black, 1));
            c.p.setBrush(orange);
            c.p.drawEllipse(s, rad, rad);
            c.p.setPen(QPen(orange, 1.5));
            draw_arrow(c.p, s, qp(c.proj.map(b.x + b.vx * kVelocityHorizon, b.y + b.vy * kVelocityHorizon, b.z)), 6);
            if (b.kick_utime > 0 && o.frame_utime - b.kick_utime < 500000 && o.frame_utime >= b.kick_utime) {
                /* a kick: a ring that shrinks over half a second, with its speed */
                double k = 1 - (o.frame_utime - b.kick_utime) / 500000.0;
                c.p.setPen(QPen(QColor(255, 60, 0), 2));
                c.p.setBrush(Qt::NoBrush);
                c.p.drawEllipse(s, rad + 12 * k, rad + 12 * k);
                labels_.draw(c.p, s + QPointF(rad + 4, rad + 12), QString("kick %1 m/s").arg(b.kick_speed, 0, 'f', 1),
                           QColor(255, 160, 80));
            }
            if (b.held) {
                c.p.setPen(QPen(Qt::white, 1));
                c.p.drawEllipse(s, rad + 2, rad + 2);
            }
        }
    }

  private:
    Labels labels_;
};

class TruthLayer : public Layer {
  public:
    TruthLayer() : Layer("truth", "simulator truth (SIM_TRUTH)") {}
    void paint(PaintContext &c) override
    {
        if (!c.w.has_truth || !fresh(c.w, c.w.truth.rx))
            return;
        const auto &t = c.w.truth.msg;
        c.p.setBrush(Qt::NoBrush);
        for (const auto &r : t.robots) {
            QPointF s = qp(c.proj.map(r.x, r.y, kRobotHeight));
            double rad = kRobotRadius * c.proj.px_per_m(r.x, r.y, kRobotHeight);
            double a = c.proj.screen_angle(r.x, r.y, kRobotHeight, r.phi);
            c.p.setPen(QPen(QColor(255, 255, 255, 170), 1, Qt::DotLine));
            c.p.drawEllipse(s, rad + 1.5, rad + 1.5);
            c.p.drawLine(s, s + QPointF(std::cos(a), -std::sin(a)) * (rad + 1.5));
        }
        QPointF b = qp(c.proj.map(t.ball_x, t.ball_y, t.ball_z));
        c.p.setPen(QPen(QColor(255, 255, 255, 170), 1, Qt::DotLine));
        c.p.drawEllipse(b, 5, 5);
    }
};

class DetectionsLayer : public Layer {
  public:
    DetectionsLayer() : Layer("detections", "measured poses (DETECTIONS)") {}
    void paint(PaintContext &c) override
    {
        for (const auto &cam : c.w.detections) {
            if (!fresh(c.w, cam.second.rx))
                continue;
            for (const auto &r : cam.second.msg.robots) {
                QPointF s = qp(c.proj.map(r.x, r.y, kRobotHeight));
                double a = c.proj.screen_angle(r.x, r.y, kRobotHeight, r.phi);
                c.p.setPen(QPen(team_dark(r.team).lighter(200), 1.5));
                c.p.drawLine(s + QPointF(-4, -4), s + QPointF(4, 4));
                c.p.drawLine(s + QPointF(-4, 4), s + QPointF(4, -4));
                c.p.drawLine(s, s + QPointF(std::cos(a), -std::sin(a)) * 10);
            }
            c.p.setPen(QPen(QColor(255, 180, 60), 1.5));
            for (const auto &b : cam.second.msg.balls) {
                QPointF s = qp(c.proj.map(b.x, b.y, b.z));
                c.p.drawLine(s + QPointF(-3, 0), s + QPointF(3, 0));
                c.p.drawLine(s + QPointF(0, -3), s + QPointF(0, 3));
            }
        }
    }
};

} // namespace

std::unique_ptr<Layer> make_robots_layer() { return std::make_unique<RobotsLayer>(); }
std::unique_ptr<Layer> make_truth_layer() { return std::make_unique<TruthLayer>(); }
std::unique_ptr<Layer> make_detections_layer() { return std::make_unique<DetectionsLayer>(); }

} // namespace viewer
