#pragma once
// The fields the panels that launch background work share (evolution, terrain sweep): the
// same ranges and tooltips in both, and one way to lay a label and its field on a grid.
// GUI thread only.
#include <QString>

class QDoubleSpinBox;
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

}  // namespace walklab::widgets
