/* Field <-> screen transform of the field view: zoom, pan and rotation.
 * Contract: a field point f (metres, +x toward the blue goal, +y left) maps
 * to the screen (pixels, +u right, +v down) by
 *     r = R(rotation) (f - centre),  u = w/2 + scale r.x,  v = h/2 - scale r.y
 * so the field point `centre` sits in the middle of the viewport and the view
 * is never mirrored.  Pure arithmetic: no Qt, unit-tested. */
#ifndef VIEWER_TRANSFORM_HPP
#define VIEWER_TRANSFORM_HPP

namespace viewer {

struct Vec2 {
    double x = 0, y = 0;
};

class ViewTransform {
  public:
    void set_viewport(double width, double height);
    /* Shows the rectangle [-w/2, w/2] x [-h/2, h/2] (the field with its
     * boundary) as large as fits, centred, at the current rotation. */
    void fit(double field_w, double field_h) { fit_rect(Vec2{-field_w / 2, -field_h / 2}, Vec2{field_w / 2, field_h / 2}); }
    /* The same for any rectangle of the plane: its centre goes to the viewport centre. */
    void fit_rect(Vec2 lo, Vec2 hi);
    Vec2 to_screen(Vec2 f) const;
    Vec2 to_field(Vec2 s) const;
    /* Scales by factor about a screen point: the field point under it stays. */
    void zoom_at(Vec2 screen, double factor);
    /* Moves the picture by (du, dv) screen pixels. */
    void pan(double du, double dv);
    /* Turns the picture counter-clockwise by dtheta about the viewport centre. */
    void rotate(double dtheta);
    /* Screen angle (radians, counter-clockwise on screen, 0 = +u) of a field direction. */
    double screen_angle(double field_angle) const { return field_angle + rotation_; }
    double scale() const { return scale_; }
    double rotation() const { return rotation_; }
    Vec2 centre() const { return centre_; }
    double width() const { return w_; }
    double height() const { return h_; }

  private:
    double w_ = 800, h_ = 600, scale_ = 100, rotation_ = 0;
    Vec2 centre_;
};

} // namespace viewer
#endif
