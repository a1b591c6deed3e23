#include "widgets/form_fields.hpp"

#include <QAbstractSpinBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QKeyEvent>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QStyle>
#include <QStyleOptionSpinBox>
#include <QThread>
#include <algorithm>
#include <charconv>
#include <limits>
#include <optional>

namespace walklab::widgets {

void add_field(QGridLayout& form, int row, int column, const QString& label, QWidget* field) {
  auto* l = new QLabel(label, field->parentWidget());
  l->setBuddy(field);
  form.addWidget(l, row, 2 * column);
  form.addWidget(field, row, 2 * column + 1);
}

QSpinBox* threads_field(QWidget* parent) {
  auto* threads = new QSpinBox(parent);
  threads->setRange(1, std::max(1, QThread::idealThreadCount()));
  threads->setToolTip(
      QObject::tr("Evaluation threads; the live simulation needs some of one core"));
  return threads;
}

QDoubleSpinBox* trial_seconds_field(QWidget* parent, const QString& what) {
  auto* seconds = new QDoubleSpinBox(parent);
  seconds->setRange(0.1, 120.0);
  seconds->setSuffix(QStringLiteral(" s"));
  seconds->setToolTip(QObject::tr("%1 ends at this time if the walker has not fallen or spent its "
                                  "budget (the paper: 120 s)")
                          .arg(what));
  return seconds;
}

namespace {
/// The seed `text` spells: decimal digits only, within 64 bits.
std::optional<std::uint64_t> parse_seed(const QString& text) {
  const QByteArray digits = text.trimmed().toLatin1();
  if (digits.isEmpty()) return std::nullopt;
  std::uint64_t seed = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), seed);
  if (error != std::errc{} || end != digits.data() + digits.size()) return std::nullopt;
  return seed;
}
}  // namespace

SeedField::SeedField(QWidget* parent) : QAbstractSpinBox(parent) {
  lineEdit()->setText(QStringLiteral("0"));
  connect(this, &QAbstractSpinBox::editingFinished, this, &SeedField::take_typed);
  connect(lineEdit(), &QLineEdit::textEdited, this, [this] {
    if (keyboardTracking() && parse_seed(lineEdit()->text())) take_typed();
  });
}

void SeedField::setValue(std::uint64_t seed) {
  const QString text = QString::number(seed);
  if (lineEdit()->text() != text) lineEdit()->setText(text);
  if (seed == value_) return;
  value_ = seed;
  update();  // the arrows' enabled look
  emit valueChanged(seed);
}

void SeedField::take_typed() {
  const std::optional<std::uint64_t> typed = parse_seed(lineEdit()->text());
  // While typing with keyboard tracking, the text stays as typed (the cursor where it is); on
  // Enter or leaving the field it reads as the value, as a QSpinBox's does ("007" → "7").
  const bool typing = keyboardTracking() && hasFocus() && lineEdit()->isModified();
  if (!typed || !typing) {
    const QString text = QString::number(typed ? *typed : value_);
    if (lineEdit()->text() != text) lineEdit()->setText(text);
  }
  if (typed && *typed != value_) {
    value_ = *typed;
    update();
    emit valueChanged(value_);
  }
}

void SeedField::stepBy(int steps) {
  // A seed typed and not entered is where the step starts, taken without a signal of its own:
  // one valueChanged for the step, as QSpinBox gives (two asked the playback bar for two
  // terrains).
  const std::uint64_t from = parse_seed(lineEdit()->text()).value_or(value_);
  constexpr std::uint64_t kMost = std::numeric_limits<std::uint64_t>::max();
  const auto by = static_cast<std::uint64_t>(steps < 0 ? -static_cast<std::int64_t>(steps) : steps);
  const std::uint64_t next = steps < 0 ? (from < by ? 0 : from - by) : (kMost - from < by ? kMost : from + by);
  setValue(next);
  selectAll();
}

QValidator::State SeedField::validate(QString& input, int& /*pos*/) const {
  if (input.trimmed().isEmpty()) return QValidator::Intermediate;
  return parse_seed(input) ? QValidator::Acceptable : QValidator::Invalid;
}

void SeedField::fixup(QString& input) const {
  if (!parse_seed(input)) input = QString::number(value_);
}

namespace {
bool is_space(const QEvent* event) {
  return (event->type() == QEvent::ShortcutOverride || event->type() == QEvent::KeyPress) &&
         static_cast<const QKeyEvent*>(event)->key() == Qt::Key_Space &&
         static_cast<const QKeyEvent*>(event)->modifiers() == Qt::NoModifier;
}
}  // namespace

// A seed's arrows keep the focus with the seed selected, and Space then blanked the seed
// instead of pausing the walker as the window's key does.
bool SeedField::event(QEvent* event) {
  if (event->type() == QEvent::ShortcutOverride && is_space(event)) {
    event->ignore();  // not overridden: the window's Space shortcut takes it
    return true;
  }
  return QAbstractSpinBox::event(event);
}

void SeedField::keyPressEvent(QKeyEvent* event) {
  if (is_space(event)) {
    event->ignore();  // no shortcut took it: nothing to type either
    return;
  }
  QAbstractSpinBox::keyPressEvent(event);
}

QAbstractSpinBox::StepEnabled SeedField::stepEnabled() const {
  StepEnabled enabled = StepNone;
  if (value_ > 0) enabled |= StepDownEnabled;
  if (value_ < std::numeric_limits<std::uint64_t>::max()) enabled |= StepUpEnabled;
  return enabled;
}

QSize SeedField::sizeHint() const {
  // As QSpinBox sizes itself for 0 to 2³¹ − 1: ten digits, a space and the cursor.
  ensurePolished();
  const int width = fontMetrics().horizontalAdvance(QStringLiteral("2147483647 ")) + 2;
  QStyleOptionSpinBox option;
  initStyleOption(&option);
  return style()->sizeFromContents(QStyle::CT_SpinBox, &option, QSize(width, lineEdit()->sizeHint().height()), this);
}

QSize SeedField::minimumSizeHint() const {
  return sizeHint();
}

bool WheelTurns::eventFilter(QObject* watched, QEvent* event) {
  // The window's FieldGuard (an application filter) has run first and kept the wheel from a
  // field not clicked. Handled here, the event is not delivered again; its accepted flag still
  // decides whether it goes on to the field's parents.
  if (event->type() != QEvent::Wheel) return false;
  turning_ = true;
  const bool handled = watched->event(event);
  turning_ = false;
  return handled;
}

bool FieldGuard::eventFilter(QObject* watched, QEvent* event) {
  // The field itself, or the line edit inside it that has the keyboard.
  auto* field = qobject_cast<QAbstractSpinBox*>(watched);
  if (!field && watched->parent()) field = qobject_cast<QAbstractSpinBox*>(watched->parent());
  if (!field) return false;
  switch (event->type()) {
    case QEvent::Polish:
      // Not Qt's WheelFocus: a wheel turned over a field must not give it the keyboard (and
      // with it the wheel).
      if (field == watched) field->setFocusPolicy(Qt::StrongFocus);
      return false;
    case QEvent::Wheel:
      if (field == watched && !field->hasFocus()) {
        event->ignore();  // on to the field's parents: the panel scrolls
        return true;
      }
      return false;
    case QEvent::ShortcutOverride: {
      auto* key = static_cast<QKeyEvent*>(event);
      // Not accepted, so the window's Undo and Redo shortcuts take the key.
      return key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo);
    }
    default:
      return false;
  }
}

}  // namespace walklab::widgets
