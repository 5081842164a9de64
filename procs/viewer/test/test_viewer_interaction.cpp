/* Gestures -> user commands: target drag with wheel turns, path drawing,
 * rubber band, menu intents, and the steering permission. */
#include <cmath>

#include "../interaction.hpp"
#include "../transform.hpp"
#include "xb_check.h"

using namespace viewer;
using U = xb::user_cmd_t;

/* Six robots on a 800x600 view of the field: yellow 0..2 at y = +1, blue 0..2 at y = -1. */
struct Scene {
    ViewTransform t;
    std::vector<Grabbable> objects;
    Scene()
    {
        t.set_viewport(800, 600);
        t.fit(7.4, 5.4);
        for (int team = 0; team < 2; team++)
            for (int id = 0; id < 3; id++) {
                Grabbable g;
                g.team = team;
                g.id = id;
                g.field = {-1.0 + id, team ? -1.0 : 1.0};
                g.phi = 0.3 * id;
                g.screen = t.to_screen(g.field);
                g.radius_px = 0.09 * t.scale();
                objects.push_back(g);
            }
    }
    Vec2 s(double x, double y) const { return t.to_screen({x, y}); }
    Vec2 f(Vec2 screen) const { return t.to_field(screen); }
};

static void drag(Interaction &in, Scene &sc, Vec2 from, Vec2 to, int steps = 10)
{
    for (int k = 1; k <= steps; k++) {
        Vec2 p{from.x + (to.x - from.x) * k / steps, from.y + (to.y - from.y) * k / steps};
        in.move(p, sc.f(p));
    }
}

START_TEST(drag_a_robot_gives_its_target_pose)
{
    Scene sc;
    Interaction in;
    Vec2 a = sc.s(1.0, 1.0), b = sc.s(2.25, 0.4); /* yellow 2 */
    in.press(a, sc.f(a), Interaction::LEFT, false, false, sc.objects);
    drag(in, sc, a, b);
    ck_assert_int_eq(in.mode(), Interaction::DRAG_TARGET);
    ck_assert(in.wheel(2)); /* +30 degrees on the robot's 0.6 rad */
    auto i = in.release(b, sc.f(b), sc.objects);
    ck_assert(i.has_value());
    ck_assert_int_eq(i->kind, U::KIND_TARGET);
    ck_assert_int_eq(i->team, 0);
    ck_assert_int_eq((int)i->ids.size(), 1);
    ck_assert_int_eq(i->ids[0], 2);
    ck_assert_double_eq_tol(i->x, 2.25, 1e-9);
    ck_assert_double_eq_tol(i->y, 0.4, 1e-9);
    ck_assert_double_eq_tol(i->phi, 0.6 + M_PI / 6, 1e-9);
    ck_assert(!in.wheel(1)); /* no drag: the wheel zooms */
}
END_TEST

START_TEST(small_motion_is_a_click_that_selects)
{
    Scene sc;
    Interaction in;
    Vec2 a = sc.s(0, -1);
    in.press(a, sc.f(a), Interaction::LEFT, false, false, sc.objects);
    Vec2 b{a.x + 2, a.y + 1};
    ck_assert(!in.release(b, sc.f(b), sc.objects).has_value());
    ck_assert_int_eq(in.selection.team, 1);
    ck_assert(in.selection.has(1, 1));
    /* shift-click adds a robot of the same team, a second shift-click removes it */
    Vec2 c = sc.s(1, -1);
    in.press(c, sc.f(c), Interaction::LEFT, true, false, sc.objects);
    in.release(c, sc.f(c), sc.objects);
    ck_assert_int_eq((int)in.selection.ids.size(), 2);
    in.press(c, sc.f(c), Interaction::LEFT, true, false, sc.objects);
    in.release(c, sc.f(c), sc.objects);
    ck_assert_int_eq((int)in.selection.ids.size(), 1);
    /* a click on empty field clears */
    Vec2 e = sc.s(0, 0);
    in.press(e, sc.f(e), Interaction::LEFT, false, false, sc.objects);
    in.release(e, sc.f(e), sc.objects);
    ck_assert_int_eq(in.selection.team, -1);
}
END_TEST

START_TEST(rubber_band_then_formation_block)
{
    Scene sc;
    Interaction in;
    Vec2 a = sc.s(-1.5, 1.5), b = sc.s(0.5, 0.5); /* yellow 0 and 1 only */
    in.press(a, sc.f(a), Interaction::LEFT, false, false, sc.objects);
    drag(in, sc, a, b);
    ck_assert_int_eq(in.mode(), Interaction::BAND);
    ck_assert(!in.release(b, sc.f(b), sc.objects).has_value());
    ck_assert_int_eq(in.selection.team, 0);
    ck_assert_int_eq((int)in.selection.ids.size(), 2);
    auto f = in.formation("block", sc.objects);
    ck_assert(f.has_value());
    ck_assert_int_eq(f->kind, U::KIND_FORMATION);
    ck_assert_str_eq(f->name.c_str(), "block");
    ck_assert_int_eq(f->ids[0], 0);
    ck_assert_int_eq(f->ids[1], 1);
    ck_assert_double_eq_tol(f->x, -0.5, 1e-9); /* centroid of (-1, 1) and (0, 1) */
    ck_assert_double_eq_tol(f->y, 1.0, 1e-9);
    /* a band over both teams takes the team with more robots inside */
    Vec2 c = sc.s(-1.5, 1.5), d = sc.s(1.5, -1.5);
    in.press(c, sc.f(c), Interaction::LEFT, false, false, sc.objects);
    drag(in, sc, c, d);
    in.release(d, sc.f(d), sc.objects);
    ck_assert_int_eq((int)in.selection.ids.size(), 3);
    Vec2 e = sc.s(-1.5, 0.2), g = sc.s(2.5, -1.5); /* all three blue */
    in.press(e, sc.f(e), Interaction::LEFT, false, false, sc.objects);
    drag(in, sc, e, g);
    in.release(g, sc.f(g), sc.objects);
    ck_assert_int_eq(in.selection.team, 1);
    ck_assert_int_eq((int)in.selection.ids.size(), 3);
}
END_TEST

START_TEST(ctrl_drag_draws_a_path)
{
    Scene sc;
    Interaction in;
    Vec2 a = sc.s(-1, 1);
    in.press(a, sc.f(a), Interaction::LEFT, false, true, sc.objects);
    ck_assert_int_eq(in.mode(), Interaction::DRAW_PATH);
    for (int k = 1; k <= 100; k++) {
        double x = -1 + 0.02 * k, y = 1 - 0.5 * std::sin(k * 0.05);
        in.move(sc.s(x, y), {x, y});
    }
    Vec2 end = sc.s(1, 1 - 0.5 * std::sin(5.0));
    auto i = in.release(end, sc.f(end), sc.objects);
    ck_assert(i.has_value());
    ck_assert_int_eq(i->kind, U::KIND_PATH);
    ck_assert_int_eq(i->ids[0], 0);
    ck_assert_int_le((int)i->path.size(), 101); /* robot centre, 100 moves */
    ck_assert_int_ge((int)i->path.size(), 60);
    for (size_t k = 1; k < i->path.size(); k++) /* points at least 2 cm apart */
        ck_assert(std::hypot(i->path[k].x - i->path[k - 1].x, i->path[k].y - i->path[k - 1].y) >= 0.0199);
    ck_assert_double_eq_tol(i->path.front().x, -1, 1e-9); /* starts at the robot */
}
END_TEST

START_TEST(steering_refuses_the_wrong_team)
{
    Steering st;
    ck_assert(st.parse("YELLOW"));
    Intent y;
    y.kind = U::KIND_TARGET;
    y.team = 0;
    y.ids = {1};
    Intent b = y;
    b.team = 1;
    std::string ry = st.refuse(y), rb = st.refuse(b);
    ck_assert_str_eq(ry.c_str(), "");
    ck_assert_str_eq(rb.c_str(), "BLUE is not steered by this viewer (--steer YELLOW)");
    ck_assert(st.refuse(Interaction::referee("HALT")).size() > 0);
    st.referee = true;
    std::string rr = st.refuse(Interaction::referee("HALT")), cr = st.channel(Interaction::referee("HALT")),
                cy = st.channel(y);
    ck_assert_str_eq(rr.c_str(), "");
    ck_assert_str_eq(cr.c_str(), "USER_REFEREE");
    ck_assert_str_eq(cy.c_str(), "USER_YELLOW");
    Intent none = y;
    none.ids.clear();
    ck_assert(st.refuse(none).size() > 0);
    ck_assert(st.parse("both") && st.teams.size() == 2);
    ck_assert(st.parse("none") && st.teams.empty());
    ck_assert(st.parse("BLUE,YELLOW") && st.teams.size() == 2);
    ck_assert(!st.parse("GREEN"));
    ck_assert(!st.parse(""));
}
END_TEST

START_TEST(build_fills_every_field)
{
    Steering st;
    st.parse("BLUE");
    Intent p;
    p.kind = U::KIND_PATH;
    p.team = 1;
    p.ids = {3, 4};
    p.path = {{0, 0}, {0.5, 0.1}, {1, 0.3}};
    p.x = 1;
    p.y = 0.3;
    p.phi = 0.4;
    xb::user_cmd_t m0 = st.build(p, 1000), m1 = st.build(p, 2000);
    ck_assert_int_eq((int)m0.seq, 0);
    ck_assert_int_eq((int)m1.seq, 1);
    ck_assert_int_eq(m1.num_ids, 2);
    ck_assert_int_eq(m1.num_points, 3);
    ck_assert_double_eq(m1.path_y[2], 0.3);
    ck_assert_int_eq(m1.kind, U::KIND_PATH);
    ck_assert_int_eq(m1.team, 1);
    std::vector<uint8_t> buf(m1.getEncodedSize());
    ck_assert_int_eq(m1.encode(buf.data(), 0, (int)buf.size()), (int)buf.size());
    Intent a = Interaction::regie(1, "attack");
    xb::user_cmd_t r = st.build(a, 3000);
    ck_assert_str_eq(r.name.c_str(), "attack");
    ck_assert_int_eq(r.num_ids, 0);
}
END_TEST

START_TEST(menu_intents_need_a_selection)
{
    Scene sc;
    Interaction in;
    ck_assert(!in.group().has_value());
    ck_assert(!in.formation("line", sc.objects).has_value());
    ck_assert(!in.action(1, {0, 0}).has_value());
    /* right click on a robot selects it for the menu */
    Vec2 a = sc.s(1, -1);
    in.press(a, sc.f(a), Interaction::RIGHT, false, false, sc.objects);
    ck_assert(in.selection.has(1, 2));
    auto act = in.action(4, {0.5, 0.25});
    ck_assert(act && act->kind == U::KIND_ACTION && act->action == 4 && act->team == 1);
    ck_assert_double_eq(act->x, 0.5);
    auto g = in.group();
    ck_assert(g && g->kind == U::KIND_GROUP && g->ids.size() == 1);
    auto r = in.release_robots();
    ck_assert(r && r->kind == U::KIND_RELEASE);
}
END_TEST

START_TEST(middle_drag_pans)
{
    Scene sc;
    Interaction in;
    Vec2 a{100, 100};
    in.press(a, sc.f(a), Interaction::MIDDLE, false, false, sc.objects);
    Vec2 d = in.move({130, 90}, sc.f({130, 90}));
    ck_assert_double_eq(d.x, 30);
    ck_assert_double_eq(d.y, -10);
    ck_assert(!in.release({130, 90}, sc.f({130, 90}), sc.objects).has_value());
}
END_TEST

int main(void)
{
    Suite *s = suite_create("viewer_interaction");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, drag_a_robot_gives_its_target_pose);
    tcase_add_test(tc, small_motion_is_a_click_that_selects);
    tcase_add_test(tc, rubber_band_then_formation_block);
    tcase_add_test(tc, ctrl_drag_draws_a_path);
    tcase_add_test(tc, steering_refuses_the_wrong_team);
    tcase_add_test(tc, build_fills_every_field);
    tcase_add_test(tc, menu_intents_need_a_selection);
    tcase_add_test(tc, middle_drag_pans);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
