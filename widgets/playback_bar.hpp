#pragma once
// Playback controls (issue 6): run/pause, single step, speed from 0.1× to as fast as the machine
// can, reset, and a new terrain from a seed and a roughness. A view: it emits what the user asks
// for and shows what the simulation reports (show_state). GUI thread only.
#include <QElapsedTimer>
#include <QWidget>
#include <optional>
#include <cstdint>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace walklab::widgets {

class SeedField;

class PlaybackBar : public QWidget {
  Q_OBJECT

 public:
  explicit PlaybackBar(QWidget* parent = nullptr);

  /// Reflects the simulation: paused or running, the terrain it walks on.
  /// `ended`: the trial is over and waits (no restart when it ends): the Run/Pause button becomes
  /// Restart, which asks for a reset, since pausing a trial that has ended does nothing.
  void show_state(bool paused, std::uint64_t seed, double roughness, bool ended = false);
  std::uint64_t seed() const;
  double roughness() const;
  /// The label beside the slider shows roughness() times `factor`, as "r = ..." when the factor
  /// is not 1 (the 3D walker's terrain scale r is 0.01 times the slider).
  void set_roughness_label_factor(double factor);
  /// The speed factor chosen; <= 0 = as fast as possible.
  double speed() const;

  QToolButton* run_button() const { return run_; }
  QToolButton* step_button() const { return step_; }
  QToolButton* reset_button() const { return reset_; }
  QToolButton* new_terrain_button() const { return new_terrain_; }
  QComboBox* speed_box() const { return speed_; }
  SeedField* seed_box() const { return seed_; }
  QSlider* roughness_slider() const { return roughness_; }
  QLabel* roughness_label() const { return roughness_label_; }
  /// Under the width its labels need, the bar drops the buttons' words (their icons and
  /// tooltips stay) and shortens its labels, so that a window fits a 1024 px screen.
  bool compact() const { return compact_; }
  QSize minimumSizeHint() const override;

 signals:
  void pause_requested(bool paused);
  /// One frame: 10 ms of simulated time.
  void step_requested();
  void speed_requested(double factor);
  void reset_requested();
  void new_terrain_requested(std::uint64_t seed, double roughness);
  void auto_restart_requested(bool enabled);

 private:
  QToolButton* run_ = nullptr;
  QToolButton* step_ = nullptr;
  QToolButton* reset_ = nullptr;
  QComboBox* speed_ = nullptr;
  SeedField* seed_ = nullptr;
  QToolButton* dice_ = nullptr;
  QSlider* roughness_ = nullptr;
  QLabel* roughness_label_ = nullptr;
  double roughness_label_factor_ = 1.0;
  void show_roughness();
  QToolButton* new_terrain_ = nullptr;
  QCheckBox* auto_restart_ = nullptr;
  bool paused_ = false;
  bool ended_ = false;
  std::uint64_t shown_seed_ = 1;
  /// The roughness tick asked for last, until a snapshot shows it (or a second has passed): a
  /// snapshot from before the new terrain does not move the slider back meanwhile.
  std::optional<int> asked_tick_;
  QElapsedTimer asked_clock_;
  /// Asks for a new terrain of the seed and roughness shown (a seed being typed taken as it is).
  void request_terrain();

  QLabel* seed_label_ = nullptr;
  bool compact_ = false;
  int run_width_ = 0;           ///< the Run button's width with its widest word
  int full_width_ = 0;          ///< the whole bar's, with every word
  QSize compact_minimum_;       ///< the whole bar's, compact
  bool remeasure_pending_ = false;
  void set_compact(bool compact);
  /// Measures both layouts (again after a change of font or style).
  void measure();

 protected:
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;
};

}  // namespace walklab::widgets
