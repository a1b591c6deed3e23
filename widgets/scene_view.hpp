#pragma once
// The scene: walker and terrain drawn by engine/render into an image the widget shows, with a
// camera that follows the walker, zoom (wheel, about the cursor) and pan (drag on empty space;
// double click returns to following). A press on a body segment starts a mouse spring
// (MuJoCo-viewer style): the view reports which point was grabbed and where the cursor pulls it;
// the owner turns that into a force in the simulation. GUI thread only.
#include <QPointF>
#include <opencv2/core.hpp>
#include <optional>

#include "render/draw2d.hpp"
#include "render/scene2d.hpp"
#include "widgets/image_view.hpp"

namespace walklab::widgets {

class SceneView : public ImageView {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);

  /// Shows a new scene (redraws at the next paint).
  void set_scene(const render::Scene2D& scene);
  const render::Scene2D& scene() const { return scene_; }
  /// With a ghost: another walker drawn paler behind the first, named over its head or at the
  /// view's edge when out of it (render::draw's ghost). Set with each scene; empty: none.
  void set_scene(const render::Scene2D& scene, const std::optional<render::Scene2D>& ghost);
  const std::optional<render::Scene2D>& ghost() const { return ghost_; }
  /// The spring of a drag in progress, drawn from the grabbed point to the cursor [m, world].
  void set_drag_line(bool active, const render::Vec2& from = {}, const render::Vec2& to = {});

  /// World width across the view [m] at zoom 1.
  void set_metres_across(double metres) {
    metres_across_ = metres;
    update();
  }
  void set_follow(bool follow);
  bool follow() const { return follow_; }
  /// Back to following the walker at zoom 1, no pan.
  void reset_view();
  double zoom() const { return zoom_; }
  /// [m] The offset from the walker while following; where the camera stays while not.
  const render::Vec2& pan() const { return pan_; }
  const render::Vec2& fixed_centre() const { return fixed_centre_; }
  render::DrawOptions& draw_options() { return options_; }

  /// The camera for an image of `size` device pixels, as the view uses it now.
  render::Camera2D camera_for(cv::Size size) const;
  /// Widget coordinates of a world point, and back (with the current camera).
  QPointF world_to_widget(const render::Vec2& p) const;
  render::Vec2 widget_to_world(const QPointF& p) const;
  /// The segment under a widget point (biped2d::Coordinate of its angle) and the fraction along
  /// it, within a few pixels; false when none.
  bool pick(const QPointF& p, int* segment, double* fraction) const;

 signals:
  void drag_started(int segment, double fraction, QPointF world_target);
  void drag_moved(QPointF world_target);
  void drag_finished();
  /// Zoom, pan or follow changed.
  void view_changed();

 protected:
  void draw(cv::Mat& image) const override;
  void paint_over(QPainter& painter) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouse_lost() override { end_gesture(); }
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;

 private:
  render::Scene2D scene_;
  std::optional<render::Scene2D> ghost_;
  render::DrawOptions options_;
  double metres_across_ = 4.0;
  double zoom_ = 1.0;
  bool follow_ = true;
  render::Vec2 pan_ = render::Vec2::Zero();           ///< [m] offset from the follow camera
  render::Vec2 fixed_centre_ = render::Vec2::Zero();  ///< [m] camera centre when not following
  bool drag_line_ = false;
  render::Vec2 drag_from_ = render::Vec2::Zero(), drag_to_ = render::Vec2::Zero();
  enum class Gesture { kNone, kPan, kSpring } gesture_ = Gesture::kNone;
  void end_gesture();  ///< a drag or pan ends (the spring lets go)
  QPointF last_mouse_;
};

}  // namespace walklab::widgets
