/* The info displays beside the field (§4.4, Abb. 4.3): tables of processes,
 * stage latencies and radio links, and time plots of one robot (speed,
 * wheel speeds, error to its target) over the last kPlotSeconds. */
#ifndef VIEWER_PANELS_HPP
#define VIEWER_PANELS_HPP
#include <QTableWidget>
#include <QWidget>

#include "info.hpp"
#include "world.hpp"

namespace viewer {

class InfoTableWidget : public QTableWidget {
  public:
    explicit InfoTableWidget(QWidget *parent = nullptr);
    void show_table(const InfoTable &t);
};

class PlotWidget : public QWidget {
  public:
    PlotWidget(const World &w, QWidget *parent = nullptr);
    /* The robot plotted (-1 team: none). */
    RobotKey robot{-1, 0};

  protected:
    void paintEvent(QPaintEvent *) override;

  private:
    void plot(QPainter &p, QRectF box, const char *title, const char *unit, const std::vector<const Series *> &s);
    const World &w_;
};

} // namespace viewer
#endif
