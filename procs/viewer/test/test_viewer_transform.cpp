/* Field <-> screen transform: fit, round trips, zoom about the cursor, pan,
 * rotation, and the camera projector's pixel view. */
#include <cmath>

#include "../projector.hpp"
#include "xb_check.h"

using viewer::Vec2;
using viewer::ViewTransform;

static ViewTransform fitted(double w, double h)
{
    ViewTransform t;
    t.set_viewport(w, h);
    t.fit(7.4, 5.4);
    return t;
}

START_TEST(fit_centres_and_fills)
{
    ViewTransform t = fitted(800, 600);
    Vec2 c = t.to_screen({0, 0});
    ck_assert_double_eq_tol(c.x, 400, 1e-9);
    ck_assert_double_eq_tol(c.y, 300, 1e-9);
    /* 7.4 m wide into 800 px, 5.4 m into 600 px: width limits, 108.1 px/m */
    ck_assert_double_eq_tol(t.scale(), 800 / 7.4, 1e-9);
    Vec2 r = t.to_screen({3.7, 0}), u = t.to_screen({0, 1});
    ck_assert_double_eq_tol(r.x, 800, 1e-9);
    ck_assert_double_eq_tol(u.y, 300 - t.scale(), 1e-9); /* +y is up on the screen */
}
END_TEST

START_TEST(round_trip_after_everything)
{
    ViewTransform t = fitted(1024, 700);
    t.rotate(0.7);
    t.zoom_at({100, 50}, 2.5);
    t.pan(-37, 12);
    for (double x = -3; x <= 3; x += 0.5)
        for (double y = -2; y <= 2; y += 0.5) {
            Vec2 f = t.to_field(t.to_screen({x, y}));
            ck_assert_double_eq_tol(f.x, x, 1e-9);
            ck_assert_double_eq_tol(f.y, y, 1e-9);
        }
}
END_TEST

START_TEST(zoom_keeps_the_point_under_the_cursor)
{
    ViewTransform t = fitted(800, 600);
    t.rotate(-1.1);
    Vec2 cursor{613, 121};
    Vec2 before = t.to_field(cursor);
    double s = t.scale();
    t.zoom_at(cursor, 1.7);
    Vec2 after = t.to_field(cursor);
    ck_assert_double_eq_tol(after.x, before.x, 1e-9);
    ck_assert_double_eq_tol(after.y, before.y, 1e-9);
    ck_assert_double_eq_tol(t.scale(), 1.7 * s, 1e-9);
    t.zoom_at(cursor, NAN); /* ignored */
    ck_assert_double_eq_tol(t.scale(), 1.7 * s, 1e-9);
}
END_TEST

START_TEST(pan_moves_the_picture_by_pixels)
{
    ViewTransform t = fitted(800, 600);
    t.rotate(2.0);
    Vec2 p = t.to_screen({1.0, -0.5});
    t.pan(30, -20);
    Vec2 q = t.to_screen({1.0, -0.5});
    ck_assert_double_eq_tol(q.x - p.x, 30, 1e-9);
    ck_assert_double_eq_tol(q.y - p.y, -20, 1e-9);
}
END_TEST

START_TEST(rotation_quarter_turn)
{
    ViewTransform t = fitted(600, 800);
    t.rotate(M_PI / 2);
    t.fit(7.4, 5.4); /* the long side now runs along the screen's height */
    ck_assert_double_eq_tol(t.scale(), 800 / 7.4, 1e-6);
    Vec2 o = t.to_screen({0, 0}), x = t.to_screen({1, 0});
    /* +x (toward the blue goal) points up on the screen */
    ck_assert_double_eq_tol(x.x - o.x, 0, 1e-9);
    ck_assert_double_eq_tol(x.y - o.y, -t.scale(), 1e-9);
    ck_assert_double_eq_tol(t.screen_angle(0), M_PI / 2, 1e-12);
    viewer::FieldProjector fp(t);
    ck_assert_double_eq_tol(fp.screen_angle(0, 0, 0, 0), M_PI / 2, 1e-9);
    ck_assert_double_eq_tol(fp.px_per_m(1, 1), t.scale(), 1e-6);
}
END_TEST

START_TEST(camera_projector_matches_the_camera_model)
{
    xb_field_params_t field = {};
    field.length = 6.05;
    field.width = 4.05;
    field.boundary = 0.675;
    xb_camera_model_t cam;
    xb_camera_overhead(&cam, 768, 576, 4.0, &field);
    cam.dist[0] = -0.12; /* barrel distortion and the rest of the model: the projector must follow it */
    cam.dist[1] = 0.03;
    cam.dist[2] = 0.001;
    cam.dist[3] = -0.002;
    cam.dist[4] = 0.004;
    cam.rvec[0] += 0.05; /* a slightly tilted camera */
    cam.rvec[1] -= 0.03;
    ViewTransform iv; /* the image view: plane point (u, -v), the image fitted at 2x */
    iv.set_viewport(1536, 1152);
    iv.fit_rect({0, -576}, {768, 0});
    viewer::CameraProjector cp(cam, iv);
    for (double x = -3; x <= 3; x += 1.5)
        for (double y = -2; y <= 2; y += 1) {
            double u, v;
            xb_camera_project(&cam, x, y, 0.15, &u, &v);
            Vec2 s = cp.map(x, y, 0.15);
            ck_assert_double_eq_tol(s.x, 768 + 2 * (u - 384), 2e-9);
            ck_assert_double_eq_tol(s.y, 576 + 2 * (v - 288), 2e-9);
            double bx, by;
            ck_assert(cp.unmap(s, 0.15, &bx, &by));
            ck_assert_double_eq_tol(bx, x, 1e-3); /* the camera model's iterative undistortion */
            ck_assert_double_eq_tol(by, y, 1e-3);
        }
}
END_TEST

int main(void)
{
    Suite *s = suite_create("viewer_transform");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, fit_centres_and_fills);
    tcase_add_test(tc, round_trip_after_everything);
    tcase_add_test(tc, zoom_keeps_the_point_under_the_cursor);
    tcase_add_test(tc, pan_moves_the_picture_by_pixels);
    tcase_add_test(tc, rotation_quarter_turn);
    tcase_add_test(tc, camera_projector_matches_the_camera_model);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
