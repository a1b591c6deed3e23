#pragma once
// Best and mean fitness per generation of an evolution run (Qt Charts). GUI thread only.
#include <QtCharts/QChartView>

class QLineSeries;
class QValueAxis;

namespace walklab::widgets {

class FitnessChart : public QChartView {
  Q_OBJECT

 public:
  explicit FitnessChart(QWidget* parent = nullptr);

  void clear();
  /// Appends generation `generation`'s statistics [m].
  void add_generation(int generation, double best, double mean);
  int point_count() const;
  /// The best and mean of point `index` (tests).
  QPointF best_point(int index) const;

 private:
  QLineSeries* best_;
  QLineSeries* mean_;
  QValueAxis* x_;
  QValueAxis* y_;
  double y_max_ = 1.0, y_min_ = 0.0;
};

}  // namespace walklab::widgets
