#pragma once
// The fields the panels that launch background work share (evolution, terrain sweep): the
// same ranges and tooltips in both, and one way to lay a label and its field on a grid.
// GUI thread only.
#include <QAbstractSpinBox>
#include <QObject>
#include <QString>
#include <cstdint>

class QDoubleSpinBox;
class QEvent;
class QGridLayout;
class QSpinBox;
class QWidget;

namespace walklab::widgets {

/// `label` (its buddy `field`) and `field` in grid cell pair (`row`, `column`): two fields to a
/// row, so that a panel fits a short bottom dock.
void add_field(QGridLayout& form, int row, int column, const QString& label, QWidget* field);
/// Evaluation threads, 1 to the cores there are.
QSpinBox* threads_field(QWidget* parent);
/// A trial's time cap [s] (TrialConfig::max_time), `what` ends at it ("Each evaluation").
QDoubleSpinBox* trial_seconds_field(QWidget* parent, const QString& what);

/// A seed: any 64-bit one, as the command line takes. (A QSpinBox holds an int: a run resumed
/// from a seed above 2³¹ showed another in its Seed field.) Arrows, the wheel and typing as in a
/// spin box (one valueChanged an arrow, from a seed typed and not entered; the text read back
/// as the value on Enter or leaving the field); sized for ten digits, a longer seed scrolling in
/// the field. With keyboard tracking off, a typed seed counts on Enter or when the field loses
/// the keyboard.
class SeedField : public QAbstractSpinBox {
  Q_OBJECT

 public:
  explicit SeedField(QWidget* parent = nullptr);
  std::uint64_t value() const { return value_; }
  /// Shows `seed`; valueChanged if it is another.
  void setValue(std::uint64_t seed);
  /// Takes the text being typed as the value now, as QSpinBox::interpretText does; a text that
  /// is not a seed gives way to the value's.
  void take_typed();
  void stepBy(int steps) override;
  QValidator::State validate(QString& input, int& pos) const override;
  void fixup(QString& input) const override;
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  void valueChanged(std::uint64_t seed);

 protected:
  StepEnabled stepEnabled() const override;
  /// A seed has no spaces: Space goes to the window (run or pause), not over the selected text.
  bool event(QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  std::uint64_t value_ = 0;
};

/// Keeps number fields from changing by accident, installed on the application while a window
/// lives (`qApp->installEventFilter(new FieldGuard(window))`). A field takes the mouse wheel only
/// once it has been clicked or tabbed into: scrolling a panel past its fields leaves them as they
/// are. In a field, Undo and Redo (Ctrl+Z, Ctrl+Shift+Z) go to the window's history, not to the
/// field's own text, so they undo a gain as they undo a pruned link.
/// Tells a field's change made by a wheel notch from a typed one, so that the notches of one
/// wheel turn can be one undo step and a typed value a step of its own: installed on fields
/// (`field->installEventFilter(&turns)`), turning() is true while one of them handles a wheel
/// event, and so while the valueChanged it causes is delivered.
class WheelTurns : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;
  bool turning() const { return turning_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool turning_ = false;
};

class FieldGuard : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
};

}  // namespace walklab::widgets
