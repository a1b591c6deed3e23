#pragma once
// The 3D scene: the 3D walker and its terrain drawn by engine/render (draw3d.hpp) through an
// orbit camera that follows the hip. Left-drag orbits (horizontal: azimuth, vertical: elevation),
// the wheel zooms, a double click returns to the default 3/4 view. The counterpart of SceneView
// for a controller with model "3d". GUI thread only.
#include <QPointF>
#include <opencv2/core.hpp>

#include "biped3d/scene3d.hpp"
#include "render/draw3d.hpp"
#include "widgets/image_view.hpp"

namespace walklab::widgets {

class SceneView3D : public ImageView {
  Q_OBJECT

 public:
  /// [rad] of orbit per pixel of drag.
  static constexpr double kRadiansPerPixel = 0.008;

  explicit SceneView3D(QWidget* parent = nullptr);

  /// Shows a new scene (redraws at the next paint).
  void set_scene(const biped3d::Scene3D& scene);
  const biped3d::Scene3D& scene() const { return scene_; }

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

 signals:
  /// Orbit, zoom or reset.
  void view_changed();

 protected:
  void draw(cv::Mat& image) const override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;

 private:
  /// Takes the view the user sees now as the one to orbit from.
  void take_user_view();

  biped3d::Scene3D scene_;
  render::DrawOptions3D options_;
  double metres_across_ = 4.0;
  // The user's angles, distance and field of view once orbited or zoomed; the target follows.
  bool user_view_ = false;
  render::OrbitCamera user_camera_;
  bool orbiting_ = false;
  QPointF last_mouse_;
};

}  // namespace walklab::widgets
