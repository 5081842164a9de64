/* The field window: the field in the middle, the info displays docked
 * around it, the timeline under it when a log is shown; live it listens
 * through LcmIo and sends the person's commands on USER_<team>.  --bare
 * leaves only the field (screenshots, tests). */
#ifndef VIEWER_MAIN_WINDOW_HPP
#define VIEWER_MAIN_WINDOW_HPP
#include <QElapsedTimer>
#include <QMainWindow>
#include <QTimer>
#include <memory>
#include <string>
#include <vector>

#include "field_widget.hpp"
#include "interaction.hpp"
#include "lcm_io.hpp"
#include "log_player.hpp"
#include "panels.hpp"
#include "scene.hpp"
#include "timeline.hpp"

namespace viewer {

struct WindowOptions {
    bool bare = false;
    std::vector<std::string> plays;
    double seek = -1;      /* log: start here (seconds from the log's start) */
    bool paused = false;   /* log: do not start playing */
    double speed = 1;
    int slow_draw_ms = 0;
};

class MainWindow : public QMainWindow {
  public:
    /* io: live (may be null); log: a log to show (may be null). */
    MainWindow(const WindowOptions &o, Scene &scene, Steering &steering, LcmIo *io, const LogIndex *log);
    World &world() { return world_; }
    int64_t draws() const { return draws_; }

  private:
    void build_menus();
    void build_docks();
    void tick();
    void refresh_panels();
    void send(const Intent &i);

    WindowOptions opt_;
    Scene &scene_;
    Steering &steering_;
    LcmIo *io_;
    const LogIndex *log_;
    World world_;
    std::unique_ptr<LogPlayer> player_;
    FieldWidget *field_;
    Timeline *timeline_ = nullptr;
    InfoTableWidget *procs_ = nullptr, *latency_ = nullptr, *radio_ = nullptr;
    PlotWidget *plot_ = nullptr;
    QTimer timer_;
    QElapsedTimer clock_;
    int ticks_ = 0;
    int64_t draws_ = 0;
    std::vector<LcmIo::Msg> inbox_;
};

} // namespace viewer
#endif
