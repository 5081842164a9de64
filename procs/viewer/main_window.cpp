/* The field window (main_window.hpp). */
#include "main_window.hpp"

#include <QActionGroup>
#include <QDockWidget>
#include <QMenuBar>
#include <QStatusBar>
#include <QVBoxLayout>
#include <cstdio>

#include "names.hpp"
#include "xb_proc.h"

namespace viewer {

MainWindow::MainWindow(const WindowOptions &o, Scene &scene, Steering &steering, LcmIo *io, const LogIndex *log)
    : opt_(o), scene_(scene), steering_(steering), io_(io), log_(log)
{
    setWindowTitle(log ? "xb viewer (log)" : "xb viewer");
    field_ = new FieldWidget(scene_, world_);
    field_->plays = o.plays;
    field_->referee_menu = steering_.referee;
    field_->slow_draw_ms = o.slow_draw_ms;
    field_->default_team = steering_.teams.size() == 1 ? *steering_.teams.begin() : -1;
    field_->on_intent = [this](const Intent &i) { send(i); };
    field_->on_drawn = [this](double s) {
        draws_++;
        if (io_)
            io_->drawn(s);
    };
    if (log_) {
        player_ = std::make_unique<LogPlayer>(*log_, world_);
        player_->speed = o.speed;
        player_->seek(log_->start_utime() + (int64_t)(std::max(0.0, o.seek) * 1e6));
        player_->playing = !o.paused;
    }
    if (o.bare) {
        setCentralWidget(field_);
    } else {
        QWidget *centre = field_;
        if (log_) {
            centre = new QWidget;
            auto *col = new QVBoxLayout(centre);
            col->setContentsMargins(0, 0, 0, 0);
            col->addWidget(field_, 1);
            timeline_ = new Timeline(*player_, *log_);
            timeline_->on_change = [this] { field_->update(); };
            col->addWidget(timeline_);
        }
        setCentralWidget(centre);
        build_menus();
        build_docks();
        statusBar()->showMessage(log_ ? "log" : "live");
    }
    connect(&timer_, &QTimer::timeout, this, [this] { tick(); });
    timer_.start(20);
    clock_.start();
    field_->setFocus();
}

void MainWindow::build_menus()
{
    QMenu *view = menuBar()->addMenu("&View");
    auto *modes = new QActionGroup(this);
    QAction *fv = view->addAction("&Field view", [this] { scene_.set_mode(ViewMode::FIELD); });
    QAction *pv = view->addAction("&Pixel view (camera)", [this] { scene_.set_mode(ViewMode::PIXEL); });
    for (QAction *a : {fv, pv}) {
        a->setCheckable(true);
        modes->addAction(a);
    }
    (scene_.mode() == ViewMode::FIELD ? fv : pv)->setChecked(true);
    view->addSeparator();
    auto *images = new QActionGroup(this);
    const char *names[] = {"Image &off", "&Camera image", "Colour &classes"};
    for (int m = 0; m < 3; m++) {
        QAction *a = view->addAction(names[m], [this, m] { scene_.set_image_mode(m); });
        a->setCheckable(true);
        a->setChecked(scene_.image_mode() == m);
        images->addAction(a);
    }
    view->addSeparator();
    view->addAction("F&it  (F)", [this] { scene_.fit(); });
    view->addAction("&Rotate 90°  (R)", [this] { scene_.view().rotate(M_PI / 2); });
    QMenu *layers = menuBar()->addMenu("&Layers");
    for (const auto &l : scene_.layers()) {
        Layer *lp = l.get();
        QAction *a = layers->addAction(QString("%1 — %2").arg(lp->name).arg(lp->what), [lp](bool on) { lp->on = on; });
        a->setCheckable(true);
        a->setChecked(lp->on);
    }
}

void MainWindow::build_docks()
{
    auto dock = [this](const char *title, QWidget *w, Qt::DockWidgetArea area) {
        auto *d = new QDockWidget(title, this);
        d->setWidget(w);
        addDockWidget(area, d);
    };
    procs_ = new InfoTableWidget;
    latency_ = new InfoTableWidget;
    radio_ = new InfoTableWidget;
    plot_ = new PlotWidget(world_);
    dock("Processes (PROC_STATUS)", procs_, Qt::BottomDockWidgetArea);
    dock("Latency per stage", latency_, Qt::BottomDockWidgetArea);
    dock("Radio links (STATUS)", radio_, Qt::RightDockWidgetArea);
    dock("Plots (selected robot)", plot_, Qt::RightDockWidgetArea);
}

void MainWindow::tick()
{
    double dt = clock_.nsecsElapsed() * 1e-9;
    clock_.restart();
    if (io_) {
        inbox_.clear();
        io_->take(&inbox_);
        for (const auto &m : inbox_)
            world_.apply(m.channel, m.data.data(), m.data.size(), m.rx);
        io_->report(world_.bad_input(), world_.seq_gaps(), world_.last_error());
        if (!inbox_.empty())
            field_->update();
    } else if (player_ && player_->playing) {
        player_->tick(dt);
        if (timeline_)
            timeline_->refresh();
        field_->update();
    }
    if (++ticks_ % 10 == 0)
        refresh_panels();
}

void MainWindow::refresh_panels()
{
    if (!procs_)
        return;
    procs_->show_table(process_table(world_));
    latency_->show_table(latency_table(world_));
    radio_->show_table(radio_table(world_));
    const Selection &s = field_->interaction().selection;
    plot_->robot = s.team >= 0 ? RobotKey{s.team, *s.ids.begin()} : RobotKey{-1, 0};
    plot_->update();
}

void MainWindow::send(const Intent &i)
{
    std::string why = io_ ? steering_.refuse(i) : "a log is shown: no LCM to send on";
    if (!why.empty()) {
        printf("viewer: refused: %s\n", why.c_str());
        fflush(stdout);
        if (!opt_.bare)
            statusBar()->showMessage(QString::fromStdString("refused: " + why), 5000);
        return;
    }
    xb::user_cmd_t m = steering_.build(i, xb_now_utime());
    std::vector<uint8_t> buf(m.getEncodedSize());
    m.encode(buf.data(), 0, (int)buf.size());
    std::string ch = steering_.channel(i);
    io_->publish(ch, std::move(buf));
    printf("viewer: sent %s kind %d ids %d target (%.3f, %.3f, %.3f) name '%s'\n", ch.c_str(), i.kind,
           (int)i.ids.size(), i.x, i.y, i.phi, i.name.c_str());
    fflush(stdout);
    if (!opt_.bare)
        statusBar()->showMessage(QString::fromStdString("sent on " + ch), 3000);
}

} // namespace viewer
