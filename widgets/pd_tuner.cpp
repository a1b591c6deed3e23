#include "widgets/pd_tuner.hpp"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QResizeEvent>
#include <QSignalBlocker>
#include <cmath>

#include "control/biped2d_inputs.hpp"
#include "widgets/controller_model.hpp"
#include "widgets/link_labels.hpp"

namespace walklab::widgets {

namespace inputs = control::biped2d_inputs;

PdTuner::PdTuner(ControllerModel* model, QWidget* parent)
    : QWidget(parent), model_(model), wheel_(new WheelTurns(this)) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(4, 4, 4, 4);
  grid->setHorizontalSpacing(6);  // the tab fits a 1024 px screen's side panel
  grid->setVerticalSpacing(2);  // the 3D walker's seven rows and note fit a 1280×720 screen's side panel
  const QStringList headers = {tr("network"), tr("kp [N m/rad]"), tr("kd [N m s/rad]"),
                               tr("set point [rad]")};
  for (int c = 0; c < headers.size(); ++c) {
    auto* h = new QLabel(QStringLiteral("<b>%1</b>").arg(headers[c]), this);
    grid->addWidget(h, 0, c, c == 0 ? Qt::AlignLeft : Qt::AlignHCenter);
  }
  for (int n = 0; n < control::kMaxNetworks; ++n) {
    names_[n] = new QLabel(this);
    grid->addWidget(names_[n], n + 1, 0);
    for (int f = 0; f < 3; ++f) {
      auto* box = new QDoubleSpinBox(this);
      box->setKeyboardTracking(false);  // a typed value applies on Enter, not at every digit
      box->setAccelerated(true);
      if (f == kSetPoint) {
        // Wider than a joint's range: an evolved set point far outside it shows as it is (greyed).
        // (999.999, not 1000: a digit fewer keeps the column narrow enough for a 1024 px screen.)
        box->setRange(-999.999, 999.999);
        box->setDecimals(3);
        box->setSingleStep(0.01);
      } else {
        box->setDecimals(f == kKp ? 1 : 2);
        const double largest = f == kKp ? 99999.9 : 99999.99;  // 1e5 less a last digit, as above
        box->setRange(-largest, largest);
        // A step of about a tenth of the gain's size, not a fixed 10 or 1 that would take a
        // swing knee's kp of 3 to 13.
        box->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
      }
      grid->addWidget(box, n + 1, f + 1);
      box->installEventFilter(wheel_);
      boxes_[n][f] = box;
      connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
              [this, n, f] { on_edited(n, static_cast<Field>(f)); });
    }
  }
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  note_->setStyleSheet(QStringLiteral("color: #5f5f5f;"));  // a help line, but readable (7:1 on white)
  grid->addWidget(note_, control::kMaxNetworks + 1, 0, 1, 4);
  grid->setRowStretch(control::kMaxNetworks + 2, 1);
  connect(model_, &ControllerModel::changed, this, &PdTuner::refresh);
  refresh();
}

int PdTuner::width_to_wrap_at() const {
  // A tab not yet shown has not been given its width: it will have its stack's.
  return isVisible() || !parentWidget() ? width() : parentWidget()->contentsRect().width();
}

QSize PdTuner::minimumSizeHint() const {
  const QSize least = layout()->minimumSize();
  return {least.width(), std::max(least.height(), layout()->totalHeightForWidth(std::max(least.width(), width_to_wrap_at())))};
}

QSize PdTuner::sizeHint() const {
  const QSize preferred = layout()->sizeHint();
  return {preferred.width(), std::max(preferred.height(), layout()->totalHeightForWidth(std::max(preferred.width(), width_to_wrap_at())))};
}

void PdTuner::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  // The note's lines, and so the least height, follow the width; the height follows nothing.
  if (e->size().width() != e->oldSize().width()) updateGeometry();
}

void PdTuner::show_initiation(bool initiation) {
  if (initiation_ == initiation) return;
  initiation_ = initiation;
  parked_set_point_.fill(std::nullopt);  // parked for the other weight set
  refresh();
}

void PdTuner::refresh() {
  const control::Controller& c = model_->controller();
  const bool torque_mode = c.output == control::OutputMode::kTorque;
  for (int n = 0; n < control::kMaxNetworks; ++n) {
    const bool shown = n < c.network_count;
    names_[n]->setVisible(shown);
    for (QDoubleSpinBox* box : boxes_[n]) box->setVisible(shown);
    if (!shown) continue;
    if (torque_mode && inputs::pd_gains(c, n, !initiation_).kp != 0.0) parked_set_point_[n].reset();
    names_[n]->setText(QStringLiteral("%1 %2").arg(n + 1).arg(readable_name(c.network_names[n])));
    const control::Network& net = c.networks[n];
    const control::Weights& shown_weights = initiation_ ? net.init : net.walk;
    const inputs::PdGains g = torque_mode ? inputs::pd_gains(c, n, !initiation_)
                                          : inputs::PdGains{net.kp, net.kd, shown_weights[c.bias_input()]};
    const double values[3] = {g.kp, g.kd, g.set_point};
    for (int f = 0; f < 3; ++f) {
      const QSignalBlocker block(boxes_[n][f]);
      // The 3D walker's gains are tens of N m/rad, not hundreds: finer steps there.
      if (f == kKp) boxes_[n][f]->setDecimals(torque_mode ? 1 : 2);
      if (f == kKd) boxes_[n][f]->setDecimals(torque_mode ? 2 : 3);
      boxes_[n][f]->setValue(values[f]);
    }
    // A network whose kp is not positive, or whose set point lies far outside the joint's range
    // (more than half its width), holds no angle: its local weights are a constant torque plus
    // a spring the wrong way or too weak to matter. The set point is greyed and the tooltip says
    // so. A set point a little past a stop is meaningful: the stance knee presses on its
    // hyperextension stop that way (SPEC §1.4).
    const double lo = c.normalisation.scaled[net.local_angle] ? c.normalisation.min[net.local_angle] : -M_PI;
    const double hi = c.normalisation.scaled[net.local_angle] ? c.normalisation.max[net.local_angle] : M_PI;
    const double slack = 0.5 * (hi - lo);
    const bool holds = g.kp > 0.0 && g.set_point >= lo - slack && g.set_point <= hi + slack;
    boxes_[n][kSetPoint]->setStyleSheet(holds ? QString() : QStringLiteral("color: #8a8a8a;"));
    // With kp 0 there is no set point to type (torque mode): the box waits for a gain.
    boxes_[n][kSetPoint]->setEnabled(!torque_mode || g.kp != 0.0);
    if (holds)
      boxes_[n][kSetPoint]->setToolTip(
          tr("%1° ").arg(g.set_point * 180.0 / M_PI, 0, 'f', 1) +
          (torque_mode ? tr("(knee flexion negative, ankle toes-up positive, lean forward positive)")
                       : tr("(the bias weight: the desired angle's constant part)")));
    else
      boxes_[n][kSetPoint]->setToolTip(
          tr("No set point to speak of: kp is %1 and the set point %2 rad, %3 the joint's range "
             "[%4, %5] rad. These local links act as a torque of %6 N m at φ = 0 that %7 as φ grows.")
              .arg(g.kp, 0, 'f', 1)
              .arg(g.set_point, 0, 'f', 2)
              .arg(g.set_point >= lo && g.set_point <= hi ? tr("within") : tr("far outside"))
              .arg(lo, 0, 'f', 2)
              .arg(hi, 0, 'f', 2)
              .arg(g.kp * g.set_point, 0, 'f', 1)
              .arg(g.kp > 0.0 ? tr("falls") : tr("grows")));
  }
  const QString which = initiation_ ? tr("<b>Initiation weights W_init</b>, which the walker blends from over "
                                        "its first t_init seconds (eq. 3). ")
                                     : QString();
  note_->setText(which + (torque_mode
                     ? tr("Each network's local angle, rate and bias weights as a PD controller "
                          "τ = kp (set point − φ) − kd φ′ (φ′ the rate). Other links are left as they are.")
                     : tr("Desired angles (paper §2.5.3): τ = kp (φd − φ) − kd φ′, φd = the bias weight "
                          "(set point) + the other links; kp, kd evolved.")));
}

void PdTuner::on_edited(int n, Field field) {
  // Only the edited field changes: the others keep their exact values, not the rounded display.
  const control::Controller& c = model_->controller();
  const double v = boxes_[n][field]->value();
  const bool torque_mode = c.output == control::OutputMode::kTorque;
  // A torque-mode kp of 0 holds no set point (the weights cannot keep one): the tuner parks
  // the set point it had and gives it back when kp is set again, so that typing 0 on the way
  // to another gain loses nothing.
  std::optional<double> set_point;
  if (torque_mode && field == kKp) {
    const inputs::PdGains now = inputs::pd_gains(c, n, !initiation_);
    if (v == 0.0 && now.kp != 0.0) parked_set_point_[n] = now.set_point;
    // Given back only to the walker it was parked from, with nothing edited since.
    if (v != 0.0 && now.kp == 0.0 && parked_set_point_[n] && parked_at_ == model_->undo_stack()->index())
      set_point = parked_set_point_[n];
  }
  // Wheel notches on one field within a second of each other (a wheel turned) are one undo step.
  const int key = kMergeKeyBase + n * 3 + field;
  const bool wheel = wheel_->turning();
  const bool joins = wheel && key == last_key_ && last_edit_.isValid() && last_edit_.elapsed() < 1000;
  last_key_ = wheel ? key : -1;
  last_edit_.start();
  model_->edit_pd(
      n,
      [field, v, set_point](inputs::PdGains& g) {
        (field == kKp ? g.kp : field == kKd ? g.kd : g.set_point) = v;
        if (set_point) g.set_point = *set_point;
      },
      initiation_, key, joins);
  if (torque_mode && field == kKp && v == 0.0) parked_at_ = model_->undo_stack()->index();
}

}  // namespace walklab::widgets
