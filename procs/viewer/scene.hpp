/* What the field window draws, independent of any window: the field config,
 * the two views (field plane, camera pixels), the layers in drawing order,
 * and the objects the mouse can grab.  The live widget and the headless
 * renderer both paint through Scene::paint, so a video shows exactly what a
 * person sees.  Layers are toggled by name (--layers, the Layers menu). */
#ifndef VIEWER_SCENE_HPP
#define VIEWER_SCENE_HPP
#include <memory>
#include <string>
#include <vector>

#include <QPainter>

#include "../sim/render/render.h"
#include "interaction.hpp"
#include "projector.hpp"
#include "world.hpp"

namespace viewer {

enum class ViewMode { FIELD, PIXEL };

struct SceneConfig {
    xb_field_params_t field{};
    bool has_camera = false;      /* a calibration was given (or the default overhead camera) */
    xb_camera_model_t camera{};
    std::string lut_path;         /* colour LUT for the classified image, "" = none */
};

struct PaintContext {
    QPainter &p;
    const World &w;
    const Projector &proj;
    const SceneConfig &cfg;
    ViewMode mode;
    const Selection *selection;
    double width, height;
    bool image_drawn = false; /* set by the image layer: the field layer then draws no carpet */
};

class Layer {
  public:
    Layer(const char *name, const char *what) : name(name), what(what) {}
    virtual ~Layer() = default;
    virtual void paint(PaintContext &c) = 0;
    const char *name;
    const char *what;
    bool on = true;
};

class Scene {
  public:
    explicit Scene(const SceneConfig &cfg);
    ~Scene();
    void resize(int width, int height);
    /* Field view: field and boundary fill the window; pixel view: the whole image. */
    void fit();
    void set_mode(ViewMode m);
    ViewMode mode() const { return mode_; }
    /* The transform the mouse zooms, pans and turns: of the field or of the image. */
    ViewTransform &view() { return mode_ == ViewMode::FIELD ? field_view_ : image_view_; }
    const Projector &projector() const;
    const SceneConfig &config() const { return cfg_; }

    void paint(QPainter &p, const World &w, const Interaction *ui) const;
    std::vector<Grabbable> grabbables(const World &w) const;

    const std::vector<std::unique_ptr<Layer>> &layers() const { return layers_; }
    Layer *layer(const std::string &name) const;
    /* "name,name,-name": a bare list turns exactly those on; +/- entries change single layers.
     * false with the unknown name in *err. */
    bool set_layers(const std::string &spec, std::string *err);
    /* Camera image under the overlay: 0 off, 1 camera, 2 classified (needs a LUT). */
    void set_image_mode(int m);
    int image_mode() const;

  private:
    void paint_ui(QPainter &p, const Interaction &ui) const;
    SceneConfig cfg_;
    ViewMode mode_ = ViewMode::FIELD;
    ViewTransform field_view_, image_view_;
    std::unique_ptr<FieldProjector> field_proj_;
    std::unique_ptr<CameraProjector> camera_proj_;
    std::vector<std::unique_ptr<Layer>> layers_;
    int width_ = 800, height_ = 600;
};

} // namespace viewer
#endif
