#pragma once
// Browses a run folder (walklab evolve --out DIR): its fitness per generation from log.csv, and
// the controllers it holds, the last elites of its checkpoint, best.json and winner.json, any of
// which can be put into the live simulation. A non-modal dialog; GUI thread only.
#include <QDialog>
#include <vector>

#include "control/controller.hpp"

class QLabel;
class QTableWidget;

namespace walklab::widgets {
class FitnessChart;
}

namespace walklab::gui {

class RunBrowser : public QDialog {
  Q_OBJECT

 public:
  explicit RunBrowser(QWidget* parent = nullptr);

  /// Reads the run folder; false with a one-line `error` (and nothing shown) if it is not one.
  bool open(const QString& dir, QString* error);
  int controller_count() const { return static_cast<int>(entries_.size()); }
  /// Emits controller_chosen for row `row` (what a double click or Load does).
  void choose(int row);
  widgets::FitnessChart* chart() const { return chart_; }

 signals:
  void controller_chosen(const walklab::control::Controller& controller, const QString& label);

 private:
  struct Entry {
    QString label;
    control::Controller controller;
  };
  std::vector<Entry> entries_;
  QLabel* summary_;
  QTableWidget* table_;
  widgets::FitnessChart* chart_;
};

}  // namespace walklab::gui
