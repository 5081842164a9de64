/* Colours and shapes shared by the layers.  Team colours are the jersey's
 * (DESIGN.md §3); the robot disc is filled with exactly TEAM_FILL so tests can
 * find it in a screenshot. */
#ifndef VIEWER_STYLE_HPP
#define VIEWER_STYLE_HPP
#include <QColor>
#include <QHash>
#include <QPainter>
#include <QPointF>
#include <QStaticText>

#include "projector.hpp"

namespace viewer {

constexpr double kRobotRadius = 0.09; /* m, the Ø180 mm top */
constexpr double kRobotHeight = 0.15; /* m above the floor */
const QColor kBackground(15, 25, 15);  /* beyond the walls */

QColor team_fill(int team);
QColor team_dark(int team);
inline QPointF qp(Vec2 v) { return QPointF(v.x, v.y); }

/* A robot seen from above: disc, flat front, heading line; angle is the screen angle. */
void draw_robot(QPainter &p, QPointF c, double radius_px, double screen_angle, const QColor &fill, const QPen &outline);
/* An arrow from a to b (screen). */
void draw_arrow(QPainter &p, QPointF a, QPointF b, double head_px);
/* Text with a dark shadow, readable on carpet and image alike; at = left end of the
 * baseline.  Laid out once per string (QStaticText): labels repeat every frame. */
class Labels {
  public:
    void draw(QPainter &p, QPointF at, const QString &text, const QColor &colour);

  private:
    QHash<QString, QStaticText> cache_;
};

} // namespace viewer
#endif
