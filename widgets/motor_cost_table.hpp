#pragma once
// Where the live trial's cost goes, motor by motor: each motor role's share of the torque budget
// Ct (paper eq. 4), its positive work W⁺ (the numerator of Cmt, §3.3), its net work, and the
// torque its joint limit carried for free (SPEC §1.4). The question a user tuning weights by hand
// asks: which joint spends the budget? A view of trial::TrialResult; GUI thread.
#include <QWidget>

#include "analysis/transitions.hpp"
#include "trial/trial2d.hpp"

class QLabel;
class QTableWidget;

namespace walklab::widgets {

class MotorCostTable : public QWidget {
  Q_OBJECT

 public:
  enum Column { kTorqueCost, kShare, kPositiveWork, kNetWork, kLimitTorque, kColumns };

  explicit MotorCostTable(QWidget* parent = nullptr);

  /// Shows a trial's costs so far: one row per motor (result.motors.roles) and the totals.
  void show_result(const trial::TrialResult& result);
  /// The step-to-step transitions so far (analysis/transitions.hpp): the trailing ankle's push-off
  /// before and after each heel strike, the strike's loss, and the simplest walker's cost for the
  /// same steps. Hidden when there are none (the 3D walker, the first steps).
  void show_transitions(const analysis::TransitionSummary& transitions);
  QString transitions_text() const;
  /// Where the motors' positive work went (trial::where_work_went), as shares of it: "" before
  /// any was done.
  QString work_destination_text() const;

  /// The number in a cell as shown (rows: the motor roles, then the totals), for tests.
  double value(int row, Column column) const;
  int rows() const;
  QString summary() const;

 signals:
  /// A line under the table came (the first steps show the transitions and where the work
  /// went): the page is taller, and a page that borrowed height borrows anew.
  void lines_changed();

 private:
  void show_line(QLabel* line, bool shown);
  QTableWidget* table_;
  QLabel* summary_;
  QLabel* transitions_;
  QLabel* work_destination_;
  int roles_ = -1;
};

}  // namespace walklab::widgets
