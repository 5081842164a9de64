/* The field window's drawing area: paints the Scene, turns mouse and
 * keyboard input into view changes (wheel zoom, middle-drag pan, R rotate,
 * F fit, V pixel/field view, I image mode) and into Interaction gestures; the
 * context menu offers group, formation, action, regie play, release, referee
 * commands.  Every intent goes to on_intent (the main window decides
 * whether it may be sent). */
#ifndef VIEWER_FIELD_WIDGET_HPP
#define VIEWER_FIELD_WIDGET_HPP
#include <functional>
#include <string>
#include <vector>

#include <QWidget>

#include "interaction.hpp"
#include "scene.hpp"

namespace viewer {

class FieldWidget : public QWidget {
  public:
    FieldWidget(Scene &scene, World &world, QWidget *parent = nullptr);
    std::function<void(const Intent &)> on_intent;
    std::function<void(double seconds)> on_drawn;
    /* Regie plays offered in the menu (names of the play files). */
    std::vector<std::string> plays;
    /* The team the regie menu addresses when nothing is selected (-1: none). */
    int default_team = -1;
    bool referee_menu = false;
    /* Testing: milliseconds to sleep after each drawing (a viewer on a slow machine). */
    int slow_draw_ms = 0;
    Interaction &interaction() { return ui_; }

  protected:
    void paintEvent(QPaintEvent *) override;
    void resizeEvent(QResizeEvent *) override;
    void mousePressEvent(QMouseEvent *) override;
    void mouseMoveEvent(QMouseEvent *) override;
    void mouseReleaseEvent(QMouseEvent *) override;
    void wheelEvent(QWheelEvent *) override;
    void keyPressEvent(QKeyEvent *) override;
    void contextMenuEvent(QContextMenuEvent *) override;

  private:
    Vec2 field_at(QPointF p) const;
    void emit_intent(const std::optional<Intent> &i);
    Scene &scene_;
    World &world_;
    Interaction ui_;
    int wheel_rest_ = 0; /* eighths of a degree not yet turned into notches */
};

} // namespace viewer
#endif
