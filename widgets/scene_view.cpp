#include "widgets/scene_view.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "biped2d/state.hpp"

namespace walklab::widgets {

using render::Vec2;

namespace {
constexpr double kPickPixels = 10.0;

// Distance from p to segment ab and the fraction along it of the nearest point.
double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b, double* t) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  *t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + *t * ab - p).norm();
}
}  // namespace

SceneView::SceneView(QWidget* parent) : ImageView(parent) {
  setToolTip(
      tr("Drag a body segment to pull it with a spring · drag elsewhere to pan · wheel to zoom · "
         "double click to follow the walker again"));
}

void SceneView::set_scene(const render::Scene2D& scene) {
  scene_ = scene;
  ghost_.reset();
  scene_changed();
}

void SceneView::set_scene(const render::Scene2D& scene, const std::optional<render::Scene2D>& ghost) {
  scene_ = scene;
  ghost_ = ghost;
  scene_changed();
}

void SceneView::set_drag_line(bool active, const Vec2& from, const Vec2& to) {
  drag_line_ = active;
  drag_from_ = from;
  drag_to_ = to;
}

void SceneView::set_follow(bool follow) {
  if (follow == follow_) return;
  if (!follow)
    fixed_centre_ = camera_for(device_size()).center;
  else
    pan_ = Vec2::Zero();
  follow_ = follow;
  update();
  emit view_changed();
}

void SceneView::reset_view() {
  zoom_ = 1.0;
  pan_ = Vec2::Zero();
  follow_ = true;
  update();
  emit view_changed();
}

render::Camera2D SceneView::camera_for(cv::Size size) const {
  render::Camera2D camera = render::follow_camera(scene_, size, metres_across_ / zoom_);
  if (follow_)
    camera.center += pan_;
  else
    camera.center = fixed_centre_;
  return camera;
}

QPointF SceneView::world_to_widget(const Vec2& p) const {
  const cv::Point2d px = render::world_to_pixel(camera_for(device_size()), device_size(), p);
  const double dpr = devicePixelRatioF();
  return {px.x / dpr, px.y / dpr};
}

Vec2 SceneView::widget_to_world(const QPointF& p) const {
  const double dpr = devicePixelRatioF();
  return render::pixel_to_world(camera_for(device_size()), device_size(),
                                {p.x() * dpr, p.y() * dpr});
}

bool SceneView::pick(const QPointF& p, int* segment, double* fraction) const {
  if (!has_scene()) return false;
  const auto w = [&](const Vec2& v) {
    const QPointF q = world_to_widget(v);
    return Vec2(q.x(), q.y());
  };
  const Vec2 mouse(p.x(), p.y());
  double best = kPickPixels;
  bool found = false;
  const auto consider = [&](int seg, const Vec2& a, const Vec2& b) {
    double t;
    const double d = segment_distance(mouse, w(a), w(b), &t);
    if (d < best) {
      best = d;
      *segment = seg;
      *fraction = t;
      found = true;
    }
  };
  consider(biped2d::kBodyAngle, scene_.hip, scene_.body_top);
  for (int leg = 0; leg < 2; ++leg) {
    const render::LegScene& l = scene_.legs[leg];
    consider(biped2d::thigh_coordinate(leg), l.hip, l.knee);
    consider(biped2d::shank_coordinate(leg), l.knee, l.ankle);
    consider(biped2d::foot_coordinate(leg), l.heel, l.toe);
  }
  return found;
}

void SceneView::draw(cv::Mat& image) const {
  if (ghost_)
    render::draw(scene_, *ghost_, camera_for(image.size()), options_, image);
  else
    render::draw(scene_, camera_for(image.size()), options_, image);
}

void SceneView::paint_over(QPainter& painter) {
  if (!drag_line_) return;
  // The mouse spring: a line from the grabbed point to the cursor, thick while it pulls hard.
  painter.setRenderHint(QPainter::Antialiasing);
  const QPointF a = world_to_widget(drag_from_), b = world_to_widget(drag_to_);
  painter.setPen(QPen(QColor(200, 40, 160), 2.0, Qt::DashLine));
  painter.drawLine(a, b);
  painter.setBrush(QColor(200, 40, 160));
  painter.setPen(Qt::NoPen);
  painter.drawEllipse(a, 4.0, 4.0);
  painter.drawEllipse(b, 3.0, 3.0);
}

void SceneView::mousePressEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return;
  last_mouse_ = e->position();
  int segment;
  double fraction;
  if (pick(e->position(), &segment, &fraction)) {
    gesture_ = Gesture::kSpring;
    setCursor(Qt::ClosedHandCursor);
    const Vec2 target = widget_to_world(e->position());
    emit drag_started(segment, fraction, QPointF(target.x(), target.y()));
  } else {
    gesture_ = Gesture::kPan;
    setCursor(Qt::SizeAllCursor);
  }
}

void SceneView::mouseMoveEvent(QMouseEvent* e) {
  const QPointF pos = e->position();
  if (gesture_ != Gesture::kNone && !(e->buttons() & Qt::LeftButton)) end_gesture();  // a lost release
  if (gesture_ == Gesture::kSpring) {
    const Vec2 target = widget_to_world(pos);
    emit drag_moved(QPointF(target.x(), target.y()));
  } else if (gesture_ == Gesture::kPan) {
    const Vec2 delta = widget_to_world(pos) - widget_to_world(last_mouse_);
    if (follow_)
      pan_ -= delta;
    else
      fixed_centre_ -= delta;
    update();
    emit view_changed();
  } else {
    int segment;
    double fraction;
    setCursor(pick(pos, &segment, &fraction) ? Qt::OpenHandCursor : Qt::ArrowCursor);
  }
  last_mouse_ = pos;
}

void SceneView::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return;
  end_gesture();
}

void SceneView::end_gesture() {
  if (gesture_ == Gesture::kSpring) emit drag_finished();
  gesture_ = Gesture::kNone;
  setCursor(Qt::ArrowCursor);
}



void SceneView::mouseDoubleClickEvent(QMouseEvent* e) {
  int segment;
  double fraction;
  if (!pick(e->position(), &segment, &fraction)) reset_view();
}

void SceneView::wheelEvent(QWheelEvent* e) {
  // Zoom about the cursor: the world point under it stays under it.
  const Vec2 before = widget_to_world(e->position());
  const double factor = std::pow(1.15, e->angleDelta().y() / 120.0);
  zoom_ = std::clamp(zoom_ * factor, 0.1, 20.0);
  const Vec2 after = widget_to_world(e->position());
  if (follow_)
    pan_ += before - after;
  else
    fixed_centre_ += before - after;
  update();
  emit view_changed();
  e->accept();
}

}  // namespace walklab::widgets
