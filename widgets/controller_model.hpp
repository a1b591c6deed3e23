#pragma once
// The GUI thread's copy of the live controller, with undo and redo. The connection matrix, the
// PD tuner and the network diagram are views of it; every edit is one undo step and is handed
// on (signal `edited`) for the simulation thread to take at once. GUI thread only.
#include <QObject>
#include <QString>
#include <QUndoStack>

#include "control/biped2d_inputs.hpp"
#include "control/controller.hpp"

namespace walklab::widgets {

class ControllerModel : public QObject {
  Q_OBJECT

 public:
  explicit ControllerModel(QObject* parent = nullptr);

  const control::Controller& controller() const { return controller_; }
  QUndoStack* undo_stack() { return &undo_; }

  /// A walking weight. `merge` joins it with the previous edit of the same cell into one undo
  /// step (a wheel turn or a drag is one step, not a hundred).
  /// `initiation`: the initiation weight W_init rather than the walking one.
  void set_weight(int network, int input, double value, bool merge = false, bool initiation = false);
  /// Prunes or restores a link. Local and bias links are not prunable: asking does nothing and
  /// returns false.
  bool set_link(int network, int input, bool connected);
  bool toggle_link(int network, int input);
  /// A torque-mode network's local weights as the PD controller `gains` (physical units).
  void set_pd(int network, const control::biped2d_inputs::PdGains& gains);
  /// An angle-mode network's (the 3D walker's) PD gains and the bias weight, the constant part
  /// of its desired angle [rad]; its other weights stay.
  void set_angle_pd(int network, double kp, double kd, double bias);
  /// A whole new controller (file, adopted evolution result) as one undoable step.
  void replace(const control::Controller& controller, const QString& label);
  /// Takes the controller without an undo step and without `edited` (the initial controller).
  void reset(const control::Controller& controller);

  /// Gives the controller a new name and provenance (a file saved from it), without an undo step
  /// and without `edited`: the walker is the same.
  void set_identity(const std::string& name, const control::Provenance& provenance);

  /// Applies a state from the undo stack (used by the undo commands).
  void apply(const control::Controller& controller);

 signals:
  /// The controller changed (an edit, an undo, a replacement): views redraw.
  void changed();
  /// A new edit went onto the undo stack (or merged into its newest): what lay above the
  /// stack's index before it is gone.
  void pushed();
  /// The user changed the controller: the simulation should take it.
  void edited(const walklab::control::Controller& controller);

 private:
  void push(control::Controller after, const QString& label, int merge_key, bool joins);

  control::Controller controller_;
  QUndoStack undo_;
};

}  // namespace walklab::widgets
