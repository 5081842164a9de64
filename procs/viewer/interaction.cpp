/* Mouse gestures -> user commands (interaction.hpp). */
#include "interaction.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "world.hpp"

namespace viewer {

namespace {

using U = xb::user_cmd_t;

const Grabbable *hit_test(const std::vector<Grabbable> &objects, Vec2 s)
{
    const Grabbable *best = nullptr;
    double best_d = 1e300;
    for (const auto &o : objects) {
        double d = std::hypot(o.screen.x - s.x, o.screen.y - s.y);
        /* A robot wins over a formation object at the same place. */
        double rank = d + (o.kind == Grabbable::FORMATION ? 1e-3 : 0);
        if (d <= std::max(o.radius_px, 4.0) && rank < best_d) {
            best = &o;
            best_d = rank;
        }
    }
    return best;
}

double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

} // namespace

void Interaction::press(Vec2 screen, Vec2 field, Button b, bool shift, bool ctrl, const std::vector<Grabbable> &objects)
{
    button_ = b;
    shift_ = shift;
    ctrl_ = ctrl;
    press_screen_ = cur_screen_ = last_pan_ = screen;
    cur_field_ = field;
    const Grabbable *hit = hit_test(objects, screen);
    on_object_ = hit != nullptr;
    grabbed_ = hit ? *hit : Grabbable{};
    path_.clear();
    if (b == MIDDLE) {
        mode_ = PAN;
    } else if (b == RIGHT) {
        /* The menu acts on the selection: a right click on an unselected robot selects it. */
        if (hit && hit->kind == Grabbable::ROBOT && !selection.has(hit->team, hit->id))
            click_select(hit, false);
        mode_ = IDLE;
    } else if (ctrl) {
        if (hit && hit->kind != Grabbable::ROBOT)
            on_object_ = false;
        mode_ = DRAW_PATH;
        path_.push_back(on_object_ ? grabbed_.field : field);
    } else {
        mode_ = PRESSED;
    }
}

Vec2 Interaction::move(Vec2 screen, Vec2 field)
{
    cur_screen_ = screen;
    cur_field_ = field;
    switch (mode_) {
    case PRESSED:
        if (dist(screen, press_screen_) > kDragStartPx) {
            mode_ = on_object_ ? DRAG_TARGET : BAND;
            target_phi_ = grabbed_.phi;
        }
        break;
    case DRAW_PATH:
        if (path_.size() < kMaxPathPoints && dist(field, path_.back()) >= kPathStepM)
            path_.push_back(field);
        break;
    case PAN: {
        Vec2 d{screen.x - last_pan_.x, screen.y - last_pan_.y};
        last_pan_ = screen;
        return d;
    }
    default:
        break;
    }
    return Vec2{};
}

bool Interaction::wheel(int notches)
{
    if (mode_ != DRAG_TARGET)
        return false;
    target_phi_ = std::remainder(target_phi_ + notches * kWheelStep, 2 * M_PI);
    return true;
}

void Interaction::click_select(const Grabbable *hit, bool add)
{
    if (!hit) {
        if (!add)
            selection.clear();
        return;
    }
    std::vector<int> ids = hit->kind == Grabbable::ROBOT ? std::vector<int>{hit->id} : hit->members;
    if (!add || selection.team != hit->team) {
        selection.clear();
        selection.team = hit->team;
    }
    for (int id : ids) {
        if (add && hit->kind == Grabbable::ROBOT && selection.ids.count(id))
            selection.ids.erase(id);
        else
            selection.ids.insert(id);
    }
    if (selection.ids.empty())
        selection.clear();
}

void Interaction::band_select(const std::vector<Grabbable> &objects, bool add)
{
    double u0 = std::min(press_screen_.x, cur_screen_.x), u1 = std::max(press_screen_.x, cur_screen_.x);
    double v0 = std::min(press_screen_.y, cur_screen_.y), v1 = std::max(press_screen_.y, cur_screen_.y);
    std::map<int, std::vector<int>> inside;
    for (const auto &o : objects)
        if (o.kind == Grabbable::ROBOT && o.screen.x >= u0 && o.screen.x <= u1 && o.screen.y >= v0 && o.screen.y <= v1)
            inside[o.team].push_back(o.id);
    if (inside.empty()) {
        if (!add)
            selection.clear();
        return;
    }
    /* One team per selection (a user command addresses one team): the one with most robots inside. */
    auto best = std::max_element(inside.begin(), inside.end(),
                                 [](const auto &a, const auto &b) { return a.second.size() < b.second.size(); });
    if (!add || selection.team != best->first) {
        selection.clear();
        selection.team = best->first;
    }
    selection.ids.insert(best->second.begin(), best->second.end());
}

std::optional<Intent> Interaction::release(Vec2 screen, Vec2 field, const std::vector<Grabbable> &objects)
{
    move(screen, field);
    Mode m = mode_;
    mode_ = IDLE;
    Intent in;
    switch (m) {
    case PRESSED:
        click_select(on_object_ ? &grabbed_ : nullptr, shift_);
        return std::nullopt;
    case BAND:
        band_select(objects, shift_);
        return std::nullopt;
    case DRAG_TARGET:
        in.team = grabbed_.team;
        in.x = field.x;
        in.y = field.y;
        in.phi = target_phi_;
        if (grabbed_.kind == Grabbable::ROBOT) {
            in.kind = U::KIND_TARGET;
            in.ids = {grabbed_.id};
        } else {
            in.kind = U::KIND_FORMATION_MOVE;
            in.ids = grabbed_.members;
            in.name = grabbed_.name;
        }
        return in;
    case DRAW_PATH: {
        if (path_.size() < 2)
            return std::nullopt;
        in.kind = U::KIND_PATH;
        if (on_object_) {
            in.team = grabbed_.team;
            in.ids = {grabbed_.id};
        } else if (selection.team >= 0) {
            in.team = selection.team;
            in.ids.assign(selection.ids.begin(), selection.ids.end());
        } else {
            return std::nullopt;
        }
        in.path = path_;
        const Vec2 &a = path_[path_.size() - 2], &b = path_.back();
        in.x = b.x;
        in.y = b.y;
        in.phi = std::atan2(b.y - a.y, b.x - a.x);
        return in;
    }
    default:
        return std::nullopt;
    }
}

static std::optional<Intent> for_selection(const Selection &s, int kind)
{
    if (s.team < 0 || s.ids.empty())
        return std::nullopt;
    Intent in;
    in.kind = kind;
    in.team = s.team;
    in.ids.assign(s.ids.begin(), s.ids.end());
    return in;
}

std::optional<Intent> Interaction::group() const { return for_selection(selection, U::KIND_GROUP); }
std::optional<Intent> Interaction::release_robots() const { return for_selection(selection, U::KIND_RELEASE); }

std::optional<Intent> Interaction::formation(const std::string &structure, const std::vector<Grabbable> &objects) const
{
    auto in = for_selection(selection, U::KIND_FORMATION);
    if (!in)
        return in;
    in->name = structure;
    int n = 0;
    for (const auto &o : objects)
        if (o.kind == Grabbable::ROBOT && selection.has(o.team, o.id)) {
            in->x += o.field.x;
            in->y += o.field.y;
            n++;
        }
    if (n) {
        in->x /= n;
        in->y /= n;
    }
    return in;
}

std::optional<Intent> Interaction::action(int code, Vec2 at) const
{
    auto in = for_selection(selection, U::KIND_ACTION);
    if (in) {
        in->action = code;
        in->x = at.x;
        in->y = at.y;
    }
    return in;
}

std::optional<Intent> Interaction::move_formation(Vec2 at) const
{
    auto in = for_selection(selection, U::KIND_FORMATION_MOVE);
    if (in) {
        in->x = at.x;
        in->y = at.y;
    }
    return in;
}

Intent Interaction::regie(int team, const std::string &play)
{
    Intent in;
    in.kind = U::KIND_REGIE;
    in.team = team;
    in.name = play;
    return in;
}

Intent Interaction::referee(const std::string &command)
{
    Intent in;
    in.kind = U::KIND_REFEREE;
    in.team = -1;
    in.name = command;
    return in;
}

std::string Steering::refuse(const Intent &i) const
{
    if (i.kind == U::KIND_REFEREE)
        return referee ? "" : "this viewer may not give referee commands (start it with --referee)";
    if (i.team < 0 || i.team > 1)
        return "no team";
    if (!teams.count(i.team)) {
        std::string allowed;
        for (int t : teams)
            allowed += std::string(allowed.empty() ? "" : ",") + team_name(t);
        return std::string(team_name(i.team)) + " is not steered by this viewer (--steer " +
               (allowed.empty() ? "none" : allowed) + ")";
    }
    if (i.kind != U::KIND_REGIE && i.ids.empty())
        return "no robot selected";
    return "";
}

std::string Steering::channel(const Intent &i) const
{
    return i.kind == U::KIND_REFEREE ? "USER_REFEREE" : std::string("USER_") + team_name(i.team);
}

xb::user_cmd_t Steering::build(const Intent &i, int64_t utime)
{
    xb::user_cmd_t m;
    int slot = i.kind == U::KIND_REFEREE ? 2 : i.team;
    m.utime = utime;
    m.seq = seq_[slot]++;
    m.team = (int8_t)i.team;
    m.kind = (int8_t)i.kind;
    for (int id : i.ids)
        m.ids.push_back((int8_t)id);
    m.num_ids = (int32_t)m.ids.size();
    m.target_x = i.x;
    m.target_y = i.y;
    m.target_phi = i.phi;
    for (const auto &p : i.path) {
        m.path_x.push_back(p.x);
        m.path_y.push_back(p.y);
    }
    m.num_points = (int32_t)m.path_x.size();
    m.name = i.name;
    m.action = (int16_t)i.action;
    return m;
}

bool Steering::parse(const std::string &spec)
{
    teams.clear();
    if (spec == "none")
        return true;
    if (spec == "both") {
        teams = {0, 1};
        return true;
    }
    size_t a = 0;
    while (a <= spec.size()) {
        size_t b = spec.find(',', a);
        std::string t = spec.substr(a, b == std::string::npos ? std::string::npos : b - a);
        if (t == "YELLOW")
            teams.insert(0);
        else if (t == "BLUE")
            teams.insert(1);
        else
            return false;
        if (b == std::string::npos)
            break;
        a = b + 1;
    }
    return true;
}

} // namespace viewer
