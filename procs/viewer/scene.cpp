/* Views, layers and the gesture overlay (scene.hpp). */
#include "scene.hpp"

#include <cmath>
#include <sstream>

#include "layers.hpp"
#include "style.hpp"

namespace viewer {

Scene::Scene(const SceneConfig &cfg) : cfg_(cfg)
{
    field_proj_ = std::make_unique<FieldProjector>(field_view_);
    camera_proj_ = std::make_unique<CameraProjector>(cfg_.camera, image_view_);
    layers_.push_back(make_image_layer());
    layers_.push_back(make_field_layer());
    layers_.push_back(make_segments_layer());
    layers_.push_back(make_truth_layer());
    layers_.push_back(make_paths_layer());
    layers_.push_back(make_formations_layer());
    layers_.push_back(make_targets_layer());
    layers_.push_back(make_robots_layer());
    layers_.push_back(make_detections_layer()); /* the measurement over the prediction */
    layers_.push_back(make_labels_layer());
    layers_.push_back(make_referee_layer());
    /* Measured and true poses are debugging views: off until asked for. */
    layer("detections")->on = false;
    layer("truth")->on = false;
    layer("segments")->on = false;
    fit();
}

Scene::~Scene() = default;

void Scene::resize(int width, int height)
{
    width_ = std::max(1, width);
    height_ = std::max(1, height);
    field_view_.set_viewport(width_, height_);
    image_view_.set_viewport(width_, height_);
}

void Scene::fit()
{
    field_view_.set_viewport(width_, height_);
    image_view_.set_viewport(width_, height_);
    field_view_.fit(cfg_.field.length + 2 * cfg_.field.boundary, cfg_.field.width + 2 * cfg_.field.boundary);
    image_view_.fit_rect(Vec2{0, -(double)cfg_.camera.height}, Vec2{(double)cfg_.camera.width, 0});
}

void Scene::set_mode(ViewMode m) { mode_ = (m == ViewMode::PIXEL && !cfg_.has_camera) ? ViewMode::FIELD : m; }

const Projector &Scene::projector() const
{
    if (mode_ == ViewMode::PIXEL)
        return *camera_proj_;
    return *field_proj_;
}

Layer *Scene::layer(const std::string &name) const
{
    for (const auto &l : layers_)
        if (name == l->name)
            return l.get();
    return nullptr;
}

bool Scene::set_layers(const std::string &spec, std::string *err)
{
    std::vector<std::string> items;
    std::stringstream ss(spec);
    for (std::string it; std::getline(ss, it, ',');)
        if (!it.empty())
            items.push_back(it);
    bool relative = !items.empty() && (items[0][0] == '+' || items[0][0] == '-');
    for (const auto &it : items) {
        std::string n = (it[0] == '+' || it[0] == '-') ? it.substr(1) : it;
        if (!layer(n)) {
            *err = "unknown layer '" + n + "'";
            return false;
        }
    }
    if (!relative)
        for (const auto &l : layers_)
            l->on = false;
    for (const auto &it : items) {
        bool off = it[0] == '-';
        layer(it[0] == '+' || it[0] == '-' ? it.substr(1) : it)->on = !off;
    }
    return true;
}

void Scene::set_image_mode(int m) { image_layer_set_mode(layer("image"), m); }
int Scene::image_mode() const { return image_layer_mode(layer("image")); }

void Scene::paint(QPainter &p, const World &w, const Interaction *ui) const
{
    p.fillRect(QRectF(0, 0, width_, height_), kBackground);
    p.setRenderHint(QPainter::Antialiasing, true);
    PaintContext c{p, w, projector(), cfg_, mode_, ui ? &ui->selection : nullptr, (double)width_, (double)height_};
    for (const auto &l : layers_)
        if (l->on)
            l->paint(c);
    if (ui)
        paint_ui(p, *ui);
}

void Scene::paint_ui(QPainter &p, const Interaction &ui) const
{
    const Projector &proj = projector();
    switch (ui.mode()) {
    case Interaction::BAND: {
        QRectF r(qp(ui.band_from()), qp(ui.band_to()));
        p.setPen(QPen(QColor(255, 255, 255, 220), 1, Qt::DashLine));
        p.setBrush(QColor(255, 255, 255, 40));
        p.drawRect(r.normalized());
        break;
    }
    case Interaction::DRAG_TARGET: {
        Vec2 t = ui.target();
        const Grabbable &g = ui.grabbed();
        QPointF s = qp(proj.map(t.x, t.y, kRobotHeight));
        double rad = kRobotRadius * proj.px_per_m(t.x, t.y, kRobotHeight);
        QColor ghost = team_fill(g.team);
        ghost.setAlpha(120);
        draw_robot(p, s, rad, proj.screen_angle(t.x, t.y, kRobotHeight, ui.target_phi()), ghost,
                   QPen(Qt::white, 1, Qt::DashLine));
        p.setPen(QPen(Qt::white, 1, Qt::DotLine));
        p.drawLine(qp(g.screen), s);
        break;
    }
    case Interaction::DRAW_PATH: {
        p.setPen(QPen(QColor(255, 255, 255, 230), 2));
        const auto &pts = ui.path();
        for (size_t i = 1; i < pts.size(); i++)
            p.drawLine(qp(proj.map(pts[i - 1].x, pts[i - 1].y)), qp(proj.map(pts[i].x, pts[i].y)));
        break;
    }
    default:
        break;
    }
}

std::vector<Grabbable> Scene::grabbables(const World &w) const
{
    std::vector<Grabbable> out;
    const Projector &proj = projector();
    if (w.has_objects && fresh(w, w.objects.rx))
        for (const auto &r : w.objects.msg.robots) {
            Grabbable g;
            g.team = r.team;
            g.id = r.id;
            g.field = {r.x, r.y};
            g.phi = r.phi;
            g.screen = proj.map(r.x, r.y, kRobotHeight);
            g.radius_px = kRobotRadius * proj.px_per_m(r.x, r.y, kRobotHeight);
            out.push_back(g);
        }
    for (const auto &e : w.formations) {
        if (!fresh(w, e.second.rx))
            continue;
        const auto &f = e.second.msg;
        Grabbable g;
        g.kind = Grabbable::FORMATION;
        g.team = f.team;
        g.id = f.virtual_id;
        g.field = {f.x, f.y};
        g.phi = f.phi;
        g.screen = proj.map(f.x, f.y, 0);
        g.radius_px = 9;
        g.name = f.name;
        for (const auto &b : f.bonds)
            g.members.push_back(b.id);
        out.push_back(g);
    }
    return out;
}

} // namespace viewer
