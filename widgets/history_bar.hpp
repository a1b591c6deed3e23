#pragma once
// The recorded history under the scene (issue 6): a slider to scrub back through the trial
// (the simulation pauses and shows the recorded moment), "Live" to return to the running trial,
// and "Branch here" to continue from the moment shown with the weights as they are now.
// A view: it emits requests; show_state() reflects the simulation. GUI thread only.
#include <QWidget>
#include <cstddef>

class QLabel;
class QPushButton;
class QSlider;

namespace walklab::widgets {

class HistoryBar : public QWidget {
  Q_OBJECT

 public:
  explicit HistoryBar(QWidget* parent = nullptr);
  static constexpr int kSliderLeast = 120;  ///< [px] the slider's least width

  /// `size` samples recorded every `interval` [s]; `viewing` the one shown or -1 when live.
  void show_state(std::size_t size, long long viewing, double interval, double live_time);
  QSlider* slider() const { return slider_; }
  QPushButton* live_button() const { return live_; }
  QPushButton* branch_button() const { return branch_; }

 signals:
  void seek_requested(std::size_t index);
  void live_requested();
  void branch_requested(std::size_t index);

 private:
  QSlider* slider_;
  QLabel* label_;
  QPushButton* live_;
  QPushButton* branch_;
  long long viewing_ = -1;
};

}  // namespace walklab::widgets
