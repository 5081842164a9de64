/* Words on the field: per-robot action, phase and role (labels); the match
 * state, score and plays at the top (referee). */
#include "layers.hpp"
#include "names.hpp"
#include "style.hpp"

#include <QFontMetrics>
#include <cmath>

namespace viewer {

namespace {

class LabelsLayer : public Layer {
  public:
    LabelsLayer() : Layer("labels", "action, phase and role per robot (ACTION_STATE, REGIE_STATE)") {}
    void paint(PaintContext &c) override
    {
        if (!c.w.has_objects || !fresh(c.w, c.w.objects.rx))
            return;
        QFont font = c.p.font();
        font.setPixelSize(10);
        font.setBold(false);
        c.p.setFont(font);
        for (const auto &r : c.w.objects.msg.robots) {
            QString text;
            int t = r.team;
            if (t >= 0 && t < kTeams && c.w.has_action_state[t] && fresh(c.w, c.w.action_state[t].rx))
                for (const auto &a : c.w.action_state[t].msg.robots)
                    if (a.id == r.id)
                        text = QString::fromStdString(action_name(a.action) +
                                                      (a.phase_name.empty() ? "" : " " + a.phase_name));
            if (t >= 0 && t < kTeams && c.w.has_regie_state[t] && fresh(c.w, c.w.regie_state[t].rx, 3 * kStaleUs))
                for (const auto &role : c.w.regie_state[t].msg.roles)
                    if (role.id == r.id)
                        text = QString::fromStdString(role.role) + (text.isEmpty() ? "" : " · ") + text;
            if (text.isEmpty())
                continue;
            QPointF s = qp(c.proj.map(r.x, r.y, kRobotHeight));
            double rad = kRobotRadius * c.proj.px_per_m(r.x, r.y, kRobotHeight);
            labels_.draw(c.p, s + QPointF(-rad, rad + 11), text, QColor(230, 230, 230));
        }
    }

  private:
    Labels labels_;
};

QString clock(int64_t us)
{
    int64_t s = std::llabs(us) / 1000000;
    return QString("%1%2:%3").arg(us < 0 ? "-" : "").arg(s / 60).arg(s % 60, 2, 10, QChar('0'));
}

class RefereeLayer : public Layer {
  public:
    RefereeLayer() : Layer("referee", "score, stage, command, plays (REFEREE, REGIE_STATE)") {}
    void paint(PaintContext &c) override
    {
        QFont font = c.p.font();
        font.setPixelSize(13);
        font.setBold(true);
        c.p.setFont(font);
        QFontMetrics fm(font);
        double y = fm.ascent() + 6;
        if (c.w.has_referee) {
            const auto &r = c.w.referee.msg;
            QString line = QString("YELLOW %1 : %2 BLUE   %3 %4   %5")
                               .arg(r.yellow.score)
                               .arg(r.blue.score)
                               .arg(QString::fromStdString(referee_stage_name(r.stage)))
                               .arg(clock(r.stage_time_left))
                               .arg(QString::fromStdString(referee_command_name(r.command)));
            if (r.next_command >= 0)
                line += QString::fromStdString(" → " + referee_command_name(r.next_command));
            labels_.draw(c.p, QPointF(8, y), line, Qt::white);
            y += fm.height();
            if (!r.reason.empty()) {
                labels_.draw(c.p, QPointF(8, y), QString::fromStdString(r.reason), QColor(255, 220, 160));
                y += fm.height();
            }
            if (r.designated_valid) {
                QPointF d = qp(c.proj.map(r.designated_x, r.designated_y));
                c.p.setPen(QPen(QColor(255, 80, 80), 2));
                c.p.setBrush(Qt::NoBrush);
                c.p.drawEllipse(d, 10, 10);
                c.p.drawLine(d + QPointF(-14, 0), d + QPointF(14, 0));
                c.p.drawLine(d + QPointF(0, -14), d + QPointF(0, 14));
            }
        }
        font.setBold(false);
        font.setPixelSize(12);
        c.p.setFont(font);
        for (int t = 0; t < kTeams; t++)
            if (c.w.has_regie_state[t] && fresh(c.w, c.w.regie_state[t].rx, 3 * kStaleUs)) {
                const auto &g = c.w.regie_state[t].msg;
                QString line = QString("%1 play %2%3 (%4)")
                                   .arg(team_name(t))
                                   .arg(QString::fromStdString(g.play))
                                   .arg(g.pinned ? " [pinned]" : "")
                                   .arg(QString::fromStdString(g.why));
                labels_.draw(c.p, QPointF(8, y), line, team_fill(t).lighter(130));
                y += QFontMetrics(font).height();
            }
    }

  private:
    Labels labels_;
};

} // namespace

std::unique_ptr<Layer> make_labels_layer() { return std::make_unique<LabelsLayer>(); }
std::unique_ptr<Layer> make_referee_layer() { return std::make_unique<RefereeLayer>(); }

} // namespace viewer
