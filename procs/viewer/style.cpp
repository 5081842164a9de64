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

void Labels::draw(QPainter &p, QPointF at, const QString &text, const QColor &colour)
{
    if (cache_.size() > 2000) /* names come and go (phases, reasons): keep the cache bounded */
        cache_.clear();
    auto it = cache_.find(text);
    if (it == cache_.end()) {
        it = cache_.insert(text, QStaticText(text));
        it->setPerformanceHint(QStaticText::AggressiveCaching);
    }
    QPointF top = at - QPointF(0, p.fontMetrics().ascent());
    p.setPen(QColor(0, 0, 0, 220));
    p.drawStaticText(top + QPointF(1, 1), *it);
    p.setPen(colour);
    p.drawStaticText(top, *it);
}

} // namespace viewer
