#include "widgets/image_view.hpp"

#include <QEvent>
#include <QHideEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace walklab::widgets {

namespace {
// A BGR image as a QImage without a copy: `m` must outlive it.
QImage wrap(const cv::Mat& m) {
  return QImage(m.data, m.cols, m.rows, static_cast<qsizetype>(m.step), QImage::Format_BGR888);
}
}  // namespace

ImageView::ImageView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  // Every pixel is drawn: Qt need not clear the background first.
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  // 180 px still shows a walker whole (the camera fits its height), and lets the Evolution page
  // of a 1280 x 720 screen borrow what its longest lines need.
  setMinimumSize(320, 180);
}

void ImageView::scene_changed() {
  has_scene_ = true;
  update();
}

cv::Size ImageView::device_size() const {
  const double dpr = devicePixelRatioF();
  return {std::max(1, static_cast<int>(std::lround(width() * dpr))),
          std::max(1, static_cast<int>(std::lround(height() * dpr)))};
}

cv::Mat ImageView::render_frame(cv::Size size) const {
  cv::Mat image(size, CV_8UC3);
  draw(image);
  return image;
}

QImage ImageView::frame() const {
  if (frame_.empty()) return {};
  return wrap(frame_).copy();
}

void ImageView::changeEvent(QEvent* e) {
  if (e->type() == QEvent::ActivationChange && !isActiveWindow()) mouse_lost();
  QWidget::changeEvent(e);
}

void ImageView::hideEvent(QHideEvent* e) {
  mouse_lost();
  QWidget::hideEvent(e);
}

void ImageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  if (!has_scene_) {
    painter.fillRect(rect(), palette().window());
    return;
  }
  // Drawn at device resolution into a buffer kept between paints, shown without a copy.
  const cv::Size size = device_size();
  if (frame_.cols != size.width || frame_.rows != size.height) frame_.create(size, CV_8UC3);
  draw(frame_);
  QImage image = wrap(frame_);
  image.setDevicePixelRatio(devicePixelRatioF());
  painter.drawImage(QPointF(0, 0), image);
  paint_over(painter);
}

}  // namespace walklab::widgets
