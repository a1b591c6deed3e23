#include "widgets/trial_rules_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace walklab::widgets {
namespace {
constexpr double kDegrees = 180.0 / 3.14159265358979323846;
constexpr double kWorkBudgetDefault = 3000.0;  // [J] fil-work.json's
constexpr double kPositiveWorkBudgetDefault = 1000.0;  // [J] about 11 m of sil.json's W⁺
constexpr double kPooledPositiveWorkBudgetDefault = 800.0;  // [J] the pooled runs' (README, *A budget on pooled W⁺*)
bool counts_joules(int kind) {
  return kind == TrialRulesDialog::kWork || kind == TrialRulesDialog::kPositiveWork ||
         kind == TrialRulesDialog::kPooledPositiveWork;
}
}  // namespace

TrialRulesDialog::TrialRulesDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Trial rules"));
  kind_ = new QComboBox(this);
  kind_->addItems({tr("the paper's torque budget"), tr("a torque budget"), tr("a work budget (§4's variant)"),
                   tr("a positive-work budget (Cmt's W⁺)"), tr("a pooled positive-work budget (motors' powers summed)")});
  kind_->setToolTip(tr("The paper's: Ct = Σ∫|τ| dt of 3000 N m s for LPD, 1000 for the others (§2.7.3). "
                       "A work budget counts Σ∫|τ φ̇| dt in joules instead; a positive-work budget only "
                       "Σ∫max(0, τ φ̇) dt, the W⁺ of the cost of transport; a pooled one ∫max(0, Σ τ φ̇) dt, as "
                       "if the motors shared one supply that takes back what a braking joint gives."));
  budget_ = new QDoubleSpinBox(this);
  budget_->setRange(1.0, 1e6);
  budget_->setDecimals(0);
  budget_->setSingleStep(100.0);
  unit_ = new QLabel(this);
  auto* budget_row = new QHBoxLayout;
  budget_row->addWidget(budget_, 1);
  budget_row->addWidget(unit_);
  limits_ = new QCheckBox(tr("joint-limit torques count in the budget"), this);
  flight_ = new QDoubleSpinBox(this);
  flight_->setRange(0.0, 1.0);
  flight_->setDecimals(3);
  flight_->setSingleStep(0.01);
  flight_->setSuffix(tr(" s"));
  flight_->setSpecialValueText(tr("none (the paper's: any flight is a fall)"));
  collision_ = new QDoubleSpinBox(this);
  collision_->setRange(0.0, 90.0);
  collision_->setDecimals(0);
  collision_->setSuffix(tr("°"));
  collision_->setToolTip(tr("A touchdown whose collision angle (the centre of mass's velocity against the perpendicular "
                            "to the leg it lands on) is steeper is a fall; 90°: no such rule (the paper's)."));
  auto* form = new QFormLayout;
  form->addRow(tr("Budget"), kind_);
  form->addRow(tr("Size"), budget_row);
  form->addRow(QString(), limits_);
  form->addRow(tr("Flights tolerated"), flight_);
  form->addRow(tr("Steepest strike"), collision_);
  auto* note = new QLabel(tr("Not the paper's rules, except the first budget: experiments (README, Step to step). "
                             "On OK the trial starts again under them, and every trial after it."), this);
  note->setWordWrap(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(note);
  layout->addWidget(buttons);
  connect(kind_, &QComboBox::currentIndexChanged, this, [this] { kind_changed(); });
  set_rules({}, papers_budget_);
}

void TrialRulesDialog::show_kind() {
  const int kind = kind_->currentIndex();
  budget_->setEnabled(kind != kPapers);
  unit_->setText(counts_joules(kind) ? tr("J") : tr("N m s"));
  if (kind == kPapers) budget_->setValue(papers_budget_);
}

void TrialRulesDialog::kind_changed() {
  show_kind();
  // A user turning to a work budget from the paper's torque budget gets fil-work.json's size.
  if (budget_->value() != papers_budget_) return;
  if (kind_->currentIndex() == kWork) budget_->setValue(kWorkBudgetDefault);
  if (kind_->currentIndex() == kPositiveWork) budget_->setValue(kPositiveWorkBudgetDefault);
  if (kind_->currentIndex() == kPooledPositiveWork) budget_->setValue(kPooledPositiveWorkBudgetDefault);
}

void TrialRulesDialog::set_rules(const trial::TrialRules& rules, double papers_budget) {
  papers_budget_ = papers_budget;
  const int kind = !rules.budget                                   ? kPapers
                   : rules.work_budget && rules.positive_work_only && rules.pooled_power ? kPooledPositiveWork
                   : rules.work_budget && rules.positive_work_only ? kPositiveWork
                   : rules.work_budget                             ? kWork
                                                                   : kTorque;
  {
    const QSignalBlocker quiet(kind_);  // shown as given, no default size
    kind_->setCurrentIndex(kind);
  }
  budget_->setValue(rules.budget.value_or(papers_budget));
  show_kind();
  limits_->setChecked(rules.limits_in_budget);
  flight_->setValue(rules.flight_tolerance);
  collision_->setValue(rules.max_collision_angle * kDegrees);
}

trial::TrialRules TrialRulesDialog::rules() const {
  trial::TrialRules r;
  const int kind = kind_->currentIndex();
  if (kind != kPapers) r.budget = budget_->value();
  r.work_budget = counts_joules(kind);
  r.positive_work_only = kind == kPositiveWork || kind == kPooledPositiveWork;
  r.pooled_power = kind == kPooledPositiveWork;
  r.limits_in_budget = limits_->isChecked();
  r.flight_tolerance = flight_->value();
  r.max_collision_angle = collision_->value() >= 90.0 ? trial::TrialConfig::kCollisionAngleOff : collision_->value() / kDegrees;
  return r;
}

}  // namespace walklab::widgets
