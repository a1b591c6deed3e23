#pragma once
// Hand tuning in physical units (issue 6): kp [N m/rad], kd [N m s/rad] and set point [rad] of
// each network's local PD controller, as the paper's LPD networks are (§2.7.3). In torque mode
// (the 2D walker) the values are those of the controller's local angle, local rate and bias
// weights (biped2d_inputs::pd_gains); in angle mode (the 3D walker, paper §2.5.3) they are the
// network's evolved P and D gains and its bias weight, the constant part of the desired angle.
// The tuner and the connection matrix always agree: both are views of one ControllerModel.
// GUI thread only.
#include <QElapsedTimer>
#include <QWidget>
#include <array>
#include <optional>

#include "control/controller.hpp"
#include "widgets/form_fields.hpp"

class QDoubleSpinBox;
class QLabel;

namespace walklab::widgets {

class ControllerModel;

class PdTuner : public QWidget {
  Q_OBJECT

 public:
  explicit PdTuner(ControllerModel* model, QWidget* parent = nullptr);

  enum Field { kKp = 0, kKd = 1, kSetPoint = 2 };
  /// The spin box of a network's field (tests).
  QDoubleSpinBox* spin_box(int network, Field field) const { return boxes_[network][field]; }

  /// Shows and edits the PD controllers of the initiation weights W_init the walker starts from
  /// (eq. 3) rather than the walking ones, as the matrix does when it shows them. In angle mode
  /// the gains kp and kd are the network's own, shared by both; the set point is the bias weight
  /// of the weights shown.
  void show_initiation(bool initiation);
  bool showing_initiation() const { return initiation_; }

  /// The note under the gains wraps, but the tuner does not say its height is the width's: a
  /// scroll area sizes a page of height-for-width widgets by their preferred heights, which
  /// scrolled the Controller page at 1280×720 with room to spare at its least heights. The
  /// tuner's least height has room for the note wrapped at the width it has instead (asked
  /// again when that width changes).
  bool hasHeightForWidth() const override { return false; }
  QSize minimumSizeHint() const override;
  QSize sizeHint() const override;

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  int width_to_wrap_at() const;
  void refresh();
  void on_edited(int network, Field field);

  ControllerModel* model_;
  std::array<std::array<QDoubleSpinBox*, 3>, control::kMaxNetworks> boxes_{};
  std::array<QLabel*, control::kMaxNetworks> names_{};
  QLabel* note_ = nullptr;
  bool initiation_ = false;
  /// The set point a network had when its kp was set to 0 (on_edited), given back with a new kp.
  std::array<std::optional<double>, control::kMaxNetworks> parked_set_point_{};
  int parked_at_ = -1;  ///< the history's index right after the kp-to-0 edit that parked it
  /// The newest wheel-made edit's field (kMergeKeyBase + network · 3 + field) and when: the
  /// notches of one wheel turn on one field are one undo step; a typed value is a step of its
  /// own. The keys lie above the matrix's cells' (network · inputs + input).
  static constexpr int kMergeKeyBase = 1 << 16;
  int last_key_ = -1;
  QElapsedTimer last_edit_;
  WheelTurns* wheel_ = nullptr;  ///< on every field: whether a change comes from a wheel notch
};

}  // namespace walklab::widgets
