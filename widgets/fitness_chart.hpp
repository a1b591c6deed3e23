#pragma once
// Best and mean fitness per generation of an evolution run (Qt Charts). A run can go on in a
// new phase (pruning, §2.7.5): its curves continue in their own colours and names, and dashed
// vertical lines mark where a phase began or something happened (e.g. pruning stopped).
// GUI thread only.
#include <QColor>
#include <QtCharts/QChartView>
#include <vector>

class QLineSeries;
class QValueAxis;

namespace walklab::widgets {

class FitnessChart : public QChartView {
  Q_OBJECT

 public:
  explicit FitnessChart(QWidget* parent = nullptr);

  /// Back to an empty chart with one phase.
  void clear();
  /// Appends generation `generation`'s statistics [m] to the current phase.
  void add_generation(int generation, double best, double mean);
  /// The generation axis spans the run's `generations` from the start, so that the curve shows
  /// how far the run has come (it spanned 0 to 10 for a run of 3, as for one of 10).
  void set_target(int generations);
  /// The generation axis's end and its tick interval (tests).
  double x_end() const;
  double x_tick_interval() const;
  /// Later generations form a new phase called `name`, drawn on from the last point in other
  /// colours (their legend names "best" and "mean" too: four long names did not fit a narrow
  /// chart's legend, which cut them to nothing), with a marker line labelled `name` at
  /// `first_generation`.
  void begin_phase(const QString& name, int first_generation);
  /// The terrain roughness generation `generation` walked (a run along a roughness schedule),
  /// on a right axis; the series and its axis appear once the roughness changes.
  void add_roughness(int generation, double roughness);
  /// Whether the roughness series is shown (tests).
  bool roughness_shown() const;
  /// A labelled dashed vertical line at `generation`.
  void add_marker(double generation, const QString& label);
  /// Generations shown, over every phase.
  int point_count() const;
  int phase_count() const { return static_cast<int>(phases_.size()); }
  int marker_count() const { return static_cast<int>(markers_.size()); }
  /// [px] The top ends of the marker lines, where their labels sit, in the chart (tests).
  QList<QPointF> marker_tops() const;
  /// [px] Where the markers' label text is drawn, in the chart, once laid out (tests).
  QList<QRectF> marker_label_rects() const;
  /// The (generation, best) of point `index`, counted over every phase (tests).
  QPointF best_point(int index) const;

 private:
  struct Phase {
    QLineSeries* best;
    QLineSeries* mean;
    int joined;  // leading points copied from the previous phase (not generations of this one)
  };
  struct Marker {
    QLineSeries* line;
    double x;
    QString label;
    QRectF label_rect;  ///< [px] where place_markers put its text, in the chart (empty before)
  };
  /// The marker lines' tops, their labels a line apart (again when the plot is laid out).
  void place_markers();
  Phase add_phase(const QString& best_name, const QString& mean_name, QColor best_colour,
                  QColor mean_colour);
  void rescale();

  std::vector<Phase> phases_;
  std::vector<Marker> markers_;
  QLineSeries* roughness_ = nullptr;  ///< created with the first roughness, shown once it changes
  QValueAxis* roughness_axis_ = nullptr;
  double roughness_min_ = 0.0, roughness_max_ = 0.0;
  QValueAxis* x_;
  QValueAxis* y_;
  double y_max_ = 1.0, y_min_ = 0.0;
  int x_max_ = 10;
};

}  // namespace walklab::widgets
