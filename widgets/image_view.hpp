#pragma once
// A widget that shows a scene drawn by engine/render into a cv::Mat: the image the size of the
// widget in device pixels, wrapped in a QImage without a copy (DESIGN.md § Facts) and painted.
// SceneView (2D) and SceneView3D draw into it; they keep their scene, camera and gestures.
// GUI thread only.
#include <QImage>
#include <QWidget>
#include <opencv2/core.hpp>

class QPainter;

namespace walklab::widgets {

class ImageView : public QWidget {
  Q_OBJECT

 public:
  /// True once a scene was shown; until then the view paints the window colour.
  bool has_scene() const { return has_scene_; }
  /// Draws the current scene into a new image of `size` (video frames, tests, stills).
  cv::Mat render_frame(cv::Size size) const;
  /// The last frame shown, in device pixels (tests).
  QImage frame() const;

  QSize sizeHint() const override { return {960, 560}; }

 protected:
  explicit ImageView(QWidget* parent);

  /// Draws the scene into `image` (BGR, allocated), with the camera for its size.
  virtual void draw(cv::Mat& image) const = 0;
  /// Paints over the drawn image, in widget coordinates (the 2D view's mouse spring).
  virtual void paint_over(QPainter&) {}
  /// The mouse is gone without a button release (the window deactivated, the view hidden): a
  /// drag in progress ends, so that a spring does not stay on the walker.
  virtual void mouse_lost() {}
  /// A new scene to show: redraws at the next paint.
  void scene_changed();
  /// The widget's size in device pixels, at least 1 x 1.
  cv::Size device_size() const;

  void paintEvent(QPaintEvent*) override;
  void changeEvent(QEvent*) override;  ///< deactivation: mouse_lost()
  void hideEvent(QHideEvent*) override;  ///< mouse_lost()

 private:
  bool has_scene_ = false;
  cv::Mat frame_;  // must outlive the QImage that wraps it during a paint
};

}  // namespace walklab::widgets
