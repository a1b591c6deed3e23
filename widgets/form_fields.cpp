#include "widgets/form_fields.hpp"

#include <QAbstractSpinBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QKeyEvent>
#include <QKeySequence>
#include <QLabel>
#include <QSpinBox>
#include <QThread>
#include <algorithm>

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
