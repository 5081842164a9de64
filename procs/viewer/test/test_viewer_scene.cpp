/* The Scene drawn offscreen: the camera image lands under the overlay (a
 * floor point of the frame is drawn where the field layer draws that point),
 * in the field and the pixel view; robots are drawn at their screen position;
 * layers toggle by name. */
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <cmath>
#include <cstdlib>

#include "../scene.hpp"
#include "../style.hpp"
#include "logs.hpp"
#include "xb_check.h"
#include "xb_params.h"

using namespace viewer;

static SceneConfig config()
{
    SceneConfig cfg;
    char err[256];
    xb_camera_params_t cam;
    std::string path = std::string(xb_config_dir()) + "/field-ssl2008.cfg";
    ck_assert_msg(xb_load_field_params(path.c_str(), &cfg.field, &cam, err, sizeof err) == 0, "%s", err);
    xb_camera_overhead(&cfg.camera, cam.width, cam.height, cam.height_above_field, &cfg.field);
    cfg.has_camera = true;
    return cfg;
}

template <class T> static void put(World &w, const std::string &ch, const T &m, int64_t rx)
{
    std::vector<uint8_t> b(m.getEncodedSize());
    m.encode(b.data(), 0, (int)b.size());
    ck_assert(w.apply(ch, b.data(), b.size(), rx));
}

/* A black frame with white 3x3 dots at the image points of the given floor points. */
static xb::frame_t dots(const SceneConfig &cfg, const std::vector<Vec2> &floor)
{
    xb::frame_t f{};
    f.width = cfg.camera.width;
    f.height = cfg.camera.height;
    f.stride = 3 * f.width;
    f.size = f.stride * f.height;
    f.data.assign(f.size, 0);
    for (Vec2 p : floor) {
        double u, v;
        xb_camera_project(&cfg.camera, p.x, p.y, 0, &u, &v);
        for (int dv = -1; dv <= 1; dv++)
            for (int du = -1; du <= 1; du++)
                for (int c = 0; c < 3; c++)
                    f.data[(size_t)((int)v + dv) * f.stride + 3 * ((int)u + du) + c] = 255;
    }
    f.utime = 1000;
    return f;
}

/* Centroid of the white pixels within r of (u, v). */
static Vec2 white_near(const QImage &img, Vec2 at, double r)
{
    double su = 0, sv = 0, n = 0;
    for (int y = (int)(at.y - r); y <= (int)(at.y + r); y++)
        for (int x = (int)(at.x - r); x <= (int)(at.x + r); x++) {
            if (x < 0 || y < 0 || x >= img.width() || y >= img.height())
                continue;
            QRgb c = img.pixel(x, y);
            if (qRed(c) > 200 && qGreen(c) > 200 && qBlue(c) > 200) {
                su += x + 0.5;
                sv += y + 0.5;
                n++;
            }
        }
    ck_assert_msg(n > 0, "no white near (%.1f, %.1f)", at.x, at.y);
    return Vec2{su / n, sv / n};
}

START_TEST(image_under_the_overlay)
{
    SceneConfig cfg = config();
    std::vector<Vec2> floor = {{0, 0}, {2.0, 1.0}, {-2.5, -1.5}, {1.2, -1.8}};
    for (int view = 0; view < 2; view++)
        for (double turn : {0.0, 0.6}) {
            Scene scene(cfg);
            scene.resize(1000, 700);
            scene.set_mode(view ? ViewMode::PIXEL : ViewMode::FIELD);
            scene.fit();
            scene.view().rotate(turn);
            scene.view().zoom_at({400, 300}, 1.3);
            std::string err;
            ck_assert(scene.set_layers("image", &err));
            World w;
            put(w, "FRAME", dots(cfg, floor), 1000);
            QImage img(1000, 700, QImage::Format_RGB32);
            QPainter p(&img);
            scene.paint(p, w, nullptr);
            p.end();
            for (Vec2 f : floor) {
                Vec2 want = scene.projector().map(f.x, f.y, 0);
                if (want.x < 10 || want.y < 10 || want.x > 990 || want.y > 690)
                    continue;
                Vec2 got = white_near(img, want, 8);
                ck_assert_msg(std::hypot(got.x - want.x, got.y - want.y) < 1.0,
                              "view %d turn %.1f: floor (%.1f, %.1f) drawn at (%.2f, %.2f), overlay at (%.2f, %.2f)",
                              view, turn, f.x, f.y, got.x, got.y, want.x, want.y);
            }
        }
}
END_TEST

START_TEST(layers_toggle_by_name)
{
    Scene scene(config());
    std::string err;
    ck_assert(scene.set_layers("field,robots", &err));
    ck_assert(scene.layer("robots")->on && scene.layer("field")->on && !scene.layer("labels")->on);
    ck_assert(scene.set_layers("+labels,-field", &err));
    ck_assert(scene.layer("labels")->on && !scene.layer("field")->on && scene.layer("robots")->on);
    ck_assert(!scene.set_layers("robots,nonsense", &err));
    ck_assert_str_eq(err.c_str(), "unknown layer 'nonsense'");
    ck_assert(scene.layer("robots")->on); /* unchanged after a bad spec */
}
END_TEST

START_TEST(robots_where_the_projector_says)
{
    SceneConfig cfg = config();
    Scene scene(cfg);
    scene.resize(900, 600);
    scene.fit();
    scene.view().rotate(1.0);
    std::string err;
    ck_assert(scene.set_layers("robots", &err));
    World w;
    put(w, "OBJECTS", viewer_test::objects_at(8, 1000000, 0), 1000000);
    QImage img(900, 600, QImage::Format_RGB32);
    QPainter p(&img);
    scene.paint(p, w, nullptr);
    p.end();
    auto objects = scene.grabbables(w);
    ck_assert_int_eq((int)objects.size(), 8);
    for (const auto &g : objects) {
        Vec2 s = g.screen;
        QColor c = img.pixelColor((int)(s.x - 0.3 * g.radius_px * std::cos(g.phi + 1.0)),
                                  (int)(s.y + 0.3 * g.radius_px * std::sin(g.phi + 1.0))); /* behind the centre */
        ck_assert_msg(c == team_fill(g.team), "team %d id %d: (%d, %d, %d) at its disc", g.team, g.id, c.red(), c.green(),
                      c.blue());
    }
}
END_TEST

int main(int argc, char **argv)
{
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QGuiApplication app(argc, argv);
    Suite *s = suite_create("viewer_scene");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, image_under_the_overlay);
    tcase_add_test(tc, layers_toggle_by_name);
    tcase_add_test(tc, robots_where_the_projector_says);
    suite_add_tcase(s, tc);
    return xb_check_run(s);
}
