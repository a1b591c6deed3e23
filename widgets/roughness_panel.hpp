#pragma once
// The terrain sweep panel: how the live controller's falls and cost change with the terrain's
// roughness, the desktop's `walklab plot roughness`. Each sweep evaluates the controller on the
// same terrain seeds at every roughness (analysis::sweep_roughness: common random numbers) and
// adds a curve; the curves stay until cleared, so that a controller can be compared with its
// edits (a pruned link, a changed gain) or with another file. Falls on the left, the walked
// trials' Cmt on the right (paper §3.3's two measures). A view: it emits what the user asks for;
// app/gui's RoughnessRunner does the work and reports back through the on_* slots and
// add_point. GUI thread only.
#include <QWidget>
#include <QtCharts/QChartView>
#include <cstdint>
#include <vector>

#include "analysis/roughness_sweep.hpp"

class QDoubleSpinBox;
class QHBoxLayout;
class QTabWidget;
class QLabel;
class QLineSeries;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QValueAxis;

namespace walklab::widgets {

class SeedField;

struct SweepSettings {
  /// The roughest terrain, in the playback bar's units: 1 is the paper's 2D terrain; for the 3D
  /// walker 1 is the tournament's r = 0.01 (Appendix A).
  double max_roughness = 1.0;
  int points = 6;          ///< roughness values from 0 to max_roughness, evenly spaced
  int trials = 50;         ///< terrains at each roughness
  std::uint64_t seed = 1;  ///< trial i walks terrain derive_seed(seed, i) at every roughness
  int threads = 1;
  double trial_seconds = 120.0;  ///< [s] each trial's time cap (TrialConfig::max_time)

  /// The roughness values the sweep walks, in the playback bar's units.
  std::vector<double> values() const;
};

class RoughnessPanel : public QWidget {
  Q_OBJECT

 public:
  explicit RoughnessPanel(QWidget* parent = nullptr);

  SweepSettings settings() const;
  void set_settings(const SweepSettings& s);
  /// The 3D walker is live: the x axis is Appendix A's terrain scale r.
  void set_three_d(bool three_d);

  QPushButton* sweep_button() const { return sweep_; }
  QPushButton* cancel_button() const { return cancel_; }
  QPushButton* clear_button() const { return clear_; }
  QPushButton* save_button() const { return save_; }
  /// Writes the curves as `walklab plot roughness --csv` does (analysis::roughness_csv), whole
  /// or not at all; false with a one-line `error`.
  bool save_csv(const QString& path, QString* error) const;
  QString status() const;
  int curve_count() const { return static_cast<int>(curves_.size()); }
  QString curve_name(int curve) const;
  /// The points of `curve`: (roughness, fall %) and, where some trial walked, (roughness, Cmt).
  QList<QPointF> fall_points(int curve) const;
  QList<QPointF> cmt_points(int curve) const;
  /// Where the two charts do not fit side by side (a 1280 px screen), they share one place as
  /// tabs, rather than the second hiding behind a scroll bar.
  bool charts_tabbed() const { return charts_tabbed_; }
  QChartView* falls_view() const { return falls_view_; }
  QChartView* cmt_view() const { return cmt_view_; }
  QTabWidget* chart_tabs() const { return chart_tabs_; }
  QSize minimumSizeHint() const override;
  /// At least the least height (the charts' hints are ignored: see the constructor), so that the
  /// page borrows what a chart needs.
  QSize sizeHint() const override;

 public slots:
  /// A sweep of the controller called `label` has begun under `rules` (in words): a new curve,
  /// `total` trials in all.
  void on_started(const QString& label, int total, const QString& rules = {});
  void on_progress(int done, int total);
  /// One roughness of the sweep going.
  void add_point(const walklab::analysis::RoughnessPoint& point);
  void on_finished(bool completed, const QString& message);
  void on_error(const QString& message);
  /// Removes every curve.
  void clear_curves();

 signals:
  void sweep_requested(const walklab::widgets::SweepSettings& settings);
  void cancel_requested();
  /// The charts went into tabs or out of them: the page's height has changed.
  void charts_tabbed_changed(bool tabbed);

 private:
  struct Curve {
    QString name;
    analysis::RoughnessCurve data;  ///< for Save CSV
    QLineSeries* falls;
    QLineSeries* cmt;
  };
  void rescale();
  void set_running(bool running);
  void remove_last_curve();

  QDoubleSpinBox* max_roughness_;
  QSpinBox* points_;
  QSpinBox* trials_;
  SeedField* seed_;
  QSpinBox* threads_;
  QDoubleSpinBox* trial_seconds_;
  QPushButton* sweep_;
  QPushButton* cancel_;
  QPushButton* clear_;
  QPushButton* save_;
  QProgressBar* progress_;
  QLabel* status_;
  QChartView* falls_view_;
  QChartView* cmt_view_;
  QValueAxis* falls_x_ = nullptr;
  QValueAxis* falls_y_ = nullptr;
  QValueAxis* cmt_x_ = nullptr;
  QValueAxis* cmt_y_ = nullptr;
  QHBoxLayout* row_;
  QTabWidget* chart_tabs_;
  bool charts_tabbed_ = false;
  int side_by_side_width_ = 0;  ///< the panel's least width with the charts side by side
  QSize tabbed_minimum_;
  QSize chart_minimum_;  ///< a chart's, side by side; in tabs a little narrower, kTabbedChartHeight tall
  static constexpr int kTabbedChartHeight = 230;
  QString hint_text() const;  ///< what the status says before any sweep
  void set_charts_tabbed(bool tabbed);
  void move_charts(bool tabbed);  ///< the two views into the tabs, or back into the row
  /// Measures both layouts (again after a change of font or style), then decides.
  void measure();
  bool remeasure_pending_ = false;
  int chart_tab_ = 0;  ///< the chart chosen in tabs, kept while they are side by side
  std::vector<Curve> curves_;
  bool three_d_ = false;
  bool sweeping_ = false;  ///< the last curve is the running sweep's, and takes its points

 protected:
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;
};

}  // namespace walklab::widgets
