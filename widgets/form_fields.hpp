#pragma once
// The fields the panels that launch background work share (evolution, terrain sweep): the
// same ranges and tooltips in both, and one way to lay a label and its field on a grid.
// GUI thread only.
#include <QObject>
#include <QString>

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
