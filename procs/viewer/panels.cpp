/* Info tables and time plots (panels.hpp). */
#include "panels.hpp"

#include <QHeaderView>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "style.hpp"

namespace viewer {

InfoTableWidget::InfoTableWidget(QWidget *parent) : QTableWidget(parent)
{
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionMode(QAbstractItemView::NoSelection);
    verticalHeader()->setVisible(false);
    horizontalHeader()->setStretchLastSection(true);
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    setFont(f);
}

void InfoTableWidget::show_table(const InfoTable &t)
{
    if (columnCount() != (int)t.header.size()) {
        setColumnCount((int)t.header.size());
        QStringList h;
        for (const auto &s : t.header)
            h << QString::fromStdString(s);
        setHorizontalHeaderLabels(h);
    }
    setRowCount((int)t.rows.size());
    for (int r = 0; r < (int)t.rows.size(); r++)
        for (int c = 0; c < (int)t.rows[r].cells.size() && c < columnCount(); c++) {
            QTableWidgetItem *it = item(r, c);
            if (!it)
                setItem(r, c, it = new QTableWidgetItem);
            it->setText(QString::fromStdString(t.rows[r].cells[c]));
            it->setForeground(t.rows[r].alarm ? QColor(220, 40, 40) : palette().color(QPalette::Text));
        }
}

PlotWidget::PlotWidget(const World &w, QWidget *parent) : QWidget(parent), w_(w) { setMinimumSize(260, 240); }

void PlotWidget::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(20, 20, 24));
    p.setRenderHint(QPainter::Antialiasing, true);
    auto it = w_.history.find(robot);
    if (robot.team < 0 || it == w_.history.end()) {
        p.setPen(Qt::gray);
        p.drawText(rect(), Qt::AlignCenter, "select a robot to plot it");
        return;
    }
    const RobotHistory &h = it->second;
    double third = height() / 3.0;
    QString who = QString("%1 %2: ").arg(team_name(robot.team)).arg(robot.id);
    plot(p, QRectF(0, 0, width(), third), (who + "speed").toUtf8().constData(), "m/s", {&h.speed});
    plot(p, QRectF(0, third, width(), third), "wheel speeds", "rad/s", {&h.wheel[0], &h.wheel[1], &h.wheel[2]});
    plot(p, QRectF(0, 2 * third, width(), third), "error to target", "m", {&h.error});
}

void PlotWidget::plot(QPainter &p, QRectF box, const char *title, const char *unit, const std::vector<const Series *> &s)
{
    static const QColor colours[] = {QColor(250, 210, 60), QColor(90, 200, 255), QColor(255, 110, 110)};
    QRectF area = box.adjusted(44, 16, -6, -14);
    p.setPen(QColor(70, 70, 80));
    p.drawRect(area);
    int64_t t1 = 0;
    double lo = 0, hi = 0;
    for (const Series *x : s)
        for (const auto &pt : x->points) {
            t1 = std::max(t1, pt.first);
            lo = std::min(lo, pt.second);
            hi = std::max(hi, pt.second);
        }
    if (hi - lo < 1e-6)
        hi = lo + 1;
    int64_t t0 = t1 - (int64_t)(kPlotSeconds * 1e6);
    p.setPen(Qt::lightGray);
    p.drawText(box.topLeft() + QPointF(4, 12), QString("%1 [%2]").arg(title).arg(unit));
    p.drawText(QPointF(box.left() + 2, area.top() + 10), QString::number(hi, 'g', 3));
    p.drawText(QPointF(box.left() + 2, area.bottom()), QString::number(lo, 'g', 3));
    p.drawText(QPointF(area.left(), box.bottom() - 2), QString("-%1 s").arg(kPlotSeconds));
    for (size_t k = 0; k < s.size(); k++) {
        QPainterPath path;
        bool first = true;
        for (const auto &pt : s[k]->points) {
            QPointF q(area.left() + area.width() * (pt.first - t0) / (kPlotSeconds * 1e6),
                      area.bottom() - area.height() * (pt.second - lo) / (hi - lo));
            if (first)
                path.moveTo(q);
            else
                path.lineTo(q);
            first = false;
        }
        p.setPen(QPen(colours[k % 3], 1.2));
        p.drawPath(path);
    }
}

} // namespace viewer
