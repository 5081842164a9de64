/* Shared drawing helpers (style.hpp). */
#include "style.hpp"

#include <QPainterPath>
#include <cmath>

namespace viewer {

QColor team_fill(int team) { return team == 0 ? QColor(240, 200, 0) : QColor(40, 90, 230); }
QColor team_dark(int team) { return team == 0 ? QColor(150, 120, 0) : QColor(20, 45, 130); }

void draw_robot(QPainter &p, QPointF c, double r, double a, const QColor &fill, const QPen &outline)
{
    /* The disc minus a flat front (SSL robots have one; it shows the heading at a glance). */
    const double cut = 0.75; /* cos of half the front opening */
    QPainterPath path;
    double open = std::acos(cut) * 180 / M_PI, deg = a * 180 / M_PI;
    QRectF box(c.x() - r, c.y() - r, 2 * r, 2 * r);
    path.arcMoveTo(box, deg + open);
    path.arcTo(box, deg + open, 360 - 2 * open);
    path.closeSubpath();
    p.setPen(outline);
    p.setBrush(fill);
    p.drawPath(path);
    QPointF front(c.x() + r * std::cos(a), c.y() - r * std::sin(a));
    p.setPen(QPen(Qt::black, std::max(1.0, r / 8)));
    p.drawLine(c, c + (front - c) * cut);
}

void draw_arrow(QPainter &p, QPointF a, QPointF b, double head)
{
    QPointF d = b - a;
    double len = std::hypot(d.x(), d.y());
    if (len < 1)
        return;
    p.drawLine(a, b);
    QPointF u = d / len, n(-u.y(), u.x());
    QPointF l = b - u * head + n * head * 0.5, r = b - u * head - n * head * 0.5;
    p.drawLine(b, l);
    p.drawLine(b, r);
}

void draw_label(QPainter &p, QPointF at, const QString &text, const QColor &colour)
{
    p.setPen(QColor(0, 0, 0, 200));
    for (int dx = -1; dx <= 1; dx += 2)
        for (int dy = -1; dy <= 1; dy += 2)
            p.drawText(at + QPointF(dx, dy), text);
    p.setPen(colour);
    p.drawText(at, text);
}

void draw_field_line(QPainter &p, const Projector &proj, Vec2 a, Vec2 b, double z)
{
    /* Straight in the field view; the pixel view may bend it (lens distortion): sample it. */
    const int n = proj.affine() ? 1 : 16;
    QPointF prev = qp(proj.map(a.x, a.y, z));
    for (int k = 1; k <= n; k++) {
        QPointF q = qp(proj.map(a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n, z));
        p.drawLine(prev, q);
        prev = q;
    }
}

} // namespace viewer
