/* The field window's drawing area (field_widget.hpp). */
#include "field_widget.hpp"

#include <QContextMenuEvent>
#include <QElapsedTimer>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QThread>
#include <QWheelEvent>
#include <cmath>

#include "names.hpp"
#include "style.hpp"

namespace viewer {

FieldWidget::FieldWidget(Scene &scene, World &world, QWidget *parent) : QWidget(parent), scene_(scene), world_(world)
{
    setMouseTracking(false);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMinimumSize(320, 240);
}

Vec2 FieldWidget::field_at(QPointF p) const
{
    /* In the pixel view a gesture means the robot tops the person sees. */
    double x = 0, y = 0;
    double z = scene_.mode() == ViewMode::PIXEL ? kRobotHeight : 0;
    scene_.projector().unmap(Vec2{p.x(), p.y()}, z, &x, &y);
    return Vec2{x, y};
}

void FieldWidget::paintEvent(QPaintEvent *)
{
    QElapsedTimer t;
    t.start();
    QPainter p(this);
    scene_.paint(p, world_, &ui_);
    p.end();
    if (slow_draw_ms > 0)
        QThread::msleep(slow_draw_ms);
    if (on_drawn)
        on_drawn(t.nsecsElapsed() * 1e-9);
}

void FieldWidget::resizeEvent(QResizeEvent *)
{
    scene_.resize(width(), height());
    scene_.fit();
}

static Interaction::Button button_of(Qt::MouseButton b)
{
    return b == Qt::MiddleButton ? Interaction::MIDDLE : b == Qt::RightButton ? Interaction::RIGHT : Interaction::LEFT;
}

void FieldWidget::mousePressEvent(QMouseEvent *e)
{
    QPointF p = e->position();
    ui_.press(Vec2{p.x(), p.y()}, field_at(p), button_of(e->button()), e->modifiers() & Qt::ShiftModifier,
              e->modifiers() & Qt::ControlModifier, scene_.grabbables(world_));
    update();
}

void FieldWidget::mouseMoveEvent(QMouseEvent *e)
{
    QPointF p = e->position();
    Vec2 pan = ui_.move(Vec2{p.x(), p.y()}, field_at(p));
    if (pan.x != 0 || pan.y != 0)
        scene_.view().pan(pan.x, pan.y);
    update();
}

void FieldWidget::mouseReleaseEvent(QMouseEvent *e)
{
    QPointF p = e->position();
    emit_intent(ui_.release(Vec2{p.x(), p.y()}, field_at(p), scene_.grabbables(world_)));
    update();
}

void FieldWidget::wheelEvent(QWheelEvent *e)
{
    wheel_rest_ += e->angleDelta().y();
    int notches = wheel_rest_ / 120;
    wheel_rest_ -= notches * 120;
    if (notches == 0)
        return;
    if (!ui_.wheel(notches)) {
        QPointF p = e->position();
        if (e->modifiers() & Qt::AltModifier)
            scene_.view().rotate(notches * Interaction::kWheelStep);
        else
            scene_.view().zoom_at(Vec2{p.x(), p.y()}, std::pow(1.2, notches));
    }
    update();
}

void FieldWidget::keyPressEvent(QKeyEvent *e)
{
    switch (e->key()) {
    case Qt::Key_R:
        scene_.view().rotate((e->modifiers() & Qt::ShiftModifier ? -1 : 1) * M_PI / 2);
        break;
    case Qt::Key_F:
        scene_.fit();
        break;
    case Qt::Key_V:
        scene_.set_mode(scene_.mode() == ViewMode::FIELD ? ViewMode::PIXEL : ViewMode::FIELD);
        break;
    case Qt::Key_I:
        scene_.set_image_mode((scene_.image_mode() + 1) % 3);
        break;
    case Qt::Key_Escape:
        ui_.cancel();
        ui_.selection.clear();
        break;
    default:
        QWidget::keyPressEvent(e);
        return;
    }
    update();
}

void FieldWidget::emit_intent(const std::optional<Intent> &i)
{
    if (i && on_intent)
        on_intent(*i);
}

void FieldWidget::contextMenuEvent(QContextMenuEvent *e)
{
    Vec2 at = field_at(e->pos());
    auto objects = scene_.grabbables(world_);
    QMenu menu(this);
    bool sel = ui_.selection.team >= 0;
    QString who = sel ? QString("%1 %2 robot(s)").arg(team_name(ui_.selection.team)).arg(ui_.selection.ids.size())
                      : QString("nothing selected");
    menu.addSection(who);
    menu.addAction("&Group", [this] { emit_intent(ui_.group()); })->setEnabled(sel);
    QMenu *form = menu.addMenu("&Formation");
    form->setEnabled(sel);
    for (const auto &s : formation_structures()) {
        QString label = "&" + QString::fromStdString(s);
        form->addAction(label, [this, s, objects] { emit_intent(ui_.formation(s, objects)); });
    }
    menu.addAction("&Move formation here", [this, at] { emit_intent(ui_.move_formation(at)); })->setEnabled(sel);
    QMenu *act = menu.addMenu("&Action");
    act->setEnabled(sel);
    for (const auto &a : viewer::actions())
        act->addAction(QString::fromStdString(a.second), [this, a, at] { emit_intent(ui_.action(a.first, at)); });
    int team = sel ? ui_.selection.team : default_team;
    QMenu *play = menu.addMenu("Regie &play");
    play->setEnabled(team >= 0 && !plays.empty());
    for (const auto &p : plays)
        play->addAction(QString::fromStdString(p), [this, team, p] { emit_intent(Interaction::regie(team, p)); });
    menu.addAction("&Release to the regie", [this] { emit_intent(ui_.release_robots()); })->setEnabled(sel);
    if (referee_menu) {
        QMenu *ref = menu.addMenu("Re&feree");
        for (const auto &c : referee_commands())
            ref->addAction(QString::fromStdString(c.second),
                           [this, c] { emit_intent(Interaction::referee(c.second)); });
    }
    menu.exec(e->globalPos());
    update();
}

} // namespace viewer
