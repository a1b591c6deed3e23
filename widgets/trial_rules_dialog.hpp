#pragma once
// Simulation → Trial rules…: the live 2D trial's budget (the paper's for the topology, a torque
// budget of the user's size, or a work budget in joules, paper §4's variant) and the experiments
// that are not the paper's rule (joint limits in the budget, flights tolerated, a collision-angle
// limit; trial::TrialConfig). So that the desktop walks a walker under the rules it was evolved
// with (fil-work.json: 3000 J of work). GUI thread only.
#include <QDialog>

#include "trial/trial2d.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace walklab::widgets {

class TrialRulesDialog : public QDialog {
  Q_OBJECT

 public:
  enum Budget { kPapers, kTorque, kWork, kPositiveWork, kPooledPositiveWork };

  explicit TrialRulesDialog(QWidget* parent = nullptr);

  /// Shows `rules`; `papers_budget` [N m s] is the controller's topology's (§2.7.3).
  void set_rules(const trial::TrialRules& rules, double papers_budget);
  trial::TrialRules rules() const;

  // The controls, for tests.
  QComboBox* budget_kind() const { return kind_; }
  QDoubleSpinBox* budget() const { return budget_; }
  QLabel* unit() const { return unit_; }  ///< "J" or "N m s", by the kind shown
  QCheckBox* limits_in_budget() const { return limits_; }
  QDoubleSpinBox* flight_tolerance() const { return flight_; }
  QDoubleSpinBox* max_collision_angle() const { return collision_; }  ///< degrees; 90: off

 private:
  void show_kind();     ///< the size's state and unit for the kind shown
  void kind_changed();  ///< the user picked another kind

  QComboBox* kind_;
  QDoubleSpinBox* budget_;
  QLabel* unit_;
  QCheckBox* limits_;
  QDoubleSpinBox* flight_;
  QDoubleSpinBox* collision_;
  double papers_budget_ = 1000.0;
};

}  // namespace walklab::widgets
