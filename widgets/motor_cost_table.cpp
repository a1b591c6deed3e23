#include "widgets/motor_cost_table.hpp"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace walklab::widgets {
namespace {
// "stance_hip" -> "stance hip"
QString role_label(int role) {
  return QString::fromLatin1(trial::kMotorRoleNames[role]).replace(QLatin1Char('_'), QLatin1Char(' '));
}
}  // namespace

MotorCostTable::MotorCostTable(QWidget* parent) : QWidget(parent) {
  table_ = new QTableWidget(0, kColumns, this);
  table_->setHorizontalHeaderLabels(
      {tr("Ct [N m s]"), tr("of Ct"), tr("W⁺ [J]"), tr("net work [J]"), tr("limit [N m s]")});
  table_->horizontalHeaderItem(kTorqueCost)->setToolTip(tr("∫|τ| dt: the motor's share of the torque budget (paper eq. 4)"));
  table_->horizontalHeaderItem(kPositiveWork)->setToolTip(tr("∫ max(0, τ φ̇) dt: what the motor adds to Cmt (§3.3)"));
  table_->horizontalHeaderItem(kNetWork)->setToolTip(tr("∫ τ φ̇ dt: below W⁺ when the motor also brakes"));
  table_->horizontalHeaderItem(kLimitTorque)->setToolTip(
      tr("∫|τ_limit| dt: what the joint's limit stop carried, in neither Ct nor Cmt (SPEC §1.4)"));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  // Rows of one line of text, no taller: the seven show whole under the scene.
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().lineSpacing() + 4);
  // Every row whole, the totals included, for either walker (the 3D one's seven motors): the
  // lines under the table give way first. Fixed once, so that the first result does not move
  // the layout under a running scene.
  table_->setMinimumHeight(table_->horizontalHeader()->sizeHint().height() +
                           (trial::kMotorRoles + 1) * table_->verticalHeader()->defaultSectionSize() +
                           2 * table_->frameWidth());
  summary_ = new QLabel(this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(table_);
  layout->addWidget(summary_);
  transitions_ = new QLabel(this);
  transitions_->setWordWrap(true);
  transitions_->setToolTip(
      tr("Each step from stance switch to stance switch (paper §2.4). A push-off just before the heel strike "
         "costs the simplest walking model (Kuo 2002) up to a quarter of one after it: v² tan²α / 2gs against "
         "v² sin²2α / 2gs, at this walker's speed v, step s and half inter-leg angle α. The strike's collision angle "
         "is the centre of mass's velocity against the perpendicular to the leg it lands on: 0 loses nothing, the "
         "simplest walker's ideal push-off meets it at α, a strike first at 2α."));
  transitions_->hide();
  // Wrapped lines under a table that takes the height: give them theirs.
  transitions_->setMinimumHeight(2 * transitions_->fontMetrics().lineSpacing());
  layout->addWidget(transitions_);
  work_destination_ = new QLabel(this);
  work_destination_->setWordWrap(true);
  work_destination_->setToolTip(
      tr("What the motors put in, W⁺, is lost again in walking: in the ground's heel and toe spring-dampers (mostly "
         "as a foot lands; 'tangential' is the part the stick spring-damper and friction took, along the ground), in the motors' own "
         "negative work, in the joint-limit stops; the rest is the walker's energy (the start from rest, the "
         "terrain's climb)."));
  work_destination_->hide();
  work_destination_->setMinimumHeight(2 * work_destination_->fontMetrics().lineSpacing());
  layout->addWidget(work_destination_);
  layout->addStretch(1);  // spare height under the lines, not as empty rows in the table
}

void MotorCostTable::show_line(QLabel* line, bool shown) {
  if (line->isHidden() != shown) return;  // as it was
  line->setVisible(shown);
  // Only a line that comes: one that goes at a restart leaves the page its height, so that the
  // split does not move twice a trial.
  if (shown) emit lines_changed();
}

void MotorCostTable::show_transitions(const analysis::TransitionSummary& t) {
  show_line(transitions_, t.steps > 0);
  if (t.steps == 0) return;
  constexpr double kDegrees = 180.0 / 3.14159265358979323846;
  transitions_->setText(tr("%1 · stance ankle W⁺ %2 J before the strike, %3 J after · ground %4 J in double support · "
                           "strikes meet the leg at %7° (α %8°) · "
                           "the simplest walker at this step: Cmt %5 (push-off before) to %6 (after) at the mean "
                           "speed, %9 to %10 at the strike's %11 m/s")
                            .arg(t.steps == 1 ? tr("1 whole step") : tr("%1 whole steps").arg(t.steps))
                            .arg(t.stance_ankle_work_before_strike, 0, 'f', 1)
                            .arg(t.stance_ankle_work_after_strike, 0, 'f', 1)
                            .arg(t.ground_work_double_support, 0, 'f', 1)
                            .arg(t.simplest.pre_emptive_push_off, 0, 'f', 3)
                            .arg(t.simplest.heel_strike_first, 0, 'f', 3)
                            .arg(t.collision_angle * kDegrees, 0, 'f', 0)
                            .arg(t.half_inter_leg_angle * kDegrees, 0, 'f', 0)
                            .arg(t.simplest_at_strike.pre_emptive_push_off, 0, 'f', 3)
                            .arg(t.simplest_at_strike.heel_strike_first, 0, 'f', 3)
                            .arg(t.com_speed_at_strike, 0, 'f', 2));
}

QString MotorCostTable::transitions_text() const { return transitions_->isHidden() ? QString() : transitions_->text(); }

QString MotorCostTable::work_destination_text() const {
  return work_destination_->isHidden() ? QString() : work_destination_->text();
}

void MotorCostTable::show_result(const trial::TrialResult& r) {
  const trial::MotorCosts& m = r.motors;
  if (m.roles != roles_) {  // a new walker: its motors' rows, then the totals
    roles_ = m.roles;
    table_->setRowCount(roles_ + 1);
    QStringList labels;
    for (int role = 0; role < roles_; ++role) labels << role_label(role);
    labels << tr("all motors");
    table_->setVerticalHeaderLabels(labels);
    for (int row = 0; row <= roles_; ++row)
      for (int c = 0; c < kColumns; ++c) {
        auto* item = new QTableWidgetItem;
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(row, c, item);
      }
    // As tall as its rows, no taller: a short tab scrolls the table, a tall one leaves the
    // spare height to the wrapped lines under it.
    table_->resizeRowsToContents();
    int rows_height = table_->horizontalHeader()->sizeHint().height() + 2 * table_->frameWidth();
    for (int row = 0; row <= roles_; ++row) rows_height += table_->rowHeight(row);
    table_->setMaximumHeight(rows_height);
  }
  // Shares of the motors' own ∫|τ| dt: the trial's budget may count more (the limits with
  // --limits-in-ct) or something else (joules with --work-budget).
  double torque = 0.0, positive = 0.0, net = 0.0, limit = 0.0;
  for (int role = 0; role < roles_; ++role) {
    torque += m.torque_cost[role];
    positive += m.positive_work[role];
    net += m.net_work[role];
    limit += m.limit_torque_cost[role];
  }
  auto fill = [this, torque](int row, double t, double p, double n, double l) {
    const double share = torque > 0.0 ? 100.0 * t / torque : 0.0;
    table_->item(row, kTorqueCost)->setText(QString::number(t, 'f', 1));
    table_->item(row, kShare)->setText(QStringLiteral("%1 %").arg(share, 0, 'f', 0));
    table_->item(row, kPositiveWork)->setText(QString::number(p, 'f', 1));
    table_->item(row, kNetWork)->setText(QString::number(n, 'f', 1));
    table_->item(row, kLimitTorque)->setText(QString::number(l, 'f', 1));
  };
  for (int role = 0; role < roles_; ++role)
    fill(role, m.torque_cost[role], m.positive_work[role], m.net_work[role], m.limit_torque_cost[role]);
  fill(roles_, torque, positive, net, limit);
  summary_->setText(r.distance >= trial::kMinCostOfTransportDistance ? tr("%1 m walked · Cmt %2 · W⁺ %3 J a metre")
                                           .arg(r.distance, 0, 'f', 2)
                                           .arg(r.cmt, 0, 'f', 3)
                                           .arg(positive / r.distance, 0, 'f', 0)
                                     : tr("nothing walked yet"));

  const trial::WorkDestination w = trial::where_work_went(r);
  show_line(work_destination_, w.positive > 0.0);
  if (w.positive <= 0.0) return;
  const auto percent = [&w](double joules) { return QString::number(100.0 * joules / w.positive, 'f', 0); };
  // The 3D walker's trial measures its contact spheres elsewhere: its ground stays in the rest.
  const bool ground = w.ground_heels + w.ground_toes != 0.0;
  work_destination_->setText(
      tr("Where W⁺ went: ") +
      (ground ? tr("ground %1 % (heels %2 %, toes %3 %; %4 % tangential) · ")
                    .arg(percent(w.ground_heels + w.ground_toes), percent(w.ground_heels), percent(w.ground_toes),
                         percent(w.ground_tangential))
              : QString()) +
      tr("motors braking %1 % · limit stops %2 % · the rest %3 %")
          .arg(percent(w.motors_braking), percent(w.limits), percent(w.rest())) +
      (ground ? tr(" (the walker's energy)") : tr(" (the ground, the passive ankle joints, the walker's energy)")));
}

double MotorCostTable::value(int row, Column column) const {
  const QTableWidgetItem* item = table_->item(row, column);
  return item ? item->text().section(QLatin1Char(' '), 0, 0).toDouble() : 0.0;
}

int MotorCostTable::rows() const { return table_->rowCount(); }

QString MotorCostTable::summary() const { return summary_->text(); }

}  // namespace walklab::widgets
