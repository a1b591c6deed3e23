#pragma once
// The 3D scene: the 3D walker and its terrain drawn by engine/render (draw3d.hpp) through an
// orbit camera that follows the hip. A left-drag on a body starts a mouse spring (MuJoCo-viewer
// style, as SceneView's in 2D): the view reports the body and the point grabbed and where the
// cursor pulls it, on the plane facing the camera at the grabbed point's depth, and draws the
// spring it is told about; a left-drag elsewhere orbits (horizontal: azimuth, vertical:
// elevation), the wheel zooms, a double click returns to the default 3/4 view. The counterpart
// of SceneView for a controller with model "3d". GUI thread only.
#include <QPointF>
#include <opencv2/core.hpp>
#include <optional>

#include "biped3d/scene3d.hpp"
#include "render/draw3d.hpp"
#include "widgets/image_view.hpp"

namespace walklab::widgets {

class SceneView3D : public ImageView {
  Q_OBJECT

 public:
  /// [rad] of orbit per pixel of drag.
  static constexpr double kRadiansPerPixel = 0.008;
  /// [m] each shape grows by for picking, so that a shank is easy to grab.
  static constexpr double kPickMargin = 0.012;

  explicit SceneView3D(QWidget* parent = nullptr);

  /// Shows a new scene (redraws at the next paint), without a ghost.
  void set_scene(const biped3d::Scene3D& scene);
  /// With a ghost: another walker drawn pale and see-through beside the first, named over its
  /// head or at the view's edge when out of it (render::draw's ghost). Set with each scene;
  /// empty: none.
  void set_scene(const biped3d::Scene3D& scene, const std::optional<biped3d::Scene3D>& ghost);
  const biped3d::Scene3D& scene() const { return scene_; }
  const std::optional<biped3d::Scene3D>& ghost() const { return ghost_; }

  /// World width across the view [m] at the hip in the default view.
  void set_metres_across(double metres);
  /// Back to the default view (render::follow_camera): a 3/4 view from the front-left.
  void reset_view();
  /// Turns the view about the hip [rad] (what a drag does) and zooms (factor > 1: closer).
  void orbit_by(double d_azimuth, double d_elevation);
  void zoom_by(double factor);
  /// True once the user has orbited or zoomed (until reset_view).
  bool user_view() const { return user_view_; }
  render::DrawOptions3D& draw_options() { return options_; }

  /// The camera for an image of `size` device pixels as the view uses it now, on the hip.
  render::OrbitCamera camera_for(cv::Size size) const;
  /// The camera of the widget's own size.
  render::OrbitCamera camera() const { return camera_for(device_size()); }

  /// Widget position of a world point [m] (where the view draws it).
  QPointF world_to_widget(const biped3d::Vec3& p) const;
  /// The body under a widget position (biped3d::Body) and where the line of sight meets it.
  std::optional<biped3d::SceneHit> pick(const QPointF& p) const;
  /// The spring of a drag in progress, drawn from the grabbed point to its target [m, world].
  void set_drag_line(bool active, const biped3d::Vec3& from = biped3d::Vec3::Zero(),
                     const biped3d::Vec3& to = biped3d::Vec3::Zero());

 signals:
  /// Orbit, zoom or reset.
  void view_changed();
  /// A press on body `body` at world point `grab` starts a spring towards `target` (the grab).
  void drag_started(int body, const biped3d::Vec3& grab, const biped3d::Vec3& target);
  /// The cursor moved, or the camera followed the walker: the spring's new target.
  void drag_moved(const biped3d::Vec3& target);
  void drag_finished();

 protected:
  void draw(cv::Mat& image) const override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouse_lost() override { end_gesture(); }
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;

 private:
  void show_spring();  ///< the drag line into the scene drawn
  /// Takes the view the user sees now as the one to orbit from.
  void take_user_view();
  /// Where the cursor at widget position `p` pulls: on its line of sight at the grab's depth.
  biped3d::Vec3 spring_target(const QPointF& p) const;

  biped3d::Scene3D scene_;
  std::optional<biped3d::Scene3D> ghost_;
  render::DrawOptions3D options_;
  double metres_across_ = 4.0;
  // The user's angles, distance and field of view once orbited or zoomed; the target follows.
  bool user_view_ = false;
  render::OrbitCamera user_camera_;
  enum class Gesture { kNone, kOrbit, kSpring } gesture_ = Gesture::kNone;
  void end_gesture();  ///< a drag or orbit ends (the spring lets go)
  QPointF last_mouse_;
  double spring_depth_ = 1.0;  ///< [m] of the grabbed point along the view axis at the press
  bool drag_line_ = false;
  biped3d::Vec3 drag_from_ = biped3d::Vec3::Zero(), drag_to_ = biped3d::Vec3::Zero();
};

}  // namespace walklab::widgets
