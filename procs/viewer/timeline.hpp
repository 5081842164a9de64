/* The log timeline under the field: play/pause, step back and forward one
 * frame, speed, a slider over the whole log (seek), the time, and a list of
 * the log's marks (goals, referee commands, bad input, corruption) to jump to. */
#ifndef VIEWER_TIMELINE_HPP
#define VIEWER_TIMELINE_HPP
#include <functional>

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QWidget>

#include "log_player.hpp"

namespace viewer {

class Timeline : public QWidget {
  public:
    Timeline(LogPlayer &player, const LogIndex &log, QWidget *parent = nullptr);
    /* Shows the player's time and state; call after the player moved. */
    void refresh();
    std::function<void()> on_change; /* the player moved: redraw */

  private:
    LogPlayer &player_;
    const LogIndex &log_;
    QPushButton *play_;
    QSlider *slider_;
    QLabel *time_;
    QComboBox *speed_, *marks_;
    bool updating_ = false;
};

} // namespace viewer
#endif
