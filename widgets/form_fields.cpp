#include "widgets/form_fields.hpp"

#include <QDoubleSpinBox>
#include <QGridLayout>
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

}  // namespace walklab::widgets
