#pragma once
// Browses a run folder (walklab evolve --out DIR): its fitness per generation from log.csv, and
// the controllers it holds, the last elites of its checkpoint, best.json and winner.json, any of
// which can be put into the live simulation; a run short of its target can be resumed from
// here (the evolution panel's Resume…). A non-modal dialog; GUI thread only.
#include <QDialog>
#include <vector>

#include "control/controller.hpp"

class QLabel;
class QPushButton;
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
  /// Emits ghost_chosen for row `row` (Walk beside as a ghost: one generation's elite beside
  /// another's, or beside the live walker).
  void choose_as_ghost(int row);
  widgets::FitnessChart* chart() const { return chart_; }
  /// "Resume the run": enabled for a run short of its target, its tooltip says why not otherwise.
  QPushButton* resume_button() const { return resume_; }

 signals:
  /// `path` is the file the walker is in (winner.json, best.json), empty for an elite of the
  /// checkpoint.
  void controller_chosen(const walklab::control::Controller& controller, const QString& label, const QString& path);
  void resume_requested(const QString& dir);
  void ghost_chosen(const walklab::control::Controller& controller, const QString& label);

 private:
  struct Entry {
    QString label;
    control::Controller controller;
    QString path;  ///< its file, or empty (an elite of the checkpoint)
  };
  std::vector<Entry> entries_;
  QLabel* summary_;
  QTableWidget* table_;
  widgets::FitnessChart* chart_;
  QPushButton* resume_;
  QString dir_;
};

}  // namespace walklab::gui
