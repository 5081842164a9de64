/* Colours and shapes shared by the layers.  Team colours are the jersey's
 * (DESIGN.md §3); the robot disc is filled with exactly TEAM_FILL so tests can
 * find it in a screenshot. */
#ifndef VIEWER_STYLE_HPP
#define VIEWER_STYLE_HPP
#include <QColor>
#include <QPainter>
#include <QPointF>

#include "projector.hpp"

namespace viewer {

constexpr double kRobotRadius = 0.09; /* m, the Ø180 mm top */
constexpr double kRobotHeight = 0.15; /* m above the floor */

QColor team_fill(int team);
QColor team_dark(int team);
inline QPointF qp(Vec2 v) { return QPointF(v.x, v.y); }

/* A robot seen from above: disc, flat front, heading line; angle is the screen angle. */
void draw_robot(QPainter &p, QPointF c, double radius_px, double screen_angle, const QColor &fill, const QPen &outline);
/* An arrow from a to b (screen). */
void draw_arrow(QPainter &p, QPointF a, QPointF b, double head_px);
/* Text with a dark halo, readable on carpet and image alike. */
void draw_label(QPainter &p, QPointF at, const QString &text, const QColor &colour);
/* A field polyline through the projector (straight lines in the field view, curves under distortion). */
void draw_field_line(QPainter &p, const Projector &proj, Vec2 a, Vec2 b, double z = 0);

} // namespace viewer
#endif
