#pragma once
// The GUI thread's copy of the live controller, with undo and redo. The connection matrix, the
// PD tuner and the network diagram are views of it; every edit is one undo step and is handed
// on (signal `edited`) for the simulation thread to take at once. GUI thread only.
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <functional>
#include <optional>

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
  /// Edits a network's PD controller in physical units: `edit` changes the gains (kp, kd, set
  /// point) of the weights shown, the walking ones or with `initiation` W_init (eq. 3), and,
  /// while the walker has no initiation (t_init 0: every 3D walker), the other set's own gains
  /// too, so that unused W_init keeps up with W_walk and each set only moves in what was edited.
  /// Torque mode: the local angle, rate and bias weights (biped2d_inputs::set_pd_weights); angle
  /// mode: the network's own kp and kd, which both sets share, and the bias weight (the set
  /// point). A walking kp > 0 set in torque mode also becomes the network's mutation scale g_n,
  /// as `walklab controller from-pd` sets it (SPEC §6: g_n is the network's starting kp, so that
  /// evolution from a hand-tuned walker mutates its set points by about σ0 rad). Consecutive
  /// edits with one `merge_key` >= 0 and `joins` are one undo step (a wheel turned on a field).
  void edit_pd(int network, const std::function<void(control::biped2d_inputs::PdGains&)>& edit,
               bool initiation = false, int merge_key = -1, bool joins = false);
  /// The gait initiation time t_init [s], 0 to 2 (eq. 3). Wheel notches (`wheel`) less than a
  /// second apart with nothing between them (one wheel turn) are one undo step.
  void set_t_init(double seconds, bool wheel = false);
  /// A whole new controller (file, adopted evolution result) as one undoable step.
  void replace(const control::Controller& controller, const QString& label);
  /// Takes the controller without an undo step and without `edited` (the initial controller).
  void reset(const control::Controller& controller);

  /// Gives the controller a new name and provenance (a file saved from it), without an undo step
  /// and without `edited`: the walker is the same.
  void set_identity(const std::string& name, const control::Provenance& provenance);

  /// Applies a state from the undo stack (used by the undo commands); `replaced`: a step of
  /// replace(), done, undone or redone.
  void apply(const control::Controller& controller, bool replaced = false);

  /// Another walker to hold this one's links against, `name` its file: a SIL against the FIL it
  /// was pruned from, a hand-pruned walker against its source. The views mark the links only one
  /// of the two keeps. Not part of the walker: no undo step, nothing sent to the simulation.
  void set_comparison(const control::Controller& other, const QString& name);
  void clear_comparison();
  /// The walker compared with, while it compares link by link with the one shown
  /// (control::why_not_comparable: opening a 3D walker suspends a 2D comparison), else null.
  const control::Controller* comparison() const;
  /// The file compared with, while set_comparison holds one (even if it is suspended).
  const QString& comparison_name() const { return comparison_name_; }

 signals:
  /// The controller changed (an edit, an undo, a replacement): views redraw.
  void changed();
  /// A new edit went onto the undo stack (or merged into its newest): what lay above the
  /// stack's index before it is gone.
  void pushed();
  /// The user changed the controller: the simulation should take it.
  void edited(const walklab::control::Controller& controller);
  /// set_comparison or clear_comparison: views redraw.
  void comparison_changed();
  /// One walker took another's place (replace(), or its undo or redo), after `edited`: the
  /// window starts it a trial of its own.
  void walker_replaced();

 private:
  void push(control::Controller after, const QString& label, int merge_key, bool joins, bool replaces = false);

  control::Controller controller_;
  QUndoStack undo_;
  std::optional<control::Controller> comparison_;
  QString comparison_name_;
  int t_init_edit_index_ = -1;  ///< the history's index after the newest t_init change
  QElapsedTimer t_init_clock_;  ///< since it
};

}  // namespace walklab::widgets
