#include "widgets/scene_view3d.hpp"

#include <QMouseEvent>
#include <QWheelEvent>
#include <cmath>

namespace walklab::widgets {

SceneView3D::SceneView3D(QWidget* parent) : ImageView(parent) {
  setToolTip(tr("Drag to orbit about the walker · wheel to zoom · double click for the default "
                "view"));
}

void SceneView3D::set_scene(const biped3d::Scene3D& scene) {
  scene_ = scene;
  scene_changed();
}

void SceneView3D::set_metres_across(double metres) {
  metres_across_ = metres;
  update();
}

void SceneView3D::reset_view() {
  user_view_ = false;
  orbiting_ = false;
  update();
  emit view_changed();
}

void SceneView3D::take_user_view() {
  if (!user_view_) {
    user_camera_ = camera_for(device_size());
    user_view_ = true;
  }
}

void SceneView3D::orbit_by(double d_azimuth, double d_elevation) {
  take_user_view();
  render::orbit(user_camera_, d_azimuth, d_elevation);
  update();
  emit view_changed();
}

void SceneView3D::zoom_by(double factor) {
  if (!(factor > 0.0)) return;
  take_user_view();
  render::zoom(user_camera_, factor);
  update();
  emit view_changed();
}

render::OrbitCamera SceneView3D::camera_for(cv::Size size) const {
  if (!user_view_) return render::follow_camera(scene_, size, metres_across_);
  render::OrbitCamera camera = user_camera_;
  render::follow(camera, scene_);
  return camera;
}

void SceneView3D::draw(cv::Mat& image) const {
  render::draw(scene_, camera_for(image.size()), options_, image);
}

void SceneView3D::mousePressEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return;
  orbiting_ = true;
  last_mouse_ = e->position();
  setCursor(Qt::ClosedHandCursor);
}

void SceneView3D::mouseMoveEvent(QMouseEvent* e) {
  if (!orbiting_) return;
  const QPointF delta = e->position() - last_mouse_;
  last_mouse_ = e->position();
  // Grab and turn: dragging right turns the scene right (the camera goes left, azimuth falls);
  // dragging down lifts the camera.
  if (delta.x() != 0.0 || delta.y() != 0.0)
    orbit_by(-delta.x() * kRadiansPerPixel, delta.y() * kRadiansPerPixel);
}

void SceneView3D::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return;
  orbiting_ = false;
  unsetCursor();
}

void SceneView3D::mouseDoubleClickEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) reset_view();
}

void SceneView3D::wheelEvent(QWheelEvent* e) {
  zoom_by(std::pow(1.15, e->angleDelta().y() / 120.0));
  e->accept();
}

}  // namespace walklab::widgets
