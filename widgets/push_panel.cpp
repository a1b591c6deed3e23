#include "widgets/push_panel.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>

namespace walklab::widgets {

QString PushSpec::describe(bool three_d) const {
  const double magnitude = std::hypot(force_x, force_y);
  const double direction = std::atan2(force_y, force_x) * 180.0 / M_PI;
  const QString at = three_d                          ? QObject::tr("torso")
                     : segment == 2 && fraction > 0.01 ? QObject::tr("upper body")
                                                       : QObject::tr("hip");
  const QString trigger = trigger_leg < 0    ? QObject::tr("now")
                          : trigger_leg == 0 ? QObject::tr("right touchdown")
                                             : QObject::tr("left touchdown");
  const QString when = every_trial && trigger_leg < 0
                           ? QObject::tr("at %1 s of every trial").arg(delay, 0, 'f', 2)
                           : QObject::tr("%1 + %2 s").arg(trigger).arg(delay, 0, 'f', 2);
  const QString sideways =
      force_sideways == 0.0 || !three_d ? QString()
                            : QObject::tr(" and %1 N to the left").arg(force_sideways, 0, 'f', 0);
  return QObject::tr("%1 N at %2°%3 on the %4 for %5 s, %6")
      .arg(magnitude, 0, 'f', 0)
      .arg(direction, 0, 'f', 0)
      .arg(sideways)
      .arg(at)
      .arg(duration, 0, 'f', 2)
      .arg(when);
}

PushPanel::PushPanel(QWidget* parent) : QWidget(parent) {
  auto* column = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  // Fields at their own width: in a wide bottom dock a stretched spin box reads badly.
  form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
  magnitude_ = new QDoubleSpinBox(this);
  magnitude_->setRange(0, 5000);
  magnitude_->setSingleStep(50);
  magnitude_->setValue(300);
  magnitude_->setSuffix(QStringLiteral(" N"));
  magnitude_->setToolTip(tr("The push in the walker's plane, along Direction; on the 3D walker Sideways adds a "
                            "force across it, and the push drawn is the two together"));
  direction_ = new QDoubleSpinBox(this);
  direction_->setRange(-180, 180);
  direction_->setSingleStep(15);
  direction_->setValue(0);
  direction_->setSuffix(QStringLiteral("°"));
  direction_->setToolTip(tr("0° pushes forward, 180° backward, 90° up, -90° down"));
  duration_ = new QDoubleSpinBox(this);
  duration_->setRange(0.005, 5);
  duration_->setDecimals(3);
  duration_->setSingleStep(0.05);
  duration_->setValue(0.1);
  duration_->setSuffix(QStringLiteral(" s"));
  where_ = new QComboBox(this);
  where_->addItem(tr("upper body (centre of mass)"));
  where_->addItem(tr("hip"));
  when_ = new QComboBox(this);
  when_->setObjectName(QStringLiteral("push_when"));
  when_->addItem(tr("now"));
  when_->addItem(tr("at the right foot's next touchdown"));
  when_->addItem(tr("at the left foot's next touchdown"));
  when_->addItem(tr("at a time of every trial"));
  when_->setItemData(3, tr("This trial (if the time is still to come) and every new one, until Cancel"), Qt::ToolTipRole);
  delay_ = new QDoubleSpinBox(this);
  delay_->setRange(0, 5);
  delay_->setDecimals(3);
  delay_->setSingleStep(0.05);
  delay_->setSuffix(QStringLiteral(" s"));
  delay_->setToolTip(tr("After now or after the touchdown: a gait phase"));
  sideways_ = new QDoubleSpinBox(this);
  sideways_->setRange(-5000, 5000);
  sideways_->setSingleStep(25);
  sideways_->setValue(0);
  sideways_->setSuffix(QStringLiteral(" N"));
  sideways_->setToolTip(tr("3D walker only: a force to the walker's left (negative: right)"));
  sideways_->setEnabled(false);
  form->addRow(tr("Magnitude"), magnitude_);
  form->addRow(tr("Direction"), direction_);
  form->addRow(tr("Sideways"), sideways_);
  form->addRow(tr("Duration"), duration_);
  form->addRow(tr("At"), where_);
  form->addRow(tr("When"), when_);
  delay_label_ = new QLabel(tr("Delay"), this);
  form->addRow(delay_label_, delay_);
  column->addLayout(form);
  connect(when_, &QComboBox::currentIndexChanged, this, [this](int index) {
    const bool at_time = index == 3;
    // One field, two quantities: each mode keeps its own (a trial time of 2 s had become the
    // delay after a touchdown, and the push search refused it as "a delay of 2 s").
    if (at_time != at_time_shown_) {
      (at_time_shown_ ? at_time_ : gait_delay_) = delay_->value();
      at_time_shown_ = at_time;
      delay_->setMaximum(at_time ? 600.0 : 5.0);  // a trial time, or a gait phase's delay
      delay_->setValue(at_time ? at_time_ : gait_delay_);
    }
    delay_label_->setText(at_time ? tr("At time") : tr("Delay"));
    delay_->setToolTip(at_time ? tr("The trial's time [s] at which the push starts, in every trial")
                               : tr("After now or after the touchdown: a gait phase"));
  });

  auto* buttons = new QHBoxLayout;
  push_ = new QPushButton(tr("Push"), this);
  push_->setDefault(true);
  auto* keep = new QPushButton(tr("Keep"), this);
  keep->setToolTip(tr("Add this push to the list below"));
  auto* replay = new QPushButton(tr("Replay"), this);
  replay->setToolTip(tr("Apply the selected kept push again"));
  replay->setObjectName(QStringLiteral("replay"));
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setObjectName(QStringLiteral("cancel_pushes"));
  cancel_->setToolTip(tr("Cancel the pushes given: those still to come, acting, and of every trial"));
  cancel_->setEnabled(false);
  buttons->addWidget(push_);
  buttons->addWidget(keep);
  buttons->addWidget(replay);
  buttons->addWidget(cancel_);
  column->addLayout(buttons);
  given_ = new QLabel(this);
  given_->setObjectName(QStringLiteral("pushes_given"));
  given_->hide();
  column->addWidget(given_);
  connect(cancel_, &QPushButton::clicked, this, &PushPanel::cancel_requested);
  list_ = new QListWidget(this);
  list_->setToolTip(tr("Kept pushes: double click one to apply it"));
  fit_list_height();
  list_->installEventFilter(this);
  column->addWidget(new QLabel(tr("Kept pushes (Keep adds the push above)"), this));
  column->addWidget(list_);
  auto* file_row = new QHBoxLayout;
  auto* save = new QPushButton(tr("Save list…"), this);
  save->setObjectName(QStringLiteral("save_list"));
  auto* load = new QPushButton(tr("Load list…"), this);
  file_row->addWidget(save);
  file_row->addWidget(load);
  file_row->addStretch(1);
  column->addLayout(file_row);
  connect(save, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save pushes"), QDir::home().filePath(QStringLiteral("walklab-pushes.json")), tr("Pushes (*.json)"));
    QString error;
    if (!path.isEmpty() && !save_pushes(path, &error))
      QMessageBox::warning(this, tr("Save pushes"), error);
  });
  connect(load, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Load pushes"), QDir::homePath(), tr("Pushes (*.json)"));
    QString error;
    if (!path.isEmpty() && !load_pushes(path, &error))
      QMessageBox::warning(this, tr("Load pushes"), error);
  });
  // How hard a push of this direction and duration the walker recovers from (walklab perturb).
  auto* largest_row = new QHBoxLayout;
  find_largest_ = new QPushButton(tr("Find the largest push"), this);
  find_largest_->setObjectName(QStringLiteral("find_largest"));
  find_largest_->setToolTip(
      tr("On new terrains of the live roughness: the largest force of this direction and duration, at the upper "
         "body or the hip, that the walker as edited recovers from (8 steps without a fall), the delay after its "
         "6th touchdown (either foot's), under the window's trial rules; as walklab perturb. The 3D walker: a "
         "horizontal push on its torso, forward and sideways as the fields say"));
  largest_terrains_ = new QSpinBox(this);
  largest_terrains_->setRange(1, 200);
  largest_terrains_->setValue(10);
  largest_terrains_->setSuffix(tr(" terrains"));
  largest_row->addWidget(find_largest_);
  largest_row->addWidget(largest_terrains_);
  largest_row->addStretch(1);
  column->addLayout(largest_row);
  largest_ = new QLabel(this);
  largest_->setObjectName(QStringLiteral("largest_push"));
  largest_->setWordWrap(true);
  largest_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  column->addWidget(largest_);
  connect(find_largest_, &QPushButton::clicked, this, [this] {
    if (searching_)
      emit largest_cancel_requested();
    else
      emit largest_requested(search_spec(), largest_terrains_->value());
  });

  auto* hint =
      new QLabel(tr("Or drag any body segment in the scene to pull it with a spring."), this);
  hint->setWordWrap(true);
  column->addWidget(hint);
  column->addStretch(1);

  connect(push_, &QPushButton::clicked, this, [this] { emit push_requested(spec()); });
  connect(keep, &QPushButton::clicked, this, [this] { this->keep(spec()); });
  const auto replay_selected = [this] {
    const int row = list_->currentRow();
    if (row < 0 || row >= static_cast<int>(saved_.size())) return;
    set_spec(saved_[row]);
    emit push_requested(saved_[row]);
  };
  connect(replay, &QPushButton::clicked, this, replay_selected);
  connect(list_, &QListWidget::itemDoubleClicked, this, replay_selected);
  replay_ = replay;
  save_list_ = save;
  connect(list_, &QListWidget::currentRowChanged, this, &PushPanel::update_list_buttons);
  update_list_buttons();
}

// The list signals while QWidget takes the panel's children down, after the buttons are gone:
// it must not reach update_list_buttons then.
PushPanel::~PushPanel() { disconnect(list_, nullptr, this, nullptr); }

void PushPanel::update_list_buttons() {
  // Replay needs a kept push chosen, Save list one kept.
  replay_->setEnabled(list_->currentRow() >= 0);
  save_list_->setEnabled(list_->count() > 0);
}

PushSpec PushPanel::spec() const {
  PushSpec s;
  const double angle = direction_->value() * M_PI / 180.0;
  s.direction = angle;
  s.force_x = magnitude_->value() * std::cos(angle);
  s.force_y = magnitude_->value() * std::sin(angle);
  s.duration = duration_->value();
  s.delay = delay_->value();
  s.every_trial = when_->currentIndex() == 3;
  s.trigger_leg = s.every_trial ? -1 : when_->currentIndex() - 1;
  s.segment = 2;
  s.fraction = where_->currentIndex() == 0 ? 0.316 / 0.6 : 0.0;
  s.force_sideways = sideways_->value();
  return s;
}

void PushPanel::set_three_d(bool three_d) {
  const bool was_three_d = three_d_;
  sideways_->setEnabled(three_d);
  where_->setEnabled(!three_d);  // the 3D walker is pushed at the torso's centre of mass
  where_->setToolTip(three_d ? tr("The 3D walker is pushed at its torso's centre of mass") : QString());
  three_d_ = three_d;
  relabel_list();
  if (searching_ && three_d != was_three_d) {
    // The window forgets a search of the walker that went: nothing more will come of it.
    searching_ = false;
    find_largest_->setText(tr("Find the largest push"));
    largest_->setText(tr("search dropped: the walker changed"));
  } else if (three_d != was_three_d) {
    largest_->clear();  // the other walker's answer
  }
}

void PushPanel::show_pushes_given(int pending, int every_trial) {
  cancel_->setEnabled(pending > 0 || every_trial > 0);
  given_->setVisible(every_trial > 0);
  if (every_trial > 0)
    given_->setText(every_trial == 1 ? tr("1 push acts in every trial (Cancel ends it)")
                                     : tr("%1 pushes act in every trial (Cancel ends them)").arg(every_trial));
}

void PushPanel::on_largest_started() {
  searching_ = true;
  find_largest_->setText(tr("Stop"));
  largest_->setText(tr("searching…"));
}

void PushPanel::on_largest_progress(int done, int total) {
  largest_->setText(tr("searching: %1 of %2 terrains").arg(done).arg(total));
}

void PushPanel::on_largest_finished(const QString& text) {
  searching_ = false;
  find_largest_->setText(tr("Find the largest push"));
  largest_->setText(text);
}

void PushPanel::relabel_list() {
  for (int i = 0; i < list_->count() && i < static_cast<int>(saved_.size()); ++i)
    list_->item(i)->setText(saved_[static_cast<std::size_t>(i)].describe(three_d_));
}

PushSpec PushPanel::search_spec() const {
  PushSpec s = spec();
  if (at_time_shown_) s.delay = gait_delay_;  // the search's push follows a touchdown
  return s;
}

void PushPanel::set_spec(const PushSpec& s) {
  magnitude_->setValue(std::hypot(s.force_x, s.force_y));
  direction_->setValue((std::hypot(s.force_x, s.force_y) > 0.0 ? std::atan2(s.force_y, s.force_x) : s.direction) * 180.0 /
                       M_PI);
  duration_->setValue(s.duration);
  when_->setCurrentIndex(s.every_trial && s.trigger_leg < 0 ? 3 : s.trigger_leg + 1);  // first: the delay's range
  delay_->setValue(s.delay);
  sideways_->setValue(s.force_sideways);
  where_->setCurrentIndex(s.fraction > 0.01 ? 0 : 1);
}

}  // namespace walklab::widgets

namespace walklab::widgets {

void PushPanel::keep(const PushSpec& spec) {
  saved_.push_back(spec);
  list_->addItem(spec.describe(three_d_));
  list_->setCurrentRow(list_->count() - 1);
}

// {"format": "walklab-pushes", "pushes": [{"segment": 2, "fraction": 0.53, "force": [300, 0],
//  "duration": 0.1, "delay": 0, "trigger_leg": -1, "force_sideways": 0}, ...]}
bool PushPanel::save_pushes(const QString& path, QString* error) const {
  QJsonArray pushes;
  for (const PushSpec& p : saved_)
    pushes.append(QJsonObject{{"segment", p.segment},
                              {"fraction", p.fraction},
                              {"force", QJsonArray{p.force_x, p.force_y}},
                              {"duration", p.duration},
                              {"delay", p.delay},
                              {"trigger_leg", p.trigger_leg},
                              {"every_trial", p.every_trial},
                              {"force_sideways", p.force_sideways}});
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
    if (error) *error = tr("%1: cannot write: %2").arg(path, file.errorString());
    return false;
  }
  file.write(QJsonDocument(QJsonObject{{"format", "walklab-pushes"}, {"pushes", pushes}}).toJson());
  return true;
}

bool PushPanel::load_pushes(const QString& path, QString* error) {
  const auto fail = [&](const QString& field, const QString& problem) {
    if (error)
      *error = field.isEmpty() ? tr("%1: %2").arg(path, problem)
                               : tr("%1: %2: %3").arg(path, field, problem);
    return false;
  };
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return fail(QString(), file.errorString());
  QJsonParseError parse;
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parse);
  if (parse.error != QJsonParseError::NoError) return fail(QString(), parse.errorString());
  if (doc.object().value("format").toString() != QStringLiteral("walklab-pushes"))
    return fail(QStringLiteral("format"), tr("not \"walklab-pushes\""));
  std::vector<PushSpec> loaded;
  const QJsonArray pushes = doc.object().value("pushes").toArray();
  for (int i = 0; i < pushes.size(); ++i) {
    const QJsonObject o = pushes[i].toObject();
    const QString where = QStringLiteral("pushes[%1]").arg(i);
    const QJsonArray force = o.value("force").toArray();
    if (force.size() != 2) return fail(where + QStringLiteral(".force"), tr("needs [x, y] in N"));
    PushSpec p;
    p.segment = o.value("segment").toInt(2);
    p.fraction = o.value("fraction").toDouble(0.527);
    p.force_x = force[0].toDouble();
    p.force_y = force[1].toDouble();
    p.duration = o.value("duration").toDouble(0.1);
    p.delay = o.value("delay").toDouble(0.0);
    p.trigger_leg = o.value("trigger_leg").toInt(-1);
    p.every_trial = o.value("every_trial").toBool(false);  // lists from before session 23 have none
    p.force_sideways = o.value("force_sideways").toDouble(0.0);  // lists from before 3D pushes have none
    if (p.segment < 2 || p.segment > 8)
      return fail(where + QStringLiteral(".segment"), tr("a segment 2 to 8"));
    if (!(p.duration > 0)) return fail(where + QStringLiteral(".duration"), tr("must be positive"));
    if (p.trigger_leg < -1 || p.trigger_leg > 1)
      return fail(where + QStringLiteral(".trigger_leg"), tr("-1, 0 or 1"));
    if (!(p.delay >= 0)) return fail(where + QStringLiteral(".delay"), tr("must be 0 or more"));
    if (p.trigger_leg >= 0) p.every_trial = false;  // a touchdown's push is the trial's own
    loaded.push_back(p);
  }
  saved_.clear();
  list_->clear();
  for (const PushSpec& p : loaded) keep(p);
  return true;
}

void PushPanel::fit_list_height() {
  // Six rows, then it scrolls: at 1280x720 an empty list of 190 px pushed the answer of Find the
  // largest push below the panel's edge.
  list_->setMaximumHeight(6 * (list_->fontMetrics().lineSpacing() + 2) + 2 * list_->frameWidth());
}

bool PushPanel::eventFilter(QObject* watched, QEvent* e) {
  if (watched == list_ && (e->type() == QEvent::FontChange || e->type() == QEvent::StyleChange)) fit_list_height();
  return QWidget::eventFilter(watched, e);
}

}  // namespace walklab::widgets
