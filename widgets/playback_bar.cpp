#include "widgets/playback_bar.hpp"

#include <algorithm>

#include <QCheckBox>
#include <QEvent>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QRandomGenerator>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <cmath>

#include "widgets/form_fields.hpp"

namespace walklab::widgets {
namespace {
constexpr double kRoughnessPerTick = 0.05;  // the slider runs 0 to 2 (2× the paper's terrain)

QToolButton* make_button(QWidget* parent, QStyle::StandardPixmap icon, const QString& text,
                         const QString& tip) {
  auto* b = new QToolButton(parent);
  b->setIcon(parent->style()->standardIcon(icon));
  b->setText(text);
  b->setToolTip(tip);
  b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  b->setAutoRaise(true);
  return b;
}

// New terrain's icon: a rough ground profile under a light sky, as the scene draws terrain
// (Qt's standard icons have none; its new-folder icon read as "make a folder").
QIcon terrain_icon() {
  QPixmap pixmap(32, 32);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  QPolygonF ground;
  ground << QPointF(1, 31);
  const double heights[] = {20, 17, 19, 14, 16, 12, 15, 18, 16};
  for (int i = 0; i < 9; ++i) ground << QPointF(1 + i * 30.0 / 8.0, heights[i]);
  ground << QPointF(31, 31);
  painter.setPen(QPen(QColor(110, 80, 45), 2.0));
  painter.setBrush(QColor(176, 140, 96));
  painter.drawPolygon(ground);
  return QIcon(pixmap);
}

QFrame* separator(QWidget* parent) {
  auto* line = new QFrame(parent);
  line->setFrameShape(QFrame::VLine);
  line->setFrameShadow(QFrame::Sunken);
  return line;
}
}  // namespace

PlaybackBar::PlaybackBar(QWidget* parent) : QWidget(parent) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(4, 2, 4, 2);
  row->setSpacing(6);

  run_ = make_button(this, QStyle::SP_MediaPause, tr("Pause"),
                     tr("Run or pause the simulation (Space)"));
  step_ = make_button(this, QStyle::SP_MediaSkipForward, tr("Step"),
                      tr("Advance 10 ms of simulated time (paused)"));
  reset_ = make_button(this, QStyle::SP_BrowserReload, tr("Reset"),
                       tr("Stand the walker up again on the same terrain"));
  row->addWidget(run_);  // as wide as its widest word: measure()
  row->addWidget(step_);
  row->addWidget(reset_);
  row->addWidget(separator(this));

  row->addWidget(new QLabel(tr("Speed"), this));
  speed_ = new QComboBox(this);
  for (const double f : {0.1, 0.25, 0.5, 1.0, 2.0, 4.0, 10.0})
    speed_->addItem(QStringLiteral("%1×").arg(f), f);
  speed_->addItem(tr("max"), 0.0);
  speed_->setCurrentIndex(3);
  speed_->setToolTip(
      tr("Simulated seconds per wall-clock second; max runs as fast as the machine can"));
  row->addWidget(speed_);
  row->addWidget(separator(this));

  seed_label_ = new QLabel(tr("Terrain seed"), this);
  row->addWidget(seed_label_);
  seed_ = new SeedField(this);
  seed_->setValue(1);
  seed_->setToolTip(tr("The same seed gives the same terrain: its arrows make it at once, a typed seed on Enter"));
  seed_->setKeyboardTracking(false);  // a seed typed digit by digit is one new terrain, on Enter
  row->addWidget(seed_);
  dice_ = make_button(this, QStyle::SP_BrowserReload, QString(),
                      tr("A random seed, and a new terrain from it"));
  dice_->setText(tr("Random"));
  dice_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  row->addWidget(dice_);
  row->addWidget(new QLabel(tr("Roughness"), this));
  roughness_ = new QSlider(Qt::Horizontal, this);
  roughness_->setRange(0, 40);
  roughness_->setValue(20);
  roughness_->setFixedWidth(110);
  roughness_->setTracking(false);  // a drag makes one terrain, on release; a click or key at once
  roughness_->setToolTip(
      tr("0 = flat, 1 = the paper's terrain (slopes within ±10°), 2 = twice as rough"));
  row->addWidget(roughness_);
  roughness_label_ = new QLabel(this);
  roughness_label_->setMinimumWidth(64);
  row->addWidget(roughness_label_);
  new_terrain_ =
      make_button(this, QStyle::SP_FileDialogNewFolder, tr("New terrain"),
                  tr("Generate the terrain of this seed and roughness and start again on it"));
  new_terrain_->setIcon(terrain_icon());
  row->addWidget(new_terrain_);
  row->addWidget(separator(this));
  auto_restart_ = new QCheckBox(tr("Restart when a trial ends"), this);
  auto_restart_->setToolTip(
      tr("After a fall, a spent budget or the time cap, start again on the same terrain a second later"));
  auto_restart_->setChecked(true);
  row->addWidget(auto_restart_);
  row->addStretch(1);

  measure();
  show_roughness();
  connect(roughness_, &QSlider::valueChanged, this, &PlaybackBar::show_roughness);
  connect(roughness_, &QSlider::sliderMoved, this, &PlaybackBar::show_roughness);  // the value while dragged
  connect(run_, &QToolButton::clicked, this, [this] {
    if (ended_) {
      emit reset_requested();
      emit pause_requested(false);  // a walker stood up again walks (after a divergence paused it, too)
    }
    else
      emit pause_requested(!paused_);
  });
  connect(step_, &QToolButton::clicked, this, &PlaybackBar::step_requested);
  connect(reset_, &QToolButton::clicked, this, &PlaybackBar::reset_requested);
  connect(speed_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { emit speed_requested(speed()); });
  connect(new_terrain_, &QToolButton::clicked, this, &PlaybackBar::request_terrain);
  // What the bar shows is the terrain walked: a drag makes the new one on release, a click on the
  // track, the wheel or a key at once (the slider does not track), as the seed's arrows do.
  connect(roughness_, &QSlider::valueChanged, this, &PlaybackBar::request_terrain);
  connect(dice_, &QToolButton::clicked, this, [this] {
    {
      const QSignalBlocker block(seed_);
      seed_->setValue(QRandomGenerator::global()->bounded(1, 1000000));
    }
    request_terrain();
  });
  connect(seed_, &SeedField::valueChanged, this, [this] {
    if (seed() != shown_seed_) request_terrain();
  });
  connect(auto_restart_, &QCheckBox::toggled, this, &PlaybackBar::auto_restart_requested);
}

void PlaybackBar::measure() {
  const bool was_compact = compact_;
  set_compact(false);
  run_width_ = 0;
  const QString shown = run_->text();
  for (const QString& label : {tr("Pause"), tr("Run"), tr("Restart")}) {
    run_->setText(label);
    run_width_ = std::max(run_width_, run_->sizeHint().width());
  }
  run_->setText(shown);
  // As wide as its widest word, so that the bar does not shift when Pause turns to Run or
  // Restart (a click aimed at a control beyond it would miss).
  run_->setMinimumWidth(run_width_);
  layout()->invalidate();  // the children's new hints, before the bar is shown
  full_width_ = layout()->sizeHint().width();
  set_compact(true);
  layout()->invalidate();
  compact_minimum_ = layout()->minimumSize();
  // Shown, the bar decides anew on the width it has (a style may change the widths alone, with
  // no resize to decide on); before, its first resize decides.
  set_compact(isVisible() ? width() < full_width_ : was_compact);
  updateGeometry();
}

void PlaybackBar::set_compact(bool compact) {
  compact_ = compact;
  const auto style = compact ? Qt::ToolButtonIconOnly : Qt::ToolButtonTextBesideIcon;
  for (QToolButton* button : {run_, step_, reset_, new_terrain_}) button->setToolButtonStyle(style);
  run_->setMinimumWidth(compact ? 0 : run_width_);  // an icon alone keeps its width
  seed_label_->setText(compact ? tr("Seed") : tr("Terrain seed"));
  auto_restart_->setText(compact ? tr("Auto-restart") : tr("Restart when a trial ends"));
}

QSize PlaybackBar::minimumSizeHint() const {
  return compact_minimum_;
}

void PlaybackBar::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // The words go only where they would not fit: the decision rests on the width given, which
  // the compact layout does not change, so the bar does not flicker between the two.
  if (const bool compact = width() < full_width_; compact != compact_) set_compact(compact);
}

void PlaybackBar::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  // A new font or style reaches the children in no set order: measure once they all have it.
  if ((event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange) && !remeasure_pending_) {
    remeasure_pending_ = true;
    QTimer::singleShot(0, this, [this] {
      remeasure_pending_ = false;
      measure();
    });
  }
}

void PlaybackBar::show_state(bool paused, std::uint64_t seed, double roughness, bool ended) {
  if (paused != paused_ || ended != ended_) {
    paused_ = paused;
    ended_ = ended;
    // Restart's icon is not Reset's (circular arrows): without its word, in the compact bar, the
    // two buttons side by side looked alike.
    run_->setIcon(style()->standardIcon(ended    ? QStyle::SP_MediaSkipBackward
                                        : paused ? QStyle::SP_MediaPlay
                                                 : QStyle::SP_MediaPause));
    run_->setText(ended ? tr("Restart") : paused ? tr("Run") : tr("Pause"));
    run_->setToolTip(ended ? tr("The trial has ended: stand the walker up again and run (Space)")
                           : tr("Run or pause the simulation (Space)"));
    // A trial that has ended and waits has no next step: Restart starts it again.
    step_->setEnabled(!ended);
    step_->setToolTip(ended ? tr("The trial has ended: Restart starts it again")
                            : tr("Advance 10 ms of simulated time (paused)"));
  }
  shown_seed_ = seed;
  if (!seed_->hasFocus() && seed_->value() != seed) {
    const QSignalBlocker block(seed_);
    seed_->setValue(seed);
  }
  const int tick = static_cast<int>(std::lround(roughness / kRoughnessPerTick));
  if (asked_tick_ && (tick == *asked_tick_ || asked_clock_.elapsed() > 1000)) asked_tick_.reset();
  if (!roughness_->isSliderDown() && !asked_tick_) {
    const QSignalBlocker block(roughness_);
    roughness_->setValue(tick);
    show_roughness();
  }
}

void PlaybackBar::request_terrain() {
  {
    // A seed typed and not yet entered is the one meant (New terrain takes no focus from it);
    // taken quietly, so that it makes no second terrain of its own.
    const QSignalBlocker quiet(seed_);
    seed_->take_typed();
  }
  asked_tick_ = roughness_->value();
  asked_clock_.start();
  emit new_terrain_requested(seed(), roughness());
}

std::uint64_t PlaybackBar::seed() const {
  return seed_->value();
}
double PlaybackBar::roughness() const {
  return roughness_->value() * kRoughnessPerTick;
}
double PlaybackBar::speed() const {
  return speed_->currentData().toDouble();
}

void PlaybackBar::set_roughness_label_factor(double factor) {
  roughness_label_factor_ = factor;
  show_roughness();
}

void PlaybackBar::show_roughness() {
  const double value = roughness_->sliderPosition() * kRoughnessPerTick * roughness_label_factor_;
  roughness_label_->setText(roughness_label_factor_ == 1.0 ? QString::number(value, 'f', 2)
                                                           : tr("r = %1").arg(value, 0, 'f', 3));
}

}  // namespace walklab::widgets
