/* Mouse gestures of the field window turned into user commands (§4.4):
 *   left drag from a robot        target pose (wheel during the drag turns it, 15 deg a notch)
 *   left drag from a formation's virtual object   move the formation there
 *   ctrl + left drag              draw a path for the robot under the cursor or the selection
 *   left drag on empty field      rubber band: selects the robots inside (one team)
 *   left click                    select a robot (shift: add/remove), on empty field: clear
 *   menu (right click)            group, formation block/line/rout, action, regie play, release
 * Contract: pure logic in field and screen coordinates, no Qt, no LCM.  A
 * gesture yields an Intent; the Steering decides whether the viewer may send
 * it (one option says which teams), and builds the xb::user_cmd_t for
 * USER_<team> (or USER_REFEREE).  A refused intent yields no message and a
 * reason for the status line. */
#ifndef VIEWER_INTERACTION_HPP
#define VIEWER_INTERACTION_HPP
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "transform.hpp"
#include "xb/user_cmd_t.hpp"

namespace viewer {

/* Something the mouse can grab, as the widget sees it now. */
struct Grabbable {
    enum Kind { ROBOT, FORMATION } kind = ROBOT;
    int team = 0, id = 0;        /* robot id, or the formation's virtual id */
    Vec2 field;                  /* metres */
    double phi = 0;              /* radians */
    Vec2 screen;                 /* pixels */
    double radius_px = 8;        /* grab radius on the screen */
    std::vector<int> members;    /* FORMATION: member robot ids */
    std::string name;            /* FORMATION: its name */
};

struct Intent {
    int kind = 0;                /* xb::user_cmd_t::KIND_* */
    int team = -1;               /* -1: USER_REFEREE */
    std::vector<int> ids;
    double x = 0, y = 0, phi = 0;
    std::vector<Vec2> path;
    std::string name;
    int action = 0;
};

struct Selection {
    int team = -1;               /* -1 = nothing selected */
    std::set<int> ids;
    bool has(int t, int id) const { return t == team && ids.count(id); }
    void clear() { team = -1, ids.clear(); }
};

class Interaction {
  public:
    enum Button { LEFT, MIDDLE, RIGHT };
    enum Mode { IDLE, PRESSED, DRAG_TARGET, DRAW_PATH, BAND, PAN };
    static constexpr double kDragStartPx = 4;
    static constexpr double kPathStepM = 0.02;
    static constexpr size_t kMaxPathPoints = 500;
    static constexpr double kWheelStep = 15 * M_PI / 180;

    void press(Vec2 screen, Vec2 field, Button b, bool shift, bool ctrl, const std::vector<Grabbable> &objects);
    /* Returns the screen motion to pan by while a middle drag runs, else (0, 0). */
    Vec2 move(Vec2 screen, Vec2 field);
    std::optional<Intent> release(Vec2 screen, Vec2 field, const std::vector<Grabbable> &objects);
    /* Wheel during a target drag turns the target; returns false when no drag runs (the view zooms). */
    bool wheel(int notches);
    void cancel() { mode_ = IDLE; }

    /* Menu intents for the current selection; nullopt when nothing is selected. */
    std::optional<Intent> group() const;
    /* The formation forms around the selected robots' centroid (objects: where they are now). */
    std::optional<Intent> formation(const std::string &structure, const std::vector<Grabbable> &objects) const;
    std::optional<Intent> action(int code, Vec2 at) const;
    std::optional<Intent> release_robots() const;
    std::optional<Intent> move_formation(Vec2 at) const;
    static Intent regie(int team, const std::string &play);
    static Intent referee(const std::string &command);

    Mode mode() const { return mode_; }
    Selection selection;
    /* Drawing state: the band (screen), the dragged target pose, the path so far. */
    Vec2 band_from() const { return press_screen_; }
    Vec2 band_to() const { return cur_screen_; }
    const Grabbable &grabbed() const { return grabbed_; }
    Vec2 target() const { return cur_field_; }
    double target_phi() const { return target_phi_; }
    const std::vector<Vec2> &path() const { return path_; }

  private:
    void band_select(const std::vector<Grabbable> &objects, bool add);
    void click_select(const Grabbable *hit, bool add);

    Mode mode_ = IDLE;
    Button button_ = LEFT;
    bool shift_ = false, ctrl_ = false, on_object_ = false;
    Grabbable grabbed_;
    Vec2 press_screen_, cur_screen_, cur_field_, last_pan_;
    double target_phi_ = 0;
    std::vector<Vec2> path_;
};

/* Which teams a viewer may steer (--steer), and the USER_* messages it sends. */
class Steering {
  public:
    std::set<int> teams;          /* 0 YELLOW, 1 BLUE */
    bool referee = false;         /* may send USER_REFEREE */
    /* "" if allowed, else why not. */
    std::string refuse(const Intent &i) const;
    /* The channel and the message for an allowed intent (seq counts per channel). */
    std::string channel(const Intent &i) const;
    xb::user_cmd_t build(const Intent &i, int64_t utime);
    /* Parses "YELLOW", "BLUE", "YELLOW,BLUE", "both", "none"; false on anything else. */
    bool parse(const std::string &spec);

  private:
    int64_t seq_[3] = {0, 0, 0};
};

} // namespace viewer
#endif
