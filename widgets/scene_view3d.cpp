#include "widgets/scene_view3d.hpp"

#include <QMouseEvent>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace walklab::widgets {

SceneView3D::SceneView3D(QWidget* parent) : ImageView(parent) {
  setToolTip(tr("Drag a body to pull it with a spring · drag elsewhere to orbit about the walker "
                "· wheel to zoom · double click for the default view"));
  setMouseTracking(true);  // the cursor shows what a press would grab
}

void SceneView3D::set_scene(const biped3d::Scene3D& scene) {
  set_scene(scene, std::nullopt);
}

void SceneView3D::set_scene(const biped3d::Scene3D& scene, const std::optional<biped3d::Scene3D>& ghost) {
  scene_ = scene;
  ghost_ = ghost;
  show_spring();
  scene_changed();
  // The camera follows the hip: the cursor's point at the grab's depth moved with it.
  if (gesture_ == Gesture::kSpring) emit drag_moved(spring_target(last_mouse_));
}

QPointF SceneView3D::world_to_widget(const biped3d::Vec3& p) const {
  const cv::Point2d px = render::world_to_pixel(camera(), device_size(), p);
  const double dpr = devicePixelRatioF();
  return {px.x / dpr, px.y / dpr};
}

std::optional<biped3d::SceneHit> SceneView3D::pick(const QPointF& p) const {
  if (!has_scene()) return std::nullopt;
  const double dpr = devicePixelRatioF();
  const render::OrbitCamera cam = camera();
  const biped3d::Vec3 eye = render::camera_position(cam);
  const biped3d::Vec3 ahead =
      render::pixel_to_world(cam, device_size(), {p.x() * dpr, p.y() * dpr}, 1.0);
  return biped3d::first_hit(scene_, eye, ahead - eye, kPickMargin);
}

biped3d::Vec3 SceneView3D::spring_target(const QPointF& p) const {
  const double dpr = devicePixelRatioF();
  return render::pixel_to_world(camera(), device_size(), {p.x() * dpr, p.y() * dpr},
                                spring_depth_);
}

void SceneView3D::set_drag_line(bool active, const biped3d::Vec3& from, const biped3d::Vec3& to) {
  if (!active && !drag_line_) return;
  drag_line_ = active;
  drag_from_ = from;
  drag_to_ = to;
  show_spring();
  update();
}

void SceneView3D::show_spring() {
  // The mouse spring is drawn by the renderer (render::draw), as a video draws it.
  scene_.spring = drag_line_ ? std::optional<biped3d::Scene3D::Spring>({drag_from_, drag_to_}) : std::nullopt;
}

void SceneView3D::set_metres_across(double metres) {
  metres_across_ = metres;
  update();
}

void SceneView3D::reset_view() {
  user_view_ = false;
  if (gesture_ == Gesture::kOrbit) gesture_ = Gesture::kNone;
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
  if (ghost_)
    render::draw(scene_, *ghost_, camera_for(image.size()), options_, image);
  else
    render::draw(scene_, camera_for(image.size()), options_, image);
}

void SceneView3D::mousePressEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return;
  last_mouse_ = e->position();
  if (const std::optional<biped3d::SceneHit> hit = pick(e->position())) {
    gesture_ = Gesture::kSpring;
    render::world_to_pixel(camera(), device_size(), hit->point, &spring_depth_);
    setCursor(Qt::ClosedHandCursor);
    emit drag_started(hit->shape, hit->point, hit->point);
  } else {
    gesture_ = Gesture::kOrbit;
    setCursor(Qt::SizeAllCursor);
  }
}

void SceneView3D::mouseMoveEvent(QMouseEvent* e) {
  if (gesture_ != Gesture::kNone && !(e->buttons() & Qt::LeftButton)) end_gesture();  // a lost release
  const QPointF delta = e->position() - last_mouse_;
  last_mouse_ = e->position();
  if (gesture_ == Gesture::kSpring) {
    emit drag_moved(spring_target(e->position()));
  } else if (gesture_ == Gesture::kOrbit) {
    // Grab and turn: dragging right turns the scene right (the camera goes left, azimuth
    // falls); dragging down lifts the camera.
    if (delta.x() != 0.0 || delta.y() != 0.0)
      orbit_by(-delta.x() * kRadiansPerPixel, delta.y() * kRadiansPerPixel);
  } else {
    setCursor(pick(e->position()) ? Qt::OpenHandCursor : Qt::ArrowCursor);
  }
}

void SceneView3D::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return;
  end_gesture();
}

void SceneView3D::end_gesture() {
  if (gesture_ == Gesture::kSpring) emit drag_finished();
  gesture_ = Gesture::kNone;
  setCursor(Qt::ArrowCursor);
}



void SceneView3D::mouseDoubleClickEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) reset_view();
}

void SceneView3D::wheelEvent(QWheelEvent* e) {
  zoom_by(std::pow(1.15, e->angleDelta().y() / 120.0));
  e->accept();
}

}  // namespace walklab::widgets
